import math

import pytest

from iana_kobuki import protocol as p
from iana_kobuki.emulator import KobukiEmulator
from iana_kobuki.odometry import KobukiOdometry


def run(emu, odo, finder, seconds, cmd=None):
    for _ in range(int(round(seconds / 0.02))):
        if cmd is not None:
            emu.handle_payload(p.base_control(*p.velocity_to_base_control(*cmd)))
        emu.step(0.02)
        for payload in finder.feed(emu.feedback_frame()):
            fb = p.decode_feedback(payload)
            odo.update(fb.core, fb.inertial)


def test_driver_odometry_follows_emulated_base(tmp_path):
    emu = KobukiEmulator(str(tmp_path / 'kobuki'), seed=1)
    odo, finder = KobukiOdometry(), p.PacketFinder()
    run(emu, odo, finder, 0.1)
    run(emu, odo, finder, 3.0, (0.2, 0.3))
    s = odo.state
    assert emu.pose.x > 0.3
    assert s.x == pytest.approx(emu.pose.x, abs=0.01)
    assert s.y == pytest.approx(emu.pose.y, abs=0.01)
    assert s.yaw == pytest.approx(emu.pose.yaw, abs=math.radians(0.5))


def test_version_answered_and_faults_counted(tmp_path):
    emu = KobukiEmulator(str(tmp_path / 'kobuki'))
    emu.handle_payload(p.request_extra())
    finder = p.PacketFinder()
    fb = p.decode_feedback(finder.feed(emu.feedback_frame())[0])
    assert str(fb.firmware_version) == '1.2.0' and fb.udid is not None
    emu.corrupt_checksums(2)
    emu.drop_bytes(5)
    out = [finder.feed(emu.feedback_frame()) for _ in range(4)]
    # frame 1 lost its header (dropped bytes: skipped as garbage), frame 2 fails its checksum
    assert finder.stats.checksum_errors == 1
    assert [len(o) for o in out] == [0, 0, 1, 1]


def test_pty_link(tmp_path):
    import os
    import select
    link = str(tmp_path / 'kobuki')
    emu = KobukiEmulator(link)
    emu.start()
    try:
        fd = os.open(link, os.O_RDWR | os.O_NOCTTY)
        finder, got = p.PacketFinder(), []
        while len(got) < 3:
            select.select([fd], [], [], 1.0)
            got += finder.feed(os.read(fd, 1024))
        os.write(fd, p.frame(p.base_control(200, 0)))
        for _ in range(50):
            select.select([fd], [], [], 0.1)
            os.read(fd, 1024)
            if emu.wheel_cmd == (0.2, 0.2):
                break
        assert emu.wheel_cmd == (0.2, 0.2)
        os.close(fd)
    finally:
        emu.stop()
    assert not os.path.lexists(link)


def test_external_physics_turns_true_motion_into_encoders_and_gyro(tmp_path):
    """Hardware in the loop: poses from outside (here an exact arc, then a spin and a reverse) become
    ticks and gyro readings from which the driver's odometry recovers the motion; the commanded velocity
    is handed out for the external engine."""
    from iana_sim.kinematics import Pose2D, integrate_arc
    emu = KobukiEmulator(str(tmp_path / 'kobuki'), seed=2, gyro_noise_deg=0.0)
    odo, finder = KobukiOdometry(), p.PacketFinder()
    emu.handle_payload(p.base_control(*p.velocity_to_base_control(0.25, 0.4)))
    v, w = emu.commanded_velocity()
    assert v == pytest.approx(0.25, abs=0.002) and w == pytest.approx(0.4, abs=0.01)
    pose = Pose2D()
    for v, w, seconds in ((0.25, 0.4, 4.0), (0.0, -1.2, 2.0), (-0.1, 0.0, 1.5)):
        for _ in range(int(round(seconds / 0.02))):
            pose = integrate_arc(pose, v, w, 0.02)
            emu.set_true_pose(pose.x, pose.y, pose.yaw, 0.02)
            emu.step(0.02)
            for payload in finder.feed(emu.feedback_frame()):
                fb = p.decode_feedback(payload)
                odo.update(fb.core, fb.inertial)
    s = odo.state
    assert math.hypot(pose.x, pose.y) > 0.8
    assert s.x == pytest.approx(pose.x, abs=0.01) and s.y == pytest.approx(pose.y, abs=0.01)
    assert math.cos(s.yaw - pose.yaw) == pytest.approx(1.0, abs=1e-4)
    assert s.v == pytest.approx(-0.1, abs=0.02)


