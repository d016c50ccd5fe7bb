"""Raw camera image buffers (sensor_msgs/Image fields) to and from numpy RGB arrays, without ROS."""

from typing import Tuple

import numpy as np

# encoding -> (channels, index order that turns the pixel into R, G, B)
_ENCODINGS = {
    "rgb8": (3, (0, 1, 2)),
    "bgr8": (3, (2, 1, 0)),
    "rgba8": (4, (0, 1, 2)),
    "bgra8": (4, (2, 1, 0)),
    "mono8": (1, None),
}


class ImageError(ValueError):
    """The buffer cannot be read as an image (encoding, size or length)."""


def image_to_rgb(encoding: str, height: int, width: int, step: int, data: bytes) -> np.ndarray:
    """Returns an (h, w, 3) uint8 RGB copy of the buffer.

    Raises:
        ImageError: unsupported encoding, zero size, or a buffer shorter than height * step.
    """
    if encoding not in _ENCODINGS:
        raise ImageError("unsupported image encoding '%s' (supported: %s)"
                         % (encoding, ", ".join(sorted(_ENCODINGS))))
    if height <= 0 or width <= 0:
        raise ImageError("image has size %dx%d" % (width, height))
    channels, order = _ENCODINGS[encoding]
    if step < width * channels:
        raise ImageError("row step %d is smaller than width %d x %d channels" % (step, width, channels))
    if len(data) < height * step:
        raise ImageError("image buffer has %d bytes, expected %d" % (len(data), height * step))
    rows = np.frombuffer(data, dtype=np.uint8, count=height * step).reshape(height, step)
    pixels = rows[:, :width * channels].reshape(height, width, channels)
    if order is None:
        return np.ascontiguousarray(np.repeat(pixels, 3, axis=2))
    return np.ascontiguousarray(pixels[:, :, list(order)])


def crop_with_margin(rgb: np.ndarray, box, margin: float) -> np.ndarray:
    """The box enlarged by margin (fraction of its size per side), clipped to the image."""
    height, width = rgb.shape[:2]
    dx = int(round(box.width * margin))
    dy = int(round(box.height * margin))
    x0, y0 = max(box.x_min - dx, 0), max(box.y_min - dy, 0)
    x1, y1 = min(box.x_max + dx, width), min(box.y_max + dy, height)
    return np.ascontiguousarray(rgb[y0:y1, x0:x1])


def rgb_to_fields(rgb: np.ndarray) -> Tuple[str, int, int, int, bytes]:
    """(encoding, height, width, step, data) of an (h, w, 3) uint8 RGB image, for sensor_msgs/Image."""
    height, width = rgb.shape[:2]
    return "rgb8", height, width, width * 3, np.ascontiguousarray(rgb, dtype=np.uint8).tobytes()
