import math

import numpy as np
import pytest

from iana_sim.lidar import Lidar, LidarConfig
from iana_sim.simulator import SimConfig, Simulator
from iana_sim.world_loader import parse_world
from iana_sim.world_state import WorldState
from sim_worlds import box_room

EXACT = dict(range_noise_fraction=0.0, dropout_probability=0.0)


def _beam_world_angles(lidar, yaw):
    return lidar.beam_angles + lidar.config.mount_yaw + yaw


def _analytic_box_ranges(x, y, angles, size):
    """Ray from (x, y) to the inside of the square [0, size]^2."""
    c, s = np.cos(angles), np.sin(angles)
    with np.errstate(divide='ignore'):
        tx = np.where(c > 0, (size - x) / c, np.where(c < 0, -x / c, np.inf))
        ty = np.where(s > 0, (size - y) / s, np.where(s < 0, -y / s, np.inf))
    return np.minimum(tx, ty)


def test_ranges_match_analytic_box():
    lidar = Lidar(LidarConfig(dead_angle_width=0.0, **EXACT))
    state = WorldState(box_room(size=4.0))
    x, y, yaw = 1.3, 2.4, 0.7
    ranges = lidar.scan(state, x, y, yaw, np.random.default_rng(0))
    expected = _analytic_box_ranges(x, y, _beam_world_angles(lidar, yaw), 4.0)
    assert np.allclose(ranges, expected, atol=1e-5)


def test_beam_zero_points_backwards():
    lidar = Lidar(LidarConfig(dead_angle_width=0.0, **EXACT))
    state = WorldState(box_room(size=4.0))
    # Robot at x = 1 facing +x: behind it the wall is 1 m away, ahead 3 m.
    ranges = lidar.scan(state, 1.0, 2.0, 0.0, np.random.default_rng(0))
    zero = int(np.argmin(np.abs(lidar.beam_angles)))
    front = int(np.argmin(np.abs(np.abs(lidar.beam_angles) - math.pi)))
    assert ranges[zero] == pytest.approx(1.0, abs=1e-5)
    assert ranges[front] == pytest.approx(3.0, abs=1e-5)


def test_dead_angle_is_behind_the_robot():
    width = math.radians(40)
    lidar = Lidar(LidarConfig(dead_angle_width=width, **EXACT))
    state = WorldState(box_room(size=4.0))
    ranges = lidar.scan(state, 2.0, 2.0, 1.0, np.random.default_rng(0))
    dead = np.isnan(ranges)
    # In the laser frame "behind the robot" is around beam angle 0 (laser rotated 180 deg).
    assert np.all(np.abs(lidar.beam_angles[dead]) <= width / 2 + 1e-9)
    assert dead.sum() == pytest.approx(40, abs=1)
    assert np.all(np.isfinite(ranges[~dead]))


def test_glass_is_invisible_but_wall_behind_is_seen():
    world = parse_world("""
walls:
  - points: [[-5, -5], [10, -5], [10, 5], [-5, 5]]
    closed: true
  - points: [[2, -5], [2, 5]]
    material: glass
""")
    lidar = Lidar(LidarConfig(dead_angle_width=0.0, **EXACT))
    ranges = lidar.scan(WorldState(world), 0.0, 0.0, 0.0, np.random.default_rng(0))
    front = int(np.argmin(np.abs(np.abs(lidar.beam_angles) - math.pi)))
    assert ranges[front] == np.inf             # the glass at 2 m is not seen, the wall at 10 m is out of range
    lidar_far = Lidar(LidarConfig(dead_angle_width=0.0, range_max=12.0, **EXACT))
    far = lidar_far.scan(WorldState(world), 0.0, 0.0, 0.0, np.random.default_rng(0))
    assert far[front] == pytest.approx(10.0, abs=1e-5)


def test_too_close_and_out_of_range_follow_rep117():
    lidar = Lidar(LidarConfig(dead_angle_width=0.0, range_max=3.0, **EXACT))
    state = WorldState(box_room(size=4.0))
    ranges = lidar.scan(state, 0.1, 2.0, 0.0, np.random.default_rng(0))   # 0.1 m in front of the west wall
    zero = int(np.argmin(np.abs(lidar.beam_angles)))
    front = int(np.argmin(np.abs(np.abs(lidar.beam_angles) - math.pi)))
    assert ranges[zero] == -np.inf
    assert ranges[front] == np.inf


