"""Map and preview PNG encoding."""
import io

import numpy as np
import pytest
from PIL import Image

from iana_user_io import images


def decode(png):
    return np.asarray(Image.open(io.BytesIO(png)))


def test_map_png_flips_rows_and_maps_values():
    # 3 x 2 grid: row 0 (y low) = free, occupied, unknown; row 1 = 50 %, invalid 120, free.
    data = [0, 100, -1, 50, 120, 0]
    pixels = decode(images.map_png(data, 3, 2))
    assert pixels.shape == (2, 3)
    # Image row 0 is grid row 1 (+y up).
    assert pixels[0].tolist() == [127, images.UNKNOWN_GREY, images.FREE_GREY]
    assert pixels[1].tolist() == [images.FREE_GREY, 0, images.UNKNOWN_GREY]


def test_map_png_rejects_wrong_cell_count():
    with pytest.raises(images.ImageError):
        images.map_png([0, 0, 0], 2, 2)


def test_digest_changes_with_cells_and_geometry():
    base = images.grid_digest(2, 2, 0.05, (0, 0, 0), b"\x00\x00\x00\x00")
    assert base == images.grid_digest(2, 2, 0.05, (0, 0, 0), b"\x00\x00\x00\x00")
    assert base != images.grid_digest(2, 2, 0.05, (0, 0, 0), b"\x00\x00\x00\x01")
    assert base != images.grid_digest(2, 2, 0.05, (0.1, 0, 0), b"\x00\x00\x00\x00")


def test_preview_converts_bgr_with_row_padding_and_downscales():
    width, height, step = 400, 200, 1208  # 8 bytes of padding per row
    rows = np.zeros((height, step), dtype=np.uint8)
    rows[:, 0:width * 3:3] = 255  # blue channel of bgr8
    png = images.raw_image_to_png(rows.tobytes(), width, height, "bgr8", step, 100)
    pixels = decode(png)
    assert pixels.shape == (50, 100, 3)
    assert pixels[10, 10].tolist() == [0, 0, 255]  # RGB: pure blue


def test_preview_mono8():
    data = bytes(range(16))
    pixels = decode(images.raw_image_to_png(data, 4, 4, "mono8", 4, 64))
    assert pixels.tolist()[1] == [4, 5, 6, 7]


@pytest.mark.parametrize("args", [
    (b"\x00" * 12, 2, 2, "yuv422", 6),   # unsupported encoding
    (b"\x00" * 11, 2, 2, "rgb8", 6),     # short buffer
    (b"\x00" * 12, 2, 2, "rgb8", 5),     # step below width * channels
    (b"", 0, 0, "rgb8", 0),              # empty
])
def test_bad_previews_are_refused(args):
    with pytest.raises(images.ImageError):
        images.raw_image_to_png(*args, max_edge=64)
    errors = []
    assert images.optional_preview(*args, max_edge=64, log_error=errors.append) is None
    assert errors and "preview image dropped" in errors[0]
