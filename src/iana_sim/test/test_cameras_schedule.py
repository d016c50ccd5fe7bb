import numpy as np
import pytest

from iana_sim.cameras import WIDE, ZOOM, RobotCameras
from iana_sim.config import camera_configs_from_params, sim_config_from_params
from iana_sim.simulator import Simulator
from sim_worlds import box_room


def _cameras(params):
    sim = Simulator(box_room(), sim_config_from_params({}), seed=0)
    return sim, RobotCameras(sim, camera_configs_from_params(params), '/nonexistent')


def test_frames_follow_their_rates():
    sim, cameras = _cameras({'wide_camera': {'rate': 10.0, 'width': 64, 'height': 36},
                             'zoom_camera': {'rate': 2.0, 'width': 64, 'height': 48}})
    counts = {WIDE: 0, ZOOM: 0}
    for _ in range(100):    # 2 s
        sim.step()
        for frame in cameras.due_frames():
            counts[frame.name] += 1
            assert frame.image.shape == (frame.model.height, frame.model.width, 3)
    assert counts == {WIDE: 21, ZOOM: 5}    # frames at t = 0 (first step) .. 2 s inclusive


def test_unwanted_frames_are_skipped_and_disabled_cameras_absent():
    sim, cameras = _cameras({'wide_camera': {'width': 64, 'height': 36}, 'zoom_camera': {'enabled': False}})
    assert list(cameras.renderers) == [WIDE]
    frames = []
    for _ in range(50):
        sim.step()
        frames += cameras.due_frames(wanted=set())
    assert frames == []


def test_unknown_camera_parameter_rejected():
    with pytest.raises(ValueError, match='wide_camera/zoom'):
        camera_configs_from_params({'wide_camera': {'zoom': 3}})


def test_unknown_sim_parameter_rejected():
    with pytest.raises(ValueError, match='lidar/beams'):
        sim_config_from_params({'lidar': {'beams': 10}})
    config = sim_config_from_params({'lidar': {'num_beams': 180}, 'physics_dt': 0.01})
    assert config.lidar.num_beams == 180 and config.physics_dt == 0.01


def test_lidar_unaffected_by_cameras():
    def scans(with_cameras):
        sim = Simulator(box_room(), sim_config_from_params({}), seed=4)
        cams = RobotCameras(sim, camera_configs_from_params(
            {'wide_camera': {'width': 64, 'height': 36}, 'zoom_camera': {'enabled': False}}), '/nonexistent')
        out = []
        for _ in range(60):
            result = sim.step()
            if with_cameras:
                cams.due_frames()
            if result.scan is not None:
                out.append(result.scan)
        return np.array(out)
    assert np.array_equal(scans(True), scans(False), equal_nan=True)
