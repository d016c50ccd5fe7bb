"""Shadow and uneven-light removal for dark text on a light sign (the thesis' failure case, section 5.7.4)."""

import cv2
import numpy as np


def to_gray(image: np.ndarray) -> np.ndarray:
    """Returns an 8-bit single-channel copy of a gray, BGR or BGRA image."""
    if image is None or not isinstance(image, np.ndarray) or image.size == 0:
        raise ValueError('empty or missing image')
    if image.dtype != np.uint8:
        raise ValueError('expected an 8-bit image, got %s' % image.dtype)
    if image.ndim == 2:
        return image
    if image.ndim == 3 and image.shape[2] == 3:
        return cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
    if image.ndim == 3 and image.shape[2] == 4:
        return cv2.cvtColor(image, cv2.COLOR_BGRA2GRAY)
    if image.ndim == 3 and image.shape[2] == 1:
        return image[:, :, 0]
    raise ValueError('unsupported image shape %s' % (image.shape,))


def flatten_illumination(gray: np.ndarray, background_kernel_px: int) -> np.ndarray:
    """Divides the image by an estimate of its lighting so that shadows and gradients become white.

    A closing wider than the text strokes erases the dark text and keeps the local paper brightness
    (shadowed or lit); dividing by it leaves the text dark on an even background. A closing keeps the
    step of a hard shadow edge in place (a blur would smear it into a dark halo over the text), so only
    a small blur follows, against the blockiness of the rectangular kernel.
    """
    size = max(3, int(background_kernel_px) | 1)
    kernel = cv2.getStructuringElement(cv2.MORPH_RECT, (size, size))
    background = cv2.morphologyEx(gray, cv2.MORPH_CLOSE, kernel)
    background = cv2.blur(background, (5, 5))
    return cv2.divide(gray, np.maximum(background, 1), scale=255)


def binarize_text(flat: np.ndarray, max_text_brightness: float) -> np.ndarray:
    """Text (dark) becomes 255, background 0.

    After flattening the paper is ~255 everywhere, so one relative threshold works under any light;
    Otsu does not: on a frame that is mostly wall it splits the sensor noise instead of text from paper.
    A 3x3 median first keeps single noisy pixels out of the smeared text blobs.
    """
    smooth = cv2.medianBlur(flat, 3)
    level = int(round(255 * max_text_brightness))
    _, binary = cv2.threshold(smooth, level, 255, cv2.THRESH_BINARY_INV)
    return binary
