"""Text deskew (thesis section 3.13.5): the minimum-area rectangle around the text pixels gives the angle."""

import cv2
import numpy as np


def estimate_skew_deg(binary: np.ndarray) -> float:
    """Angle [deg] of the text's long axis against the image x axis (counter-clockwise positive, y down).

    Returns 0 when there are too few text pixels to tell.
    """
    points = cv2.findNonZero(binary)
    if points is None or len(points) < 10:
        return 0.0
    (_, _), (width, height), angle = cv2.minAreaRect(points)
    # OpenCV 4.5+ reports angle in (0, 90]; the long side decides which axis the text runs along.
    if width < height:
        angle -= 90.0
    if angle > 45.0:
        angle -= 90.0
    if angle < -45.0:
        angle += 90.0
    return -float(angle)


def grown_rotation(width: int, height: int, angle_deg: float):
    """The 2x3 affine matrix rotating a width x height image by angle_deg counter-clockwise about its centre,
    shifted so the grown canvas (also returned, as (width, height)) holds every corner."""
    matrix = cv2.getRotationMatrix2D((width / 2.0, height / 2.0), angle_deg, 1.0)
    cos, sin = abs(matrix[0, 0]), abs(matrix[0, 1])
    out_width, out_height = int(np.ceil(width * cos + height * sin)), int(np.ceil(width * sin + height * cos))
    matrix[0, 2] += (out_width - width) / 2.0
    matrix[1, 2] += (out_height - height) / 2.0
    return matrix, (out_width, out_height)


def rotate(image: np.ndarray, angle_deg: float, border_value: int = 255) -> np.ndarray:
    """Rotates by angle_deg counter-clockwise about the centre; the canvas grows so no corner is cut off."""
    if abs(angle_deg) < 1e-3:
        return image
    height, width = image.shape[:2]
    matrix, (out_width, out_height) = grown_rotation(width, height, angle_deg)
    border = (border_value,) * (1 if image.ndim == 2 else image.shape[2])
    return cv2.warpAffine(image, matrix, (out_width, out_height), flags=cv2.INTER_LINEAR,
                          borderMode=cv2.BORDER_CONSTANT, borderValue=border)


def deskew(image: np.ndarray, binary: np.ndarray, max_angle_deg: float, border_value: int = 255):
    """Rotates image so that the text in binary (same size) is horizontal; returns (image, angle_deg).

    Angles beyond max_angle_deg are taken as a bad estimate (a short word, a stray blob) and ignored.
    """
    angle = estimate_skew_deg(binary)
    if abs(angle) > max_angle_deg:
        return image, 0.0
    return rotate(image, -angle, border_value), angle
