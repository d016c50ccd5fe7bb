"""The thesis' morphological text detector (section 3.13.2): binary -> pattern removal -> edges -> smear -> contours."""

from dataclasses import dataclass
from typing import List

import cv2
import numpy as np

from .detection_config import DetectorConfig


@dataclass(frozen=True)
class Box:
    """Axis-aligned box in px, x right, y down; max is exclusive."""

    x_min: int
    y_min: int
    x_max: int
    y_max: int

    @property
    def width(self) -> int:
        return self.x_max - self.x_min

    @property
    def height(self) -> int:
        return self.y_max - self.y_min

    def scaled(self, factor: float) -> 'Box':
        return Box(int(round(self.x_min * factor)), int(round(self.y_min * factor)),
                   int(round(self.x_max * factor)), int(round(self.y_max * factor)))

    def padded(self, pad_x: int, pad_y: int, width: int, height: int) -> 'Box':
        return Box(max(0, self.x_min - pad_x), max(0, self.y_min - pad_y),
                   min(width, self.x_max + pad_x), min(height, self.y_max + pad_y))

    def iou(self, other: 'Box') -> float:
        ix = max(0, min(self.x_max, other.x_max) - max(self.x_min, other.x_min))
        iy = max(0, min(self.y_max, other.y_max) - max(self.y_min, other.y_min))
        inter = ix * iy
        union = self.width * self.height + other.width * other.height - inter
        return inter / union if union > 0 else 0.0


def remove_background_pattern(binary: np.ndarray, shape) -> np.ndarray:
    """Erases foreground structures thinner than the kernel (the panel's tile lines), keeping thick digits.

    The thesis closes the white background over the dark pattern; with text as foreground (255) that is an
    opening of the foreground.
    """
    if shape is None:
        return binary
    kernel = cv2.getStructuringElement(cv2.MORPH_RECT, tuple(shape))
    return cv2.morphologyEx(binary, cv2.MORPH_OPEN, kernel)


def detect_text_boxes(binary: np.ndarray, config: DetectorConfig) -> List[Box]:
    """Finds text-line boxes in a binary image (text 255) with one detector configuration."""
    cleaned = remove_background_pattern(binary, config.kernel_remove_background_shape)
    grad_kernel = cv2.getStructuringElement(cv2.MORPH_RECT, tuple(config.kernel_grad_shape))
    edges = cv2.morphologyEx(cleaned, cv2.MORPH_GRADIENT, grad_kernel)
    close_kernel = cv2.getStructuringElement(cv2.MORPH_RECT, tuple(config.kernel_close_shape))
    smeared = cv2.morphologyEx(edges, cv2.MORPH_CLOSE, close_kernel)
    contours, _ = cv2.findContours(smeared, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    boxes = []
    for contour in contours:
        x, y, w, h = cv2.boundingRect(contour)
        if h < config.threshold_min_height or w < config.threshold_min_width:
            continue
        ratio = cv2.countNonZero(smeared[y:y + h, x:x + w]) / float(w * h)
        if ratio < config.threshold_min_text_ratio:
            continue
        boxes.append(Box(x, y, x + w, y + h))
    boxes.sort(key=lambda b: (b.y_min, b.x_min))
    return boxes


def line_blobs(binary: np.ndarray, grad_shape, close_shape, min_fill: float):
    """Smeared text blobs as (axis-aligned box, rotated height, rotated width [px], slant [deg]), for the scale
    and slant estimate.

    The rotated rectangle's short side is a line's height even when perspective slants the line. The slant is
    the long side's direction in the image, in (-90, 90], positive when the line descends to the right (y down).
    """
    grad_kernel = cv2.getStructuringElement(cv2.MORPH_RECT, tuple(grad_shape))
    edges = cv2.morphologyEx(binary, cv2.MORPH_GRADIENT, grad_kernel)
    smeared = cv2.morphologyEx(edges, cv2.MORPH_CLOSE, cv2.getStructuringElement(cv2.MORPH_RECT, tuple(close_shape)))
    contours, _ = cv2.findContours(smeared, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    blobs = []
    for contour in contours:
        rectangle = cv2.minAreaRect(contour)
        (_, _), (w, h), _ = rectangle
        short, long_ = min(w, h), max(w, h)
        if short < 1:
            continue
        if cv2.contourArea(contour) < min_fill * short * long_:
            continue
        x, y, bw, bh = cv2.boundingRect(contour)
        corners = cv2.boxPoints(rectangle)
        sides = [corners[(i + 1) % 4] - corners[i] for i in range(2)]
        dx, dy = max(sides, key=lambda v: float(np.hypot(v[0], v[1])))
        slant = float(np.degrees(np.arctan2(dy, dx)))
        slant = slant - 180.0 if slant > 90.0 else slant + 180.0 if slant <= -90.0 else slant
        blobs.append((Box(x, y, x + bw, y + bh), float(short), float(long_), slant))
    return blobs
