"""Per-client rate limiting (token bucket) and send throttling, with an injectable clock (no ROS)."""
import time
from typing import Callable, Optional


class TokenBucket:
    """Allows `rate` events per second on average and bursts of up to `burst` events.

    Args:
        rate: refill rate [events/s], > 0.
        burst: bucket size [events], >= 1.
        clock: monotonic time source [s].
    """

    def __init__(self, rate: float, burst: float, clock: Callable[[], float] = time.monotonic):
        if not rate > 0 or not burst >= 1:
            raise ValueError("rate must be > 0 and burst >= 1")
        self._rate = rate
        self._burst = burst
        self._clock = clock
        self._tokens = float(burst)
        self._last = clock()

    def allow(self) -> bool:
        """Takes one token if there is one; returns whether the event may pass."""
        now = self._clock()
        self._tokens = min(self._burst, self._tokens + (now - self._last) * self._rate)
        self._last = now
        if self._tokens >= 1.0:
            self._tokens -= 1.0
            return True
        return False


class ChangeThrottle:
    """Passes a value on only when it differs from the last one passed and at most once per interval.

    offer() stores the newest value; due() returns it once it is different from what was last sent
    and `min_interval` [s] has passed since, so a burst of updates collapses into its latest value.
    """

    def __init__(self, min_interval: float, clock: Callable[[], float] = time.monotonic):
        self._min_interval = min_interval
        self._clock = clock
        self._pending = None
        self._pending_key = None
        self._sent_key = None
        self._sent_at: Optional[float] = None

    def offer(self, key, value) -> None:
        """Stores `value`; `key` identifies its content (equal keys = unchanged)."""
        self._pending_key = key
        self._pending = value

    def due(self):
        """Returns the pending value if it must be sent now, else None."""
        if self._pending_key is None or self._pending_key == self._sent_key:
            return None
        now = self._clock()
        if self._sent_at is not None and now - self._sent_at < self._min_interval:
            return None
        self._sent_key, self._sent_at = self._pending_key, now
        value, self._pending = self._pending, None
        return value
