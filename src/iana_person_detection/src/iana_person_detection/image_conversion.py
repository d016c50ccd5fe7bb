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


def _pixels(encoding: str, height: int, width: int, step: int, data) -> np.ndarray:
    """An (h, w, channels) uint8 view of the buffer (no copy; row padding skipped by the strides)."""
    if encoding not in _ENCODINGS:
        raise ImageError("unsupported image encoding '%s' (supported: %s)"
                         % (encoding, ", ".join(sorted(_ENCODINGS))))
    if height <= 0 or width <= 0:
        raise ImageError("image has size %dx%d" % (width, height))
    channels = _ENCODINGS[encoding][0]
    if step < width * channels:
        raise ImageError("row step %d is smaller than width %d x %d channels" % (step, width, channels))
    if len(data) < height * step:
        raise ImageError("image buffer has %d bytes, expected %d" % (len(data), height * step))
    return np.ndarray((height, width, channels), dtype=np.uint8, buffer=data, strides=(step, channels, 1))


def image_to_rgb(encoding: str, height: int, width: int, step: int, data: bytes) -> np.ndarray:
    """Returns an (h, w, 3) uint8 RGB copy of the buffer.

    Raises:
        ImageError: unsupported encoding, zero size, or a buffer shorter than height * step.
    """
    pixels = _pixels(encoding, height, width, step, data)
    order = _ENCODINGS[encoding][1]
    if order is None:
        return np.ascontiguousarray(np.repeat(pixels, 3, axis=2))
    return np.ascontiguousarray(pixels[:, :, list(order)])


# cv2 colour codes from each encoding to grey
_GRAY_CODES = {"rgb8": "COLOR_RGB2GRAY", "bgr8": "COLOR_BGR2GRAY", "rgba8": "COLOR_RGBA2GRAY",
               "bgra8": "COLOR_BGRA2GRAY"}


class CameraImage:
    """A camera buffer read in place: grey regions and the RGB image are converted only when asked for.

    The node's frames are 1280x720 (2.7 MB): turning each into an RGB copy cost 7.4 ms CPU, while the
    detector needs only the grey pixels of the face band and the RGB image is needed only in frames
    that embed a face (docs/benchmarks.md). Same errors as image_to_rgb.
    """

    def __init__(self, encoding: str, height: int, width: int, step: int, data):
        self._view = _pixels(encoding, height, width, step, data)
        self._encoding, self._step, self._data = encoding, step, data
        self._rgb = None

    @property
    def shape(self) -> Tuple[int, int, int]:
        return self._view.shape[0], self._view.shape[1], 3

    def gray(self, x0: int, y0: int, x1: int, y1: int) -> np.ndarray:
        """Contiguous 8-bit grey pixels of rows [y0, y1) and columns [x0, x1)."""
        region = self._view[y0:y1, x0:x1]
        if self._encoding == "mono8":
            return np.ascontiguousarray(region[:, :, 0])
        import cv2
        return cv2.cvtColor(region, getattr(cv2, _GRAY_CODES[self._encoding]))

    def rgb(self) -> np.ndarray:
        """The whole image as an (h, w, 3) RGB array, converted once."""
        if self._rgb is None:
            height, width = self._view.shape[:2]
            self._rgb = image_to_rgb(self._encoding, height, width, self._step, self._data)
        return self._rgb


def gray_region(image, x0: int, y0: int, x1: int, y1: int) -> np.ndarray:
    """Grey pixels of a region of a CameraImage, an RGB (h, w, 3) or a grey (h, w) array."""
    if isinstance(image, CameraImage):
        return image.gray(x0, y0, x1, y1)
    region = image[y0:y1, x0:x1]
    if region.ndim == 2:
        return region
    import cv2
    return cv2.cvtColor(region, cv2.COLOR_RGB2GRAY)


def as_rgb(image) -> np.ndarray:
    """The RGB (or grey) array of a CameraImage or an array."""
    return image.rgb() if isinstance(image, CameraImage) else image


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
