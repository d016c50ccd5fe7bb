"""Re-placing door signs when SLAM's map->odom jumps (loop closure), no ROS."""

import math

import pytest

from iana_text_recognition.door_sign_fusion import DoorSignMap, FusionConfig, Sighting
from iana_text_recognition.map_correction import (Correction, CorrectionConfig, CorrectionTracker, compose, inverse,
                                                  screw)


def sighting(x, y, yaw, travel):
    return Sighting('5.2C', ('Institut für 4D-Technologien',), x, y, 1.4, yaw, x + math.cos(yaw), y + math.sin(yaw),
                    yaw + math.pi, 0.9, 0.0, travel)


def test_compose_and_inverse_are_consistent():
    a = (1.0, -2.0, 0.7)
    identity = compose(a, inverse(a))
    assert identity == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)


def test_screw_full_share_is_the_rigid_motion_and_half_is_halfway():
    tx, ty, theta = 0.3, -0.2, 0.1
    x, y, yaw = screw(tx, ty, theta, 1.0, 2.0, 1.0, 0.5)
    c, s = math.cos(theta), math.sin(theta)
    assert (x, y) == pytest.approx((c * 2.0 - s * 1.0 + tx, s * 2.0 + c * 1.0 + ty))
    assert yaw == pytest.approx(0.6)
    # Twice half the screw is the whole screw.
    hx, hy, hyaw = screw(tx, ty, theta, 0.5, 2.0, 1.0, 0.5)
    hx, hy, hyaw = screw(tx, ty, theta, 0.5 / 0.5 * 0.5, hx, hy, hyaw)
    assert (hx, hy, hyaw) == pytest.approx((x, y, yaw))
    assert screw(tx, ty, theta, 0.0, 2.0, 1.0, 0.5) == (2.0, 1.0, 0.5)
    assert screw(0.4, 0.0, 0.0, 0.25, 2.0, 1.0, 0.5) == pytest.approx((2.1, 1.0, 0.5))


def test_tracker_reports_jumps_not_tracking_noise():
    tracker = CorrectionTracker(CorrectionConfig(jump_translation=0.05, jump_rotation=0.02))
    for i in range(11):
        tracker.add_odometry((i * 1.0, 0.0, 0.0))
    assert tracker.travel == pytest.approx(10.0)
    assert tracker.add_map_odom((0.0, 0.0, 0.0)) is None
    assert tracker.add_map_odom((0.01, 0.0, 0.001)) is None   # scan-matching creep
    jump = tracker.add_map_odom((0.31, -0.19, 0.001))
    assert jump is not None
    assert (jump.tx, jump.ty) == pytest.approx((0.3, -0.19), abs=1e-6)
    assert (jump.travel_from, jump.travel_to) == (0.0, pytest.approx(10.0))
    tracker.add_odometry((14.0, 0.0, 0.0))
    second = tracker.add_map_odom((0.31, -0.19, 0.05))
    assert second is not None and second.travel_from == pytest.approx(10.0) and second.travel_to == pytest.approx(14.0)
    with pytest.raises(ValueError):
        tracker.add_map_odom((float('nan'), 0.0, 0.0))
    with pytest.raises(ValueError):
        tracker.add_odometry((0.0, float('inf'), 0.0))


def test_share_grows_with_travel_since_the_previous_jump():
    c = Correction(1.0, 0.0, 0.0, 10.0, 20.0)
    assert c.share(5.0) == 0.0 and c.share(10.0) == 0.0
    assert c.share(15.0) == pytest.approx(0.5) and c.share(20.0) == 1.0 and c.share(25.0) == 1.0


def test_signs_move_by_their_share_and_old_ones_stay():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    old = signs.add(sighting(1.0, 6.0, math.pi / 2, travel=2.0))
    middle = signs.add(sighting(8.0, 6.0, math.pi / 2, travel=15.0))
    new = signs.add(sighting(14.0, 8.5, -math.pi / 2, travel=20.0))
    moved = signs.correct(Correction(0.2, -0.1, 0.0, 10.0, 20.0))
    assert {s.id for s in moved} == {middle.id, new.id}
    assert (old.x, old.y) == (1.0, 6.0)
    assert (middle.x, middle.y) == pytest.approx((8.1, 5.95))
    assert (new.x, new.y) == pytest.approx((14.2, 8.4))
    assert (new.approach_x, new.approach_y) == pytest.approx((14.2, 7.4))
    # A rotation turns the sign's normal with it; the label follows.
    signs.correct(Correction(0.0, 0.0, 0.1, 10.0, 20.0))
    assert new.yaw == pytest.approx(-math.pi / 2 + 0.1)
    label = [l for l in signs.labels() if l.text == '5.2C' and l.id // 16 == new.id][0]
    assert (label.x, label.y) == pytest.approx((new.x, new.y))


def test_loaded_signs_are_never_moved_by_this_runs_corrections():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    sign = signs.add(sighting(3.0, 6.0, math.pi / 2, travel=50.0))
    restored = DoorSignMap.from_dict(signs.to_dict(), signs.config)
    restored.forget_travel()
    assert restored.correct(Correction(1.0, 1.0, 0.0, 0.0, 1.0)) == []
    assert (restored.signs[0].x, restored.signs[0].y) == (sign.x, sign.y)


def test_files_without_travel_still_load():
    signs = DoorSignMap(FusionConfig(min_sightings=1, min_room_reads=1))
    signs.add(sighting(3.0, 6.0, math.pi / 2, travel=5.0))
    data = signs.to_dict()
    del data['signs'][0]['travel']
    assert DoorSignMap.from_dict(data, signs.config).signs[0].travel == 0.0
