"""Joint angles recovered from the simulated firmware's pulse log."""
import math
import threading

import pytest

from iana_camera_pan_tilt import protocol as p
from iana_camera_pan_tilt.firmware_sim import run
from iana_camera_pan_tilt.pulse_follower import PulseFollower, follow, width_to_cdeg
from iana_camera_pan_tilt.servo_mapping import AxisMapping

FULL = AxisMapping(-math.pi / 2, math.pi / 2)


def test_width_mapping():
    assert width_to_cdeg(1500.0) == 9000
    assert width_to_cdeg(900.0) == 0 and width_to_cdeg(2100.0) == 18000


def test_frames_complete_on_the_second_pulse_and_bad_lines_are_counted():
    f = PulseFollower(FULL, AxisMapping(-1.0, 1.0, direction=-1))
    assert f.feed('pan 20000.0 1500.0\n') is False
    assert f.feed('tilt 20000.0 1750.0\n') is True
    assert f.angles['pan'] == pytest.approx(0.0)
    assert f.angles['tilt'] == pytest.approx(-math.radians(45.0))
    assert f.feed('tilt 40000.0 1750.0\n') is False
    assert f.feed('garbage\n') is False and f.bad_lines == 1


def test_recovers_the_commanded_angle_from_firmware_pulses():
    r = run([(5, p.set_config(1, p.Config(0, 18000, 0, 18000, 60000, 0, 100))),
             (50, p.set_goal(2, FULL.to_servo(0.5), FULL.to_servo(-0.3)))], 0.5)
    f = PulseFollower(FULL, FULL)
    for q in r.pulses:
        f.feed('%s %.3f %.3f\n' % (q.axis, q.rise_us, q.width_us))
    # 0.5° = 9 µs: inside the ±10 µs pulse spec (the firmware's pulses are ~0.8 µs short).
    assert f.angles['pan'] == pytest.approx(0.5, abs=math.radians(0.5))
    assert f.angles['tilt'] == pytest.approx(-0.3, abs=math.radians(0.5))


def test_follow_yields_appended_lines(tmp_path):
    path = tmp_path / 'pulses.txt'
    stop = threading.Event()
    got = []

    def reader():
        for line in follow(str(path), stop.is_set, poll_sec=0.001):
            got.append(line)
            if len(got) == 2:
                stop.set()

    t = threading.Thread(target=reader)
    t.start()
    with open(path, 'w') as w:
        w.write('pan 1 15')
        w.flush()
        w.write('00\ntilt 1 1500\n')
        w.flush()
    t.join(timeout=5)
    stop.set()
    assert got == ['pan 1 1500\n', 'tilt 1 1500\n']
