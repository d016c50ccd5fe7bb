"""HeadModel against its spec and against the real firmware's trajectory in simavr."""
import math

import pytest

from iana_camera_pan_tilt import protocol as p
from iana_camera_pan_tilt.firmware_sim import run
from iana_camera_pan_tilt.head_model import HeadModel
from iana_camera_pan_tilt.servo_mapping import AxisMapping

FULL = AxisMapping(-math.pi / 2, math.pi / 2)


def test_slew_limit_and_arrival():
    m = HeadModel(FULL, FULL, math.radians(100.0))
    m.set_goal(math.radians(90.0), math.radians(-45.0))
    m.advance(0.5)
    assert m.current[0] == pytest.approx(math.radians(50.0))
    assert m.current[1] == pytest.approx(math.radians(-45.0))
    assert m.moving
    m.advance(0.41)
    assert m.current == pytest.approx((math.radians(90.0), math.radians(-45.0))) and not m.moving


def test_partial_frames_accumulate():
    m = HeadModel(FULL, FULL, math.radians(100.0))
    m.set_goal(1.0, 0.0)
    for _ in range(10):
        m.advance(0.005)   # 50 ms in 5 ms slices: two whole frames
    assert m.current[0] == pytest.approx(2 * math.radians(2.0))


def test_clamp_and_nan():
    m = HeadModel(AxisMapping(-0.5, 0.5), AxisMapping(-0.2, 0.3), 1.0, initial=(2.0, -2.0))
    assert m.current == (0.5, -0.2)
    assert m.set_goal(-3.0, 0.1) is True and m.goal == (-0.5, 0.1)
    with pytest.raises(ValueError):
        m.set_goal(float('nan'), 0.0)
    assert m.goal == (-0.5, 0.1)
    with pytest.raises(ValueError):
        HeadModel(FULL, FULL, 0.0)


def test_same_trajectory_as_the_firmware():
    """Same goal at the same time: the model and the firmware's pulses agree within one step."""
    slew_cdeg = 10000
    r = run([(5, p.set_config(1, p.Config(0, 18000, 0, 18000, slew_cdeg, 0, 100))),
             (100, p.set_goal(2, 0, 13500))], 1.5)
    m = HeadModel(FULL, FULL, math.radians(slew_cdeg / 100.0))
    ack_us = r.replies(p.ACK, 2)[0].t_us
    m.set_goal(math.radians(-90.0), math.radians(45.0))
    t_model = ack_us
    step = math.radians(slew_cdeg / 100.0) * 0.02
    compared = 0
    for q in r.pulses:
        if q.axis != 'pan' or q.rise_us < ack_us:
            continue
        m.advance((q.rise_us - t_model) / 1e6)
        t_model = q.rise_us
        firmware_pan = FULL.to_joint((q.width_us - 1000.0) * 18.0)
        assert firmware_pan == pytest.approx(m.current[0], abs=step + math.radians(0.1))
        compared += 1
    assert compared > 60
