import math
import random

import pytest

from iana_driver.random_explorer import (BACK_OFF, FORWARD, HALTED, ROTATE, RandomExplorer, RandomExplorerConfig,
                                         angular_velocity, forward_velocity)

DT = 0.1


def make(seed=1):
    return RandomExplorer(RandomExplorerConfig(), random.Random(seed))


def test_forward_velocity_thresholds_of_the_thesis():
    c = RandomExplorerConfig()
    assert forward_velocity(c, 5.0) == c.max_linear_velocity
    assert forward_velocity(c, 2.3) == c.max_linear_velocity
    assert forward_velocity(c, 2.0) == c.medium_linear_velocity
    assert forward_velocity(c, 1.3) == c.medium_linear_velocity
    assert forward_velocity(c, 1.0) == c.min_linear_velocity
    assert forward_velocity(c, 0.8) == c.min_linear_velocity
    assert forward_velocity(c, 0.5) == 0.0


def test_angular_velocity_slows_in_the_last_30_degrees():
    c = RandomExplorerConfig()
    assert angular_velocity(c, math.radians(29)) == c.min_angular_velocity
    assert angular_velocity(c, math.radians(-29)) == c.min_angular_velocity
    assert angular_velocity(c, math.radians(31)) == c.max_angular_velocity


def test_forward_ramps_up_with_linear_acceleration():
    e = make()
    v, w = e.step(DT)
    assert e.state == FORWARD and w == 0.0
    assert v == pytest.approx(0.2 * DT)
    for _ in range(100):
        v, _ = e.step(DT)
    assert v == pytest.approx(e.cfg.max_linear_velocity)
    e.set_min_distance(1.0)
    for _ in range(20):
        v, _ = e.step(DT)
    assert v == pytest.approx(e.cfg.min_linear_velocity)


@pytest.mark.parametrize("event", ["ahead", "cliff"])
def test_each_event_stops_and_starts_a_turn(event):
    e = make()
    for _ in range(30):
        e.step(DT)
    assert e.v > 0
    if event == "ahead":
        e.set_min_distance(0.5)
    elif event == "bumper":
        e.set_bumper(1, True)
    else:
        e.set_cliff(0, True)
    v, w = e.step(DT)
    assert e.state == ROTATE and v == 0.0
    assert abs(w) == pytest.approx(e.cfg.min_angular_velocity)
    assert math.pi / 6 <= abs(e.turn_target) <= math.pi


def test_wheel_drop_halts_until_raised_then_turns():
    e = make()
    for _ in range(30):
        e.step(DT)
    e.set_wheel_drop(0, True)
    assert e.step(DT) == (0.0, 0.0)
    assert e.state == HALTED
    for _ in range(10):
        assert e.step(DT) == (0.0, 0.0)
    e.set_wheel_drop(0, False)
    v, w = e.step(DT)
    assert e.state == ROTATE and v == 0.0 and w != 0.0


def test_turn_ends_at_the_random_angle_and_returns_forward():
    e = make(3)
    e.set_min_distance(0.3)
    e.step(DT)
    target = e.turn_target
    e.set_min_distance(5.0)
    integrated = 0.0
    for _ in range(2000):
        v, w = e.step(DT)
        integrated += w * DT
        if e.state == FORWARD:
            break
        assert v == 0.0
        assert abs(w) <= e.cfg.max_angular_velocity + 1e-9
    assert e.state == FORWARD
    # Overshoot is at most one step at MIN_ANGULAR_VEL.
    assert abs(integrated - target) <= e.cfg.min_angular_velocity * DT + 1e-9


def test_turn_uses_measured_yaw_when_given():
    e = make(4)
    e.set_min_distance(0.3)
    e.step(DT)
    e.set_min_distance(5.0)
    e.step(DT, yaw_change=e.turn_target)     # odometry says the whole turn is done
    assert e.state == FORWARD


def test_still_blocked_after_turn_draws_a_new_angle():
    e = make(5)
    e.set_min_distance(0.3)
    e.step(DT)
    assert e.turns == 1
    e.step(DT, yaw_change=e.turn_target)
    assert e.state == ROTATE and e.turns == 2


def test_nan_distance_is_rejected_and_keeps_the_last_value():
    e = make()
    e.set_min_distance(1.0)
    assert not e.set_min_distance(float("nan"))
    assert e.min_distance == 1.0
    assert e.set_min_distance(float("-inf"))
    assert e.collision_imminent()


def test_released_bumper_clears_the_collision():
    e = make()
    e.set_bumper(0, True)
    assert e.collision()
    e.set_bumper(0, False)
    assert not e.collision()


def test_bad_config_is_rejected():
    with pytest.raises(ValueError):
        RandomExplorer(RandomExplorerConfig(collision_ahead_threshold=3.0))
    with pytest.raises(ValueError):
        RandomExplorer(RandomExplorerConfig(max_linear_velocity=float("nan")))


def test_boxed_in_robot_creeps_out_after_a_full_turn():
    e = make(6)
    e.set_min_distance(0.5)               # every direction: below 0.8 m, above the 0.35 m escape threshold
    turned = 0.0
    for _ in range(5000):
        v, w = e.step(DT)
        turned += abs(w) * DT
        if v > 0:
            break
    assert v == pytest.approx(0.2 * DT)   # creeping, ramping toward min speed
    assert turned >= 2 * math.pi
    for _ in range(100):
        v, _ = e.step(DT)
        assert v <= e.cfg.min_linear_velocity + 1e-9
        if e.state != FORWARD:
            break
    assert e.state == ROTATE              # escape distance used up: the normal threshold applies again
    assert e.escape_left == 0.0


def test_escape_stops_at_the_escape_threshold():
    e = make(6)
    e.escape_left = 0.5
    e.set_min_distance(0.3)
    e.step(DT)
    assert e.state == ROTATE


def test_bumper_reverses_a_little_then_turns():
    e = make()
    for _ in range(30):
        e.step(DT)
    e.set_bumper(1, True)
    v, w = e.step(DT)
    assert e.state == BACK_OFF and v == -e.cfg.min_linear_velocity and w == 0.0
    reversed_m = -v * DT
    for _ in range(100):
        v, w = e.step(DT)
        if e.state != BACK_OFF:
            break
        reversed_m += -v * DT
    assert e.state == ROTATE and v == 0.0 and w != 0.0
    assert reversed_m == pytest.approx(e.cfg.back_off_distance, abs=e.cfg.min_linear_velocity * DT + 1e-9)


def test_bumper_still_pressed_after_the_turn_reverses_again():
    e = make(8)
    e.set_bumper(0, True)
    for _ in range(100):
        e.step(DT)
        if e.state == ROTATE:
            break
    e.step(DT, yaw_change=e.turn_target)
    assert e.state == BACK_OFF


def test_no_reversing_over_a_cliff():
    e = make()
    e.set_bumper(0, True)
    e.set_cliff(1, True)
    v, _ = e.step(DT)
    assert v == 0.0 and e.state == ROTATE
