"""face_band: the image rows where faces of interest can appear, for the head's tilt."""

import math

import numpy as np
import pytest

from iana_person_detection.face_band import (FaceBand, FaceBandConfig, TiltHistory, detectable_distance,
                                             lowest_face_row, min_detected_face_px, project_equidistant, to_optical)
from iana_person_detection.face_detection import DetectorConfig
from iana_person_detection.pipeline import PersonDetectionPipeline, PipelineConfig
from iana_person_detection.face_matching import Gallery

from photos import frame_with, lfw_images

W, H = 1280, 720


def test_projection_puts_the_optical_axis_at_the_centre_and_the_fov_at_the_edges():
    c = FaceBandConfig()
    u, v, front = project_equidistant(to_optical(np.array([3.0]), np.array([0.0]), np.array([0.0]), 0.0),
                                      W, H, c.hfov, c.vfov)
    assert (u[0], v[0], front[0]) == (640.0, 360.0, True)
    # Half the horizontal field to the left lands on the left edge; half the vertical field up on the top.
    a, e = c.hfov / 2, c.vfov / 2
    u, v, _ = project_equidistant(to_optical(np.array([math.cos(a), math.cos(e)]), np.array([math.sin(a), 0.0]),
                                             np.array([0.0, math.sin(e)]), 0.0), W, H, c.hfov, c.vfov)
    assert u[0] == pytest.approx(0.0, abs=1e-6) and v[1] == pytest.approx(0.0, abs=1e-6)
    # Tilting down moves a point straight ahead up in the image.
    _, v, _ = project_equidistant(to_optical(np.array([3.0]), np.array([0.0]), np.array([0.0]), 0.2),
                                  W, H, c.hfov, c.vfov)
    assert v[0] == pytest.approx(360 - 0.2 * 360 / (c.vfov / 2), abs=0.5)


@pytest.mark.parametrize("min_face_px", [0.0, 72.0])
@pytest.mark.parametrize("tilt", [-0.5, -0.35, -0.25, -0.1, 0.0, 0.1, 0.3])
def test_every_face_of_interest_in_view_lies_above_the_row(tilt, min_face_px):
    c = FaceBandConfig(min_face_px=min_face_px)
    row = lowest_face_row(c, tilt, W, H)
    rng = np.random.default_rng(int(1000 * (tilt + 1)))
    n = 20000
    # Faces the full detection can find: at least min_face_px wide (fx * face_width / d), 0 = any size.
    far = c.max_distance if min_face_px <= 0 else (W / c.hfov) * c.face_width / min_face_px
    d = rng.uniform(c.min_distance, far, n)
    a = rng.uniform(-c.hfov / 2, c.hfov / 2, n)
    h = rng.uniform(c.min_face_height, 2.0, n)
    u, v, front = project_equidistant(to_optical(d * np.cos(a), d * np.sin(a), h - c.camera_height, tilt),
                                      W, H, c.hfov, c.vfov)
    seen = front & (u >= 0) & (u < W) & (v >= 0) & (v < H)
    assert np.all(v[seen] < row)
    # ... and the band is not the whole image: the margin is ~38 px, not more.
    low = seen & (h < c.min_face_height + 0.02)
    if 0 < row < H and np.any(low):
        assert row - np.max(v[low]) < 60


