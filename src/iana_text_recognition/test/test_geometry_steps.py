"""Deskew, line joining and the morphological detectors on drawn images (no OCR engine)."""

import cv2
import numpy as np

from iana_text_recognition.deskew import deskew, estimate_skew_deg, rotate
from iana_text_recognition.detection_config import (NAME_DETECTION_DEFAULTS, NUMBER_DETECTION_DEFAULTS,
                                                    detector_config_from_dict)
from iana_text_recognition.illumination import binarize_text, flatten_illumination, to_gray
from iana_text_recognition.line_joining import Line, join_wrapped_lines, merge_same_line_boxes
from iana_text_recognition.text_detector import Box, detect_text_boxes

import pytest


def _text_image(text='Hochschule', scale=1.5, thickness=3, size=(600, 200)):
    image = np.full((size[1], size[0]), 255, np.uint8)
    cv2.putText(image, text, (40, size[1] // 2 + 20), cv2.FONT_HERSHEY_SIMPLEX, scale, 0, thickness)
    return image


@pytest.mark.parametrize('angle', [-7.0, -3.0, 4.0, 8.0])
def test_deskew_recovers_rotation(angle):
    image = rotate(_text_image(), angle)
    binary = binarize_text(image, 0.75)
    assert estimate_skew_deg(binary) == pytest.approx(angle, abs=1.5)
    straight, found = deskew(image, binary, max_angle_deg=10.0)
    assert abs(estimate_skew_deg(binarize_text(straight, 0.75))) < 1.5


def test_deskew_ignores_implausible_angles():
    image = rotate(_text_image(), 25.0)
    binary = binarize_text(image, 0.75)
    same, angle = deskew(image, binary, max_angle_deg=10.0)
    assert angle == 0.0 and same is image


def test_rotate_keeps_the_corners():
    image = _text_image()
    rotated = rotate(image, 10.0)
    assert rotated.shape[0] > image.shape[0] and rotated.shape[1] > image.shape[1]
    assert np.count_nonzero(rotated < 128) == pytest.approx(np.count_nonzero(image < 128), rel=0.1)


def test_thesis_rule_joins_wrapped_lines_only():
    lines = [Line(Box(10, 0, 400, 30), 'Hochschule für Technik', 0.9),
             Line(Box(11, 38, 120, 68), 'FHNW', 0.7),                       # wrapped: 8 px below, aligned
             Line(Box(10, 110, 380, 140), 'Institut für 4D-Technologien', 1.0)]  # next entry: 42 px gap
    joined = join_wrapped_lines(lines, max_squared_distance_px2=200.0)
    assert [l.text for l in joined] == ['Hochschule für Technik FHNW', 'Institut für 4D-Technologien']
    assert joined[0].box == Box(10, 0, 400, 68)
    assert 0.7 < joined[0].confidence < 0.9


def test_joining_keeps_one_successor_per_line():
    lines = [Line(Box(0, 0, 100, 20), 'a', 1.0), Line(Box(0, 24, 100, 44), 'b', 1.0),
             Line(Box(2, 25, 100, 45), 'c', 1.0)]
    joined = join_wrapped_lines(lines, max_squared_distance_px2=200.0)
    assert len(joined) == 2


def test_same_line_boxes_merge_across_a_word_gap():
    boxes = [Box(0, 0, 100, 30), Box(120, 2, 300, 31), Box(0, 80, 100, 110)]
    assert merge_same_line_boxes(boxes, max_gap_ratio=1.0) == [Box(0, 0, 300, 31), Box(0, 80, 100, 110)]


def _plate():
    """A drawn FHNW-like plate: big number on a grid panel, two name lines below."""
    plate = np.full((560, 900), 245, np.uint8)
    plate[30:250, 30:870] = 222
    for x in range(30, 870, 22):
        plate[30:250, x] = 185
    for y in range(30, 250, 22):
        plate[y, 30:870] = 185
    cv2.putText(plate, '5.2C', (60, 200), cv2.FONT_HERSHEY_SIMPLEX, 4.5, 25, 18)
    cv2.putText(plate, 'Hochschule fuer Technik FHNW', (45, 320), cv2.FONT_HERSHEY_SIMPLEX, 1.1, 25, 2)
    cv2.putText(plate, 'Institut fuer 4D-Technologien', (45, 400), cv2.FONT_HERSHEY_SIMPLEX, 1.1, 25, 2)
    return plate


def test_detectors_separate_number_and_names_with_thesis_defaults():
    binary = binarize_text(flatten_illumination(_plate(), 61), 0.75)
    numbers = detect_text_boxes(binary, NUMBER_DETECTION_DEFAULTS)
    assert len(numbers) == 1
    assert numbers[0].y_min > 30 and numbers[0].y_max < 250 and numbers[0].height >= 80
    words = [b for b in detect_text_boxes(binary, NAME_DETECTION_DEFAULTS) if b.y_min > 250]
    # Hershey's word gaps are wider than the 20 px closing: words come separately, then merge into lines.
    names = merge_same_line_boxes(words, max_gap_ratio=1.0)
    assert len(names) == 2
    assert all(20 <= b.height <= 45 and b.width > 400 for b in names)


def test_number_detector_misses_number_in_a_hard_shadow_without_flattening_but_not_with_it():
    plate = _plate().astype(np.float32)
    plate[:, 300:] *= 0.35  # a door frame's hard shadow across the number and the names
    plate = plate.astype(np.uint8)
    _, otsu = cv2.threshold(plate, 0, 255, cv2.THRESH_BINARY_INV | cv2.THRESH_OTSU)
    plain = detect_text_boxes(otsu, NUMBER_DETECTION_DEFAULTS)
    flat = detect_text_boxes(binarize_text(flatten_illumination(plate, 61), 0.75), NUMBER_DETECTION_DEFAULTS)
    assert not any(30 < b.y_min and b.y_max < 250 for b in plain)  # the thesis' failure (section 5.7.3)
    assert len(flat) == 1 and flat[0].x_max > 350  # the number reaches x = 378, well into the shadow


def test_flattening_evens_out_a_shadow():
    gray = np.full((200, 400), 220, np.uint8)
    gray[:, 200:] = 90
    flat = flatten_illumination(gray, 61)
    assert abs(int(flat[100, 50]) - int(flat[100, 350])) < 10


def test_to_gray_rejects_bad_images():
    with pytest.raises(ValueError):
        to_gray(np.zeros((0, 0), np.uint8))
    with pytest.raises(ValueError):
        to_gray(np.zeros((10, 10), np.float32))
    with pytest.raises(ValueError):
        to_gray(None)
    assert to_gray(np.zeros((10, 10, 3), np.uint8)).shape == (10, 10)


def test_detector_config_from_dict_validates():
    config = detector_config_from_dict({'kernel_close_shape': [30, 12]}, NAME_DETECTION_DEFAULTS)
    assert config.kernel_close_shape == (30, 12) and config.threshold_min_height == 15
    with pytest.raises(ValueError):
        detector_config_from_dict({'kernel_grad_shape': [0, 2]}, NAME_DETECTION_DEFAULTS)
    with pytest.raises(ValueError):
        detector_config_from_dict({'threshold_min_text_ratio': 1.5}, NAME_DETECTION_DEFAULTS)
