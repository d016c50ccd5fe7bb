"""image_conversion: encodings, padded rows, and the errors bad camera buffers must raise."""

import numpy as np
import pytest

from iana_person_detection.face_detection import FaceBox
from iana_person_detection.image_conversion import ImageError, crop_with_margin, image_to_rgb, rgb_to_fields

RGB = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)


def test_rgb_and_bgr_with_row_padding():
    padded = np.zeros((2, 12), dtype=np.uint8)
    padded[:, :9] = RGB.reshape(2, 9)
    np.testing.assert_array_equal(image_to_rgb("rgb8", 2, 3, 12, padded.tobytes()), RGB)
    bgr = RGB[:, :, ::-1].copy()
    np.testing.assert_array_equal(image_to_rgb("bgr8", 2, 3, 9, bgr.tobytes()), RGB)


def test_mono_becomes_three_equal_channels():
    mono = np.array([[1, 2], [3, 4]], dtype=np.uint8)
    out = image_to_rgb("mono8", 2, 2, 2, mono.tobytes())
    assert out.shape == (2, 2, 3) and (out[:, :, 0] == mono).all() and (out[:, :, 2] == mono).all()


@pytest.mark.parametrize("encoding, h, w, step, size", [
    ("16UC1", 2, 3, 6, 12), ("rgb8", 0, 3, 9, 0), ("rgb8", 2, 0, 0, 0),
    ("rgb8", 2, 3, 9, 10), ("rgb8", 2, 3, 4, 18)])
def test_bad_buffers_raise_image_error(encoding, h, w, step, size):
    with pytest.raises(ImageError):
        image_to_rgb(encoding, h, w, step, bytes(size))


def test_crop_with_margin_is_clipped_and_round_trip_fields():
    image = np.zeros((100, 200, 3), dtype=np.uint8)
    crop = crop_with_margin(image, FaceBox(0, 10, 40, 50, 1.0), 0.25)
    assert crop.shape == (60, 50, 3)
    encoding, h, w, step, data = rgb_to_fields(crop)
    np.testing.assert_array_equal(image_to_rgb(encoding, h, w, step, data), crop)