def test_odometry_noise_drifts_like_the_simulator(tmp_path):
    """With iana_sim's odometry errors the gyro's scale error turns into heading drift in proportion to the
    angle turned (2 deg per revolution), and the encoders disagree with the true travel by wheel slip."""
    from iana_sim.kinematics import Pose2D, integrate_arc
    from iana_sim.odometry import OdometryConfig
    noise = OdometryConfig(wheel_slip_std=0.01, gyro_drift_per_revolution=math.radians(2.0), gyro_noise_density=0.0)
    emu = KobukiEmulator(str(tmp_path / 'kobuki'), seed=3, gyro_noise_deg=0.0, odometry_noise=noise)
    odo, finder = KobukiOdometry(), p.PacketFinder()
    pose, turned = Pose2D(), 0.0
    for v, w, seconds in ((0.0, 0.0, 0.1), (0.0, 1.0, 4 * math.pi), (0.3, 0.0, 10.0)):   # at rest first: the
        # driver takes its heading offset from the first packet   # two revolutions, then 3 m straight
        for _ in range(int(round(seconds / 0.02))):
            pose = integrate_arc(pose, v, w, 0.02)
            turned += abs(w) * 0.02
            emu.set_true_pose(pose.x, pose.y, pose.yaw, 0.02)
            emu.step(0.02)
            for payload in finder.feed(emu.feedback_frame()):
                fb = p.decode_feedback(payload)
                odo.update(fb.core, fb.inertial)
    s = odo.state
    heading_error = math.atan2(math.sin(s.yaw - pose.yaw), math.cos(s.yaw - pose.yaw))
    assert heading_error == pytest.approx(math.radians(2.0) * turned / (2 * math.pi), abs=math.radians(0.1))
    travelled = math.hypot(s.x, s.y)
    # slip: not exact, but within a few sigma (0.01 m * sqrt(3 m) per wheel) of the true 3 m
    assert travelled != pytest.approx(math.hypot(pose.x, pose.y), abs=1e-4)
    assert travelled == pytest.approx(math.hypot(pose.x, pose.y), abs=0.06)


def test_external_physics_stamps_packets_with_the_pose_time(tmp_path):
    """True poses arrive asynchronously to the 50 Hz feedback (here 0, 1 or 2 simulator steps per frame): the
    driver's velocity must stay the true 0.3 m/s, not jump between 0, 0.3 and 0.6 m/s."""
    from iana_sim.kinematics import Pose2D, integrate_arc
    emu = KobukiEmulator(str(tmp_path / 'kobuki'), seed=4, gyro_noise_deg=0.0)
    odo, finder = KobukiOdometry(), p.PacketFinder()
    pose, speeds = Pose2D(), []
    for k in range(150):
        for _ in range((0, 1, 2, 1)[k % 4]):
            pose = integrate_arc(pose, 0.3, 0.0, 0.02)
            emu.set_true_pose(pose.x, pose.y, pose.yaw, 0.02)
        emu.step(0.02)
        for payload in finder.feed(emu.feedback_frame()):
            fb = p.decode_feedback(payload)
            speeds.append(odo.update(fb.core, fb.inertial).v)
    assert len(speeds) == 150
    assert max(speeds[5:]) == pytest.approx(0.3, abs=0.03)
    assert min(speeds[5:]) == pytest.approx(0.3, abs=0.03)
    assert odo.state.x == pytest.approx(pose.x, abs=0.01)
