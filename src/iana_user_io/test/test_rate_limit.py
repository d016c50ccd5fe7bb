"""Token bucket and change throttle with a fake clock."""
import pytest

from iana_user_io.rate_limit import ChangeThrottle, TokenBucket


class Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


def test_bucket_allows_burst_then_rate():
    clock = Clock()
    bucket = TokenBucket(rate=10.0, burst=5, clock=clock)
    assert [bucket.allow() for _ in range(6)] == [True] * 5 + [False]
    clock.now += 0.1  # one token back
    assert bucket.allow() and not bucket.allow()
    clock.now += 100.0  # refills only up to the burst
    assert sum(bucket.allow() for _ in range(20)) == 5


def test_bucket_rejects_bad_parameters():
    with pytest.raises(ValueError):
        TokenBucket(0.0, 5)
    with pytest.raises(ValueError):
        TokenBucket(1.0, 0.5)


def test_throttle_sends_latest_changed_value_at_most_once_per_interval():
    clock = Clock()
    throttle = ChangeThrottle(1.0, clock)
    assert throttle.due() is None
    throttle.offer("a", 1)
    assert throttle.due() == 1
    throttle.offer("a", 1)  # unchanged: never resent
    clock.now += 5.0
    assert throttle.due() is None
    throttle.offer("b", 2)
    throttle.offer("c", 3)  # a burst collapses into its latest value
    assert throttle.due() == 3
    throttle.offer("d", 4)
    clock.now += 0.5
    assert throttle.due() is None  # too soon
    clock.now += 0.5
    assert throttle.due() == 4
