"""Joint angles (REP 103, rad) to servo centidegrees and back."""
import math

import pytest

from iana_camera_pan_tilt.servo_mapping import AxisMapping, slew_to_servo


def test_centre_and_ends():
    a = AxisMapping(-math.pi / 2, math.pi / 2)
    assert a.to_servo(0.0) == 9000
    assert a.to_servo(math.pi / 2) == 18000 and a.to_servo(-math.pi / 2) == 0
    assert a.to_joint(4500) == pytest.approx(-math.pi / 4)


def test_direction_flips_the_servo_sense():
    a = AxisMapping(-1.0, 1.0, direction=-1)
    assert a.to_servo(math.radians(10)) == 8000
    assert a.to_joint(8000) == pytest.approx(math.radians(10))
    assert a.servo_limits() == (a.to_servo(1.0), a.to_servo(-1.0))


def test_round_trip_within_half_a_centidegree():
    a = AxisMapping(-1.2, 1.2)
    for rad in [-1.2, -0.3333, 0.0, 0.12345, 1.2]:
        assert a.to_joint(a.to_servo(rad)) == pytest.approx(rad, abs=math.radians(0.005))


def test_clamp_and_nan():
    a = AxisMapping(-0.5, 0.8)
    assert a.clamp(1.0) == (0.8, True)
    assert a.clamp(0.1) == (0.1, False)
    for bad in (float('nan'), float('inf')):
        with pytest.raises(ValueError):
            a.clamp(bad)


def test_bad_mappings_are_refused():
    with pytest.raises(ValueError):
        AxisMapping(0.5, -0.5)
    with pytest.raises(ValueError):
        AxisMapping(-2.0, 0.0)
    with pytest.raises(ValueError):
        AxisMapping(0.0, 1.0, direction=0)


def test_slew_conversion():
    assert slew_to_servo(math.radians(100)) == 10000
    with pytest.raises(ValueError):
        slew_to_servo(0.0)
