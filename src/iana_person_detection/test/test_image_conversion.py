"""image_conversion: encodings, padded rows, and the errors bad camera buffers must raise."""

import numpy as np
import pytest

from iana_person_detection.face_detection import FaceBox
from iana_person_detection.image_conversion import (CameraImage, ImageError, as_rgb, crop_with_margin, gray_region,
                                                    image_to_rgb, rgb_to_fields)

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


def _gray(rgb):
    import cv2
    return cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2GRAY)


@pytest.mark.parametrize("encoding, order, channels", [
    ("rgb8", (0, 1, 2), 3), ("bgr8", (2, 1, 0), 3), ("rgba8", (0, 1, 2), 4), ("bgra8", (2, 1, 0), 4)])
def test_camera_image_converts_regions_like_the_rgb_copy(encoding, order, channels):
    rng = np.random.default_rng(3)
    rgb = rng.integers(0, 256, size=(6, 5, 3), dtype=np.uint8)
    pixels = np.zeros((6, 5, channels), dtype=np.uint8)
    pixels[:, :, list(order)] = rgb
    step = 5 * channels + 7   # padded rows
    rows = np.zeros((6, step), dtype=np.uint8)
    rows[:, :5 * channels] = pixels.reshape(6, -1)
    image = CameraImage(encoding, 6, 5, step, rows.tobytes())
    assert image.shape == (6, 5, 3)
    np.testing.assert_array_equal(image.gray(1, 2, 4, 6), _gray(rgb[2:6, 1:4]))
    np.testing.assert_array_equal(gray_region(image, 0, 0, 5, 6), gray_region(rgb, 0, 0, 5, 6))
    np.testing.assert_array_equal(image.rgb(), rgb)
    assert as_rgb(image) is image.rgb()   # converted once


def test_camera_image_mono_and_bad_buffers():
    mono = np.array([[1, 2, 9], [3, 4, 9]], dtype=np.uint8)   # one padding byte per row
    image = CameraImage("mono8", 2, 2, 3, mono.tobytes())
    np.testing.assert_array_equal(image.gray(0, 0, 2, 2), mono[:, :2])
    assert image.rgb().shape == (2, 2, 3) and (image.rgb()[:, :, 1] == mono[:, :2]).all()
    for encoding, h, w, step, size in [("16UC1", 2, 3, 6, 12), ("rgb8", 0, 3, 9, 0), ("rgb8", 2, 3, 9, 10),
                                       ("rgb8", 2, 3, 4, 18)]:
        with pytest.raises(ImageError):
            CameraImage(encoding, h, w, step, bytes(size))
