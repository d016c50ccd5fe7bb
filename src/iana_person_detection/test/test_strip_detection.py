"""StripHogDetector (the node's detection_threads): same faces as one HOG run, also across the cut."""

import numpy as np
import pytest

from iana_person_detection.face_detection import (DetectorConfig, StripHogDetector, check_strip_settings,
                                                   create_detector, detect_faces)
from iana_person_detection.image_conversion import CameraImage
from iana_person_detection.pipeline import PersonDetectionPipeline, PipelineConfig

from photos import frame_with, lfw_images

ONE = DetectorConfig(scale_factor=0.5, hog_upsample=1, start_x=0, end_x=1280, start_y=0, end_y=504)
TWO = DetectorConfig(scale_factor=0.5, hog_upsample=1, start_x=0, end_x=1280, start_y=0, end_y=504,
                     hog_threads=2, hog_strip_overlap=192)


@pytest.fixture(scope="module")
def detectors():
    return create_detector(ONE), create_detector(TWO)


def _iou(a, b):
    w = min(a.x_max, b.x_max) - max(a.x_min, b.x_min)
    h = min(a.y_max, b.y_max) - max(a.y_min, b.y_min)
    inter = max(0, w) * max(0, h)
    return inter / float(a.width * a.height + b.width * b.height - inter)


def test_two_strips_are_built_for_the_node_default(detectors):
    assert isinstance(detectors[1], StripHogDetector)


@pytest.mark.parametrize("zoom", [1.0, 1.27])   # LFW face boxes ~105 px and ~133 px (0.8 m away)
def test_a_face_crossing_the_cut_is_found_once(detectors, zoom):
    one, two = detectors
    photo = lfw_images("Kofi_Annan")[0]
    size = int(250 * zoom)
    found_one = found_two = 0
    for k, offset in enumerate(range(-90, 91, 15)):   # face centre relative to the cut at x = 640
        frame = frame_with(photo, 640 + offset - size // 2, 120, zoom=zoom, seed=k)
        a, b = detect_faces(one, frame, ONE), detect_faces(two, frame, TWO)
        assert len(b) <= 1   # never twice (found in both strips)
        found_one += len(a)
        found_two += len(b)
        if a and b:   # the strips' pyramid levels differ a little from the whole image's: the same face,
            # the box may be one level bigger or smaller
            assert _iou(a[0], b[0]) > 0.6
    assert found_one == 13 and found_two == found_one


def test_narrow_images_are_searched_in_one_piece(detectors):
    one, two = detectors
    photo = lfw_images("Nancy_Pelosi")[1]
    gray = np.ascontiguousarray(frame_with(photo, 20, 20, zoom=1.0, size=(300, 300))[:, :, 1])
    assert two.detect(gray, upsample=0) == one.detect(gray, upsample=0)


def test_pipeline_gives_the_same_faces_from_a_camera_image(detectors):
    photo = lfw_images("Jacques_Chirac")[0]
    frame = frame_with(photo, 500, 100, zoom=1.0, seed=4)
    bgr = np.ascontiguousarray(frame[:, :, ::-1])
    config = PipelineConfig(detector=TWO)
    pipeline = PersonDetectionPipeline(config, detector=detectors[1])
    from_array = pipeline.process(frame, 0.0, max_face_row=504)
    pipeline = PersonDetectionPipeline(config, detector=detectors[1])
    from_buffer = pipeline.process(CameraImage("bgr8", 720, 1280, 1280 * 3, bgr.tobytes()), 0.0, max_face_row=504)
    assert len(from_array.faces) == 1 and from_buffer.faces == from_array.faces
    assert from_buffer.embedded == from_array.embedded == 1


@pytest.mark.parametrize("threads, overlap, expected, messages", [
    (2, 192, (2, 192), 0),            # the node's default is kept
    (0, 192, (1, 192), 1),            # no thread: one detector
    (-3, 192, (1, 192), 1),
    (1000, 192, (1, 192), 1),         # a detector per strip would be built
    (2, -40, (2, 192), 1),            # a negative overlap would lose faces on the cut
    (-1, -1, (1, 192), 2),
])
def test_out_of_range_strip_settings_are_replaced_and_reported(threads, overlap, expected, messages):
    checked, errors = check_strip_settings(DetectorConfig(hog_threads=threads, hog_strip_overlap=overlap))
    assert (checked.hog_threads, checked.hog_strip_overlap) == expected
    assert len(errors) == messages
    assert all(("detection_threads" in e) or ("hog_strip_overlap" in e) for e in errors)
