import math

import pytest

from iana_sim.kinematics import DiffDrive, KobukiConfig, Pose2D, integrate_arc
from iana_sim.simulator import SimConfig, Simulator
from sim_worlds import box_room


def test_integrate_arc_matches_circle():
    # Quarter circle of radius 1 m from the origin heading +x ends at (1, 1) heading +y.
    pose = integrate_arc(Pose2D(0, 0, 0), v=1.0, w=1.0, dt=math.pi / 2)
    assert pose.x == pytest.approx(1.0, abs=1e-9)
    assert pose.y == pytest.approx(1.0, abs=1e-9)
    assert pose.yaw == pytest.approx(math.pi / 2, abs=1e-9)


def test_straight_line_when_not_turning():
    pose = integrate_arc(Pose2D(1, 2, math.pi / 4), v=0.5, w=0.0, dt=2.0)
    assert pose.x == pytest.approx(1 + math.cos(math.pi / 4), abs=1e-9)
    assert pose.y == pytest.approx(2 + math.sin(math.pi / 4), abs=1e-9)


def test_simulated_arc_follows_closed_form():
    # Fast acceleration so the robot is at speed almost at once; then it must drive the circle
    # x = r sin(wt), y = r (1 - cos(wt)) about its start, r = v / w.
    config = SimConfig(kobuki=KobukiConfig(linear_acceleration=1e6, angular_acceleration=1e6))
    world = box_room(size=20.0, start='[10.0, 8.0, 0.0]')
    sim = Simulator(world, config, seed=0)
    v, w = 0.4, 0.5
    steps = 150
    for _ in range(steps):
        sim.command_velocity(v, w)
        sim.step()
    t = steps * config.physics_dt
    r = v / w
    assert sim.pose.x == pytest.approx(10.0 + r * math.sin(w * t), abs=1e-6)
    assert sim.pose.y == pytest.approx(8.0 + r * (1 - math.cos(w * t)), abs=1e-6)
    assert sim.pose.yaw == pytest.approx(w * t, abs=1e-6)


def test_acceleration_limit_ramps_velocity():
    drive = DiffDrive(KobukiConfig(linear_acceleration=1.0, angular_acceleration=5.0))
    for _ in range(10):
        drive.update_velocity(0.7, 0.0, 0.02)
    assert drive.v == pytest.approx(0.2)
    for _ in range(100):
        drive.update_velocity(0.7, 0.0, 0.02)
    assert drive.v == pytest.approx(0.7)


def test_speed_limits_clamp_commands():
    drive = DiffDrive(KobukiConfig())
    assert drive.clamp_command(5.0, -20.0) == (0.7, -math.pi)


def test_distance_under_acceleration_matches_kinematics():
    # From rest with a = 1 m/s^2 to 0.5 m/s: 0.125 m while accelerating, then 0.5 m/s.
    config = SimConfig()
    world = box_room(size=20.0, start='[2.0, 10.0, 0.0]')
    sim = Simulator(world, config, seed=0)
    for _ in range(100):   # 2 s
        sim.command_velocity(0.5, 0.0)
        sim.step()
    expected = 0.125 + 0.5 * (2.0 - 0.5)
    assert sim.pose.x - 2.0 == pytest.approx(expected, abs=0.011)   # within one 20 ms step at 0.5 m/s


def test_command_timeout_stops_robot():
    world = box_room(size=20.0, start='[2.0, 10.0, 0.0]')
    sim = Simulator(world, SimConfig(), seed=0)
    sim.command_velocity(0.5, 0.0)
    for _ in range(100):
        sim.step()
    assert sim.drive.v == 0.0
    assert sim.pose.x < 2.0 + 0.5 * 0.6 + 0.01
