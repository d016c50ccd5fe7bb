"""Encoding of the map and of preview images as PNG for the page (numpy + Pillow, no ROS).

Map PNG convention (docs/ui-protocol.md): one grey pixel per cell, image row 0 is the grid's LAST
row (largest y in the grid frame), so the image shows the map the way a plan is drawn, +y up.
Grey levels: unknown 205, otherwise 254 (free) down to 0 (occupancy 100).
"""
import hashlib
import io
from typing import Optional, Sequence

import numpy as np
from PIL import Image

UNKNOWN_GREY = 205
FREE_GREY = 254

# Channels and the Pillow mode they are loaded as, per sensor_msgs/image_encodings name.
_ENCODINGS = {
    "mono8": (1, "L"),
    "rgb8": (3, "RGB"),
    "bgr8": (3, "RGB"),
    "rgba8": (4, "RGBA"),
    "bgra8": (4, "RGBA"),
}


class ImageError(ValueError):
    """Image data that cannot be converted (unknown encoding, short buffer, bad size)."""


def _grey_table() -> np.ndarray:
    # Indexed by the cell's byte (int8 viewed as uint8): 0..100 = occupancy, 255 = -1 (unknown).
    table = np.full(256, UNKNOWN_GREY, dtype=np.uint8)
    occupancy = np.arange(101)
    table[:101] = FREE_GREY - (occupancy * FREE_GREY + 50) // 100
    # Values outside -1..100 are invalid per OccupancyGrid; they stay "unknown" rather than guessed.
    return table


_GREY = _grey_table()


def occupancy_to_grey(data: Sequence[int], width: int, height: int) -> np.ndarray:
    """Returns the height x width uint8 grey image of an occupancy grid, +y up (row 0 = last grid row)."""
    cells = np.asarray(data)
    if cells.size != width * height or width <= 0 or height <= 0:
        raise ImageError("grid of %dx%d cells has %d values" % (width, height, cells.size))
    if cells.dtype != np.int8:
        # Out-of-range ints (e.g. 300 in a list) must not wrap into valid occupancies.
        cells = np.where((cells < -1) | (cells > 100), -1, cells).astype(np.int8)
    grey = _GREY[cells.view(np.uint8)].reshape(height, width)
    return np.ascontiguousarray(grey[::-1])


def encode_png(pixels: np.ndarray, compress_level: int = 6) -> bytes:
    """PNG bytes of a uint8 image (H x W grey, H x W x 3 RGB or H x W x 4 RGBA)."""
    out = io.BytesIO()
    Image.fromarray(pixels).save(out, format="PNG", compress_level=compress_level)
    return out.getvalue()


def map_png(data: Sequence[int], width: int, height: int) -> bytes:
    """The map as PNG bytes, following the convention in the module docstring."""
    return encode_png(occupancy_to_grey(data, width, height))


def grid_digest(width: int, height: int, resolution: float, origin: Sequence[float],
                data: bytes) -> str:
    """A fingerprint of a grid's geometry and cells, to send the map only when it changed."""
    digest = hashlib.blake2b(digest_size=16)
    digest.update(repr((width, height, resolution, tuple(origin))).encode())
    digest.update(data)
    return digest.hexdigest()


def raw_image_to_png(data: bytes, width: int, height: int, encoding: str, step: int,
                     max_edge: int) -> bytes:
    """Converts a sensor_msgs/Image buffer to a PNG whose longer edge is at most `max_edge` pixels.

    Raises:
        ImageError: unsupported encoding or a buffer that does not match width/height/step.
    """
    if encoding not in _ENCODINGS:
        raise ImageError("unsupported image encoding %r" % encoding)
    channels, mode = _ENCODINGS[encoding]
    if width <= 0 or height <= 0 or step < width * channels or len(data) < step * height:
        raise ImageError("image buffer of %d bytes does not hold %dx%d %s with step %d"
                         % (len(data), width, height, encoding, step))
    rows = np.frombuffer(data, dtype=np.uint8, count=step * height).reshape(height, step)
    pixels = rows[:, :width * channels].reshape(height, width, channels)
    if encoding.startswith("bgr"):
        pixels = pixels[:, :, [2, 1, 0] + ([3] if channels == 4 else [])]
    if channels == 1:
        pixels = pixels[:, :, 0]
    image = Image.fromarray(np.ascontiguousarray(pixels), mode)
    image.thumbnail((max_edge, max_edge))
    out = io.BytesIO()
    image.save(out, format="PNG")
    return out.getvalue()


def optional_preview(data: bytes, width: int, height: int, encoding: str, step: int,
                     max_edge: int, log_error=None) -> Optional[bytes]:
    """Like raw_image_to_png, but returns None (and reports why through log_error) for bad images."""
    try:
        return raw_image_to_png(data, width, height, encoding, step, max_edge)
    except ImageError as error:
        if log_error is not None:
            log_error("preview image dropped: %s" % error)
        return None