def test_person_is_seen_as_circle():
    world = box_room(size=10.0, extra="""
people:
  - name: P
    faces: none
    radius: 0.25
    path: [[5.0, 2.0]]
""")
    lidar = Lidar(LidarConfig(dead_angle_width=0.0, **EXACT))
    ranges = lidar.scan(WorldState(world), 2.0, 2.0, 0.0, np.random.default_rng(0))
    front = int(np.argmin(np.abs(np.abs(lidar.beam_angles) - math.pi)))
    assert ranges[front] == pytest.approx(3.0 - 0.25, abs=1e-5)


def test_noise_has_configured_spread():
    lidar = Lidar(LidarConfig(dead_angle_width=0.0, range_noise_fraction=0.01, dropout_probability=0.0))
    state = WorldState(box_room(size=4.0))
    rng = np.random.default_rng(3)
    true = lidar.true_ranges(state, 2.0, 2.0, 0.0)
    rel = np.concatenate([(lidar.scan(state, 2.0, 2.0, 0.0, rng) - true) / true for _ in range(20)])
    assert np.std(rel) == pytest.approx(0.01, rel=0.1)


def test_same_seed_gives_identical_scans():
    def scans(seed):
        sim = Simulator(box_room(size=6.0, extra="""
obstacles:
  - box: [4.5, 4.5, 0.5, 0.5]
"""), SimConfig(), seed=seed)
        out = []
        for i in range(200):
            sim.command_velocity(0.3, 0.4)
            result = sim.step()
            if result.scan is not None:
                out.append(result.scan)
        return np.array(out)
    a, b, c = scans(7), scans(7), scans(8)
    assert a.shape == b.shape and len(a) >= 20
    assert np.array_equal(a, b, equal_nan=True)
    assert not np.array_equal(a, c, equal_nan=True)


def test_scan_rate_is_seven_hz():
    sim = Simulator(box_room(), SimConfig(), seed=0)
    count = sum(sim.step().scan is not None for _ in range(500))   # 10 s
    assert count == pytest.approx(70, abs=1)


def test_grid_world_ranges(tmp_path):
    # A 4 m x 4 m room drawn as a 0.05 m occupancy image: walls one cell thick on the border.
    import cv2
    img = np.full((80, 80), 254, np.uint8)
    img[0, :] = img[-1, :] = img[:, 0] = img[:, -1] = 0
    cv2.imwrite(str(tmp_path / 'room.pgm'), img)
    (tmp_path / 'room.yaml').write_text('image: room.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n'
                                        'negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n')
    world = parse_world('occupancy: room.yaml\n', str(tmp_path / 'w.yaml'))
    lidar = Lidar(LidarConfig(dead_angle_width=0.0, **EXACT))
    ranges = lidar.scan(WorldState(world), 2.0, 2.0, 0.0, np.random.default_rng(0))
    front = int(np.argmin(np.abs(np.abs(lidar.beam_angles) - math.pi)))
    # Free space ends at x = 3.95 (the last cell is the wall): 1.95 m, to half a sample step.
    assert ranges[front] == pytest.approx(1.95, abs=0.02)


def test_obstacles_below_the_beam_are_not_seen():
    # Laser at 0.39 m: a 0.3 m box passes under the beam, a 0.5 m box is seen.
    lidar = Lidar(LidarConfig(dead_angle_width=0.0, **EXACT))
    front = int(np.argmin(np.abs(np.abs(lidar.beam_angles) - math.pi)))
    for height, expected in ((0.3, 4.0 - 1.0), (0.5, 2.5 - 1.0 - 0.25)):
        world = box_room(size=4.0, start='[1.0, 2.0, 0.0]', extra="""
obstacles:
  - {box: [2.5, 2.0, 0.5, 0.5], height: %f}
""" % height)
        ranges = lidar.scan(WorldState(world), 1.0, 2.0, 0.0, np.random.default_rng(0))
        assert ranges[front] == pytest.approx(expected, abs=1e-5)