def test_the_band_ends_where_faces_get_too_small_for_the_detector():
    c = FaceBandConfig()
    assert detectable_distance(c, W) == c.max_distance                      # no size limit: up to 4 m
    assert detectable_distance(FaceBandConfig(min_face_px=72.0), W) == pytest.approx(
        (W / c.hfov) * 0.16 / 72.0) == pytest.approx(1.48, abs=0.01)
    assert detectable_distance(FaceBandConfig(min_face_px=5.0), W) == c.max_distance
    assert detectable_distance(FaceBandConfig(min_face_px=500.0), W) == c.min_distance
    # HOG's smallest face in its top pyramid level, at full resolution: / scale, / 2 per upsampling.
    assert min_detected_face_px("hog", 0.5, 1, 30, 72.0) == pytest.approx(72.0)
    assert min_detected_face_px("hog", 1.0, 1, 30, 72.0) == pytest.approx(36.0)
    assert min_detected_face_px("haar", 0.5, 1, 30, 72.0) == pytest.approx(60.0)
    # Only far faces are dropped, and they are the lowest ones: the row moves up, most at the home tilt.
    for tilt in (-0.35, -0.15, 0.0):
        near, full = lowest_face_row(FaceBandConfig(min_face_px=72.0), tilt, W, H), lowest_face_row(c, tilt, W, H)
        assert 0 < near < full
    assert lowest_face_row(FaceBandConfig(min_face_px=72.0), -0.35, W, H) < 0.72 * H < lowest_face_row(c, -0.35, W, H)


def test_band_grows_when_the_head_looks_up_and_vanishes_when_it_looks_far_down():
    c = FaceBandConfig()
    rows = [lowest_face_row(c, t, W, H) for t in (-0.6, -0.2, 0.0, 0.2, 0.8)]
    assert rows == sorted(rows, reverse=True)
    assert rows[0] == H and rows[-1] == 0
    # Tilt 0: chins at >= 1.0 m up to 4 m away stay in the upper half (the camera is at 0.67 m).
    assert 300 < rows[2] < H / 2


def test_face_band_needs_a_finite_tilt_and_never_cuts_within_its_rounding():
    band = FaceBand(FaceBandConfig())
    assert band.max_row(None, W, H) is None and band.max_row(float("nan"), W, H) is None
    for tilt in np.linspace(-0.3, 0.3, 61):
        row = band.max_row(float(tilt), W, H)
        assert row >= lowest_face_row(band.config, float(tilt), W, H)
        # Whole 8-row blocks (the 0.5 crop halves exactly, HOG cells as in the whole image), or the full height.
        assert row % 8 == 0 or row == H


def test_tilt_history_takes_the_most_upward_tilt_near_the_image_and_forgets_stale_ones():
    tilts = TiltHistory("tilt_joint", window=0.3, timeout=1.0)
    assert tilts.tilt_for(5.0) is None
    tilts.add(4.8, ["pan_joint", "tilt_joint"], [0.4, -0.10])
    tilts.add(4.9, ["pan_joint", "tilt_joint"], [0.4, -0.20])
    tilts.add(5.0, ["tilt_joint"], [float("nan")])   # ignored
    tilts.add(5.05, ["pan_joint"], [0.1])            # no tilt in it
    assert tilts.tilt_for(5.0) == -0.20
    assert tilts.tilt_for(5.19) == -0.20 and tilts.tilt_for(5.25) == -0.20
    assert tilts.tilt_for(6.5) is None                # newest sample 1.6 s older than the image
    assert tilts.tilt_for(5.5) == -0.20               # none within 0.3 s: the nearest (0.6 s) one
    # A late image (stamped before newer samples) gets the tilt of its own time, not the newest one.
    for k in range(20):
        tilts.add(6.0 + 0.05 * k, ["tilt_joint"], [0.3])
    assert tilts.tilt_for(4.85) == -0.20 and tilts.tilt_for(6.5) == 0.3


def test_full_detection_searches_only_above_the_band_row():
    photo = lfw_images("Kofi_Annan")[5]
    frame = frame_with(photo, 500, 400, zoom=1.0)    # face centre near row 525
    pipeline = PersonDetectionPipeline(PipelineConfig(detector=DetectorConfig(scale_factor=0.5, hog_upsample=1)),
                                       Gallery())
    assert len(pipeline.process(frame, 0.0).faces) == 1
    assert len(pipeline.process(frame, 10.0, max_face_row=H).faces) == 1
    assert pipeline.process(frame, 20.0, max_face_row=400).faces == []
    assert pipeline.process(frame, 30.0, max_face_row=0).faces == []
