import math

import pytest

from iana_kobuki import protocol as p
from iana_kobuki.odometry import KobukiOdometry, TICK_TO_RAD, WHEEL_RADIUS, delta_u16
from iana_kobuki.smoother import CommandWatchdog, SmootherConfig, VelocitySmoother

TICKS_PER_M = 1.0 / (TICK_TO_RAD * WHEEL_RADIUS)


def test_tick_constant_matches_documented_ticks_per_mm():
    assert TICKS_PER_M / 1000.0 == pytest.approx(11.7244, abs=1e-3)   # kobuki_documentation conversions


def test_delta_wraps():
    assert delta_u16(2, 65534) == 4
    assert delta_u16(65534, 2) == -4


def core(l, r, t):
    return p.CoreSensors(time_stamp=t & 0xFFFF, left_encoder=int(l) & 0xFFFF, right_encoder=int(r) & 0xFFFF)


def test_straight_line_across_encoder_wrap():
    odo = KobukiOdometry()
    start = 65000
    odo.update(core(start, start, 100), p.Inertial(0, 0))
    for k in range(1, 51):   # 1 s at 0.2 m/s
        ticks = start + 0.2 * 0.02 * k * TICKS_PER_M
        s = odo.update(core(ticks, ticks, 100 + 20 * k), p.Inertial(0, 0))
    assert s.x == pytest.approx(0.2, abs=1e-3) and s.y == pytest.approx(0.0, abs=1e-9)
    assert s.v == pytest.approx(0.2, abs=0.01)


def test_heading_comes_from_gyro_relative_to_first_reading():
    odo = KobukiOdometry()
    odo.update(core(0, 0, 0), p.Inertial(9000, 0))          # starts at 90 deg: that is the zero
    s = odo.update(core(0, 0, 20), p.Inertial(9000 + 4500, 100))
    assert s.yaw == pytest.approx(math.radians(45))
    assert s.w == pytest.approx(math.radians(1.0))
    odo.reset()
    s = odo.update(core(0, 0, 40), p.Inertial(0, 0))
    assert s.yaw == pytest.approx(0.0) and s.x == 0.0


def test_encoder_heading_without_imu():
    odo = KobukiOdometry(use_imu_heading=False)
    odo.update(core(0, 0, 0))
    arc = math.pi / 2 * 0.115        # quarter turn on the spot: each wheel travels (b/2) * angle
    s = odo.update(core(-arc * TICKS_PER_M, arc * TICKS_PER_M, 20))
    assert s.yaw == pytest.approx(math.pi / 2, abs=1e-3)


def test_smoother_respects_accel_and_decel_limits():
    sm = VelocitySmoother()
    for _ in range(10):
        v, w = sm.step(1.0, 10.0, 0.1)
    assert v == pytest.approx(0.5) and w == pytest.approx(math.pi)       # 0.5 m/s^2 for 1 s; w clamped
    v, w = sm.step(0.0, 0.0, 0.1)
    assert v == pytest.approx(0.44) and w == pytest.approx(math.pi - 0.42)  # 0.6 m/s^2, 4.2 rad/s^2
    sm = VelocitySmoother(SmootherConfig())
    sm.v = 0.3
    v, _ = sm.step(-0.3, 0.0, 0.1)          # reversing brakes with the deceleration limit
    assert v == pytest.approx(0.24)


def test_smoother_without_acceleration_limit_only_clamps_speeds():
    sm = VelocitySmoother(SmootherConfig(limit_acceleration=False))
    assert sm.step(0.4, -1.0, 0.02) == (0.4, -1.0)       # no ramp: the target at once
    assert sm.step(2.0, 10.0, 0.02) == (0.7, math.pi)    # but never beyond the Kobuki's top speeds
    assert sm.step(0.0, 0.0, 0.02) == (0.0, 0.0)


def test_watchdog_times_out_and_rejects_nan():
    wd = CommandWatchdog(0.6)
    assert wd.command(0.0) == (0.0, 0.0)
    assert wd.set(0.2, 0.1, 10.0)
    assert wd.command(10.5) == (0.2, 0.1)
    assert wd.command(10.61) == (0.0, 0.0)
    assert not wd.set(float('nan'), 0.0, 11.0)
    assert wd.command(11.1) == (0.0, 0.0)
