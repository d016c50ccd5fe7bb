"""The driver core against the emulator over a real pty (pyserial), no ROS."""
import math
import time

import numpy as np
import pytest
import serial

from iana_rplidar import protocol as p
from iana_rplidar.driver import LidarError, RplidarDriver
from iana_rplidar.emulator import RplidarEmulator


@pytest.fixture
def rig(tmp_path):
    link = str(tmp_path / 'rplidar')
    emu = RplidarEmulator(link, world='test_room', rate_hz=7.0, seed=2)
    emu.start()
    port = serial.Serial(link, 115200, timeout=0.02)
    yield emu, RplidarDriver(port)
    port.close()
    emu.stop()


def collect(drv, count, seconds=10.0):
    revs, end = [], time.monotonic() + seconds
    while len(revs) < count and time.monotonic() < end:
        revs += [r for r, _ in drv.poll()]
    return revs


def test_start_sequence_and_ranges_match_truth(rig):
    emu, drv = rig
    info, health = drv.start()
    assert info.model_name == 'A1M8' and health.status == p.HEALTH_GOOD
    assert emu.requests[:4] == [p.CMD_STOP, p.CMD_GET_INFO, p.CMD_GET_HEALTH, p.CMD_SCAN]
    revs = collect(drv, 2)
    assert len(revs) == 2
    truth = emu.truth()
    rel = []
    for rev in revs:
        assert 250 <= len(rev) <= 330           # 2000 samples/s at 7 Hz
        assert rev[0].start and not any(n.start for n in rev[1:])
        for n in rev:
            t = truth[int(n.angle * 10.0) % 3600]
            if n.distance > 0 and t > 0:
                rel.append(abs(n.distance / 1000.0 - t) / t)
    rel = np.array(rel)
    assert len(rel) > 400
    assert np.median(rel) < 0.01                 # emulated noise is 0.5 % (1 sigma)
    assert np.percentile(rel, 90) < 0.03         # corners: angle jitter within a sample


def test_garbage_is_survived_and_protection_stop_recovered(rig):
    emu, drv = rig
    drv.start()
    collect(drv, 1)
    emu.inject_garbage(37)
    revs = collect(drv, 3)
    assert len(revs) == 3 and drv.nodes.stats.rejected_bytes > 0
    emu.protection_stop()
    time.sleep(0.3)
    drv.poll()
    assert drv.stalled(0.2)
    drv.start()                                   # GET_HEALTH says error -> RESET -> scanning again
    assert p.CMD_RESET in emu.requests
    assert len(collect(drv, 1)) == 1


def test_stalled_motor_is_detected(rig):
    emu, drv = rig
    drv.start()
    collect(drv, 1)
    emu.stall(True)
    time.sleep(0.5)
    drv.poll()
    assert drv.stalled(0.3)


def test_silent_device_raises(tmp_path):
    class Silent:
        def write(self, b):
            pass

        def read(self, n):
            time.sleep(0.01)
            return b''
    with pytest.raises(LidarError):
        RplidarDriver(Silent(), response_timeout=0.2).start()


def test_ranges_follow_the_pose_from_the_next_revolution(tmp_path):
    emu = RplidarEmulator(str(tmp_path / 'l'), world='test_room')
    emu.scanning = True
    before = emu.truth()
    emu.nodes_for(0.05)
    emu.set_pose_from_start(0.5, 0.0, 0.0)
    mid = emu._ranges
    assert np.array_equal(mid, before)             # still the old revolution
    emu.nodes_for(1.0 / emu.rate_hz)               # wraps through 0 degrees
    after = emu._ranges
    assert not np.array_equal(after, before)
    assert np.array_equal(after, emu.truth())


def test_dead_sector_and_range_limit_give_no_return(tmp_path):
    """The mount column behind the robot (base-frame angle pi: lidar angle 180 deg, as rplidar_ros's
    ROS angle = pi - lidar angle and the 180 deg mount cancel) and walls beyond range_max come back as
    distance 0, like a real A1."""
    open_ = RplidarEmulator(str(tmp_path / 'a'), world='test_room')
    shadowed = RplidarEmulator(str(tmp_path / 'b'), world='test_room', dead_angle_width=math.radians(40.0),
                               range_max=3.0)
    full, cut = open_.truth(), shadowed.truth()
    tenth = np.arange(3600)
    behind = np.abs(tenth - 1800) < 190                    # within 19 deg of base angle pi
    assert np.all(full[behind] > 0.0) and np.all(cut[behind] == 0.0)
    ahead = np.abs(tenth - 1800) > 210
    assert np.all(cut[ahead][full[ahead] >= 3.0] == 0.0)
    near = ahead & (full > 0.0) & (full < 3.0)
    assert near.any() and np.allclose(cut[near], full[near], atol=1e-6)
