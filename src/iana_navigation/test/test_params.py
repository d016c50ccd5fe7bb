"""The node's durations: bad values give an error message and the default (no roscore)."""
import math

import pytest

from iana_navigation.params import checked_duration


@pytest.mark.parametrize("value", [-1.0, float("nan"), float("inf"), "two", None, [2.0]])
def test_a_bad_result_timeout_gives_an_error_and_the_default(value):
    seconds, error = checked_duration("result_timeout", value, 2.0, allow_zero=True)
    assert seconds == 2.0
    assert "result_timeout" in error and "2.00 s" in error


def test_zero_is_a_valid_result_timeout_but_not_a_valid_poll_period():
    assert checked_duration("result_timeout", 0.0, 2.0, allow_zero=True) == (0.0, None)
    seconds, error = checked_duration("poll_period", 0, 0.05)
    assert seconds == 0.05 and "poll_period" in error


def test_good_values_pass_unchanged_also_as_ints_and_numeric_strings():
    assert checked_duration("result_timeout", 3, 2.0, allow_zero=True) == (3.0, None)
    assert checked_duration("server_timeout", "7.5", 5.0) == (7.5, None)
    seconds, error = checked_duration("handover_timeout", 0.25, 10.0)
    assert math.isclose(seconds, 0.25) and error is None
