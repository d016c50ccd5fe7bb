import math

import numpy as np
import pytest

from iana_sim.kinematics import KobukiConfig
from iana_sim.odometry import OdometryConfig
from iana_sim.simulator import SimConfig, Simulator
from iana_sim.geometry import wrap_angle
from sim_worlds import box_room


def _spin(seed, odometry, turns=5, rate=math.radians(30)):
    """Rotates in place like the thesis' gyro test (30 deg/s, 5 turns); returns the heading error [rad]."""
    config = SimConfig(odometry=odometry, kobuki=KobukiConfig(angular_acceleration=1e6))
    sim = Simulator(box_room(size=6.0, start='[3.0, 3.0, 0.0]'), config, seed=seed)
    steps = int(round(turns * 2 * math.pi / rate / config.physics_dt))
    unwrapped_true, unwrapped_odom = 0.0, 0.0
    last_true, last_odom = sim.pose.yaw, sim.odometry.pose.yaw
    for _ in range(steps):
        sim.command_velocity(0.0, rate)
        sim.step()
        unwrapped_true += wrap_angle(sim.pose.yaw - last_true)
        unwrapped_odom += wrap_angle(sim.odometry.pose.yaw - last_odom)
        last_true, last_odom = sim.pose.yaw, sim.odometry.pose.yaw
    assert unwrapped_true == pytest.approx(turns * 2 * math.pi, rel=1e-3)
    return unwrapped_odom - unwrapped_true


def test_gyro_drift_per_revolution_matches_parameter():
    odometry = OdometryConfig(gyro_drift_per_revolution=math.radians(2.0), gyro_noise_density=0.002)
    errors = np.array([_spin(seed, odometry) for seed in range(12)])
    per_rev = np.degrees(errors) / 5.0
    assert np.mean(per_rev) == pytest.approx(2.0, abs=0.05)
    # White gyro noise: heading std grows with sqrt(time): 0.002 * sqrt(60 s).
    expected_std = 0.002 * math.sqrt(60.0)
    assert np.std(errors, ddof=1) == pytest.approx(expected_std, rel=0.5)


def test_no_error_without_noise_and_drift():
    odometry = OdometryConfig(wheel_slip_std=0.0, gyro_drift_per_revolution=0.0, gyro_noise_density=0.0)
    assert abs(_spin(0, odometry, turns=1)) < 1e-9


def test_wheel_slip_distance_statistics():
    # Straight 3 m drive: each wheel's error ~ N(0, k^2 * 3 m) summed over steps, so the distance error
    # (mean of both wheels) has std k * sqrt(3 / 2).
    k = 0.02
    errors = []
    for seed in range(40):
        config = SimConfig(odometry=OdometryConfig(wheel_slip_std=k, gyro_drift_per_revolution=0.0,
                                                   gyro_noise_density=0.0))
        sim = Simulator(box_room(size=10.0, start='[1.0, 5.0, 0.0]'), config, seed=seed)
        while sim.pose.x < 4.0:
            sim.command_velocity(0.5, 0.0)
            sim.step()
        errors.append(sim.odometry.pose.x - (sim.pose.x - 1.0))
    errors = np.array(errors)
    distance = 3.0
    assert np.std(errors, ddof=1) == pytest.approx(k * math.sqrt(distance / 2.0), rel=0.35)
    assert abs(np.mean(errors)) < 3 * k * math.sqrt(distance / 2.0) / math.sqrt(len(errors))
