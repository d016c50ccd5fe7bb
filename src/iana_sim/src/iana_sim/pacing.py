"""Keeps simulated time at real_time_factor times wall time (0: as fast as possible)."""
import time


class RealTimePacer:
    """Sleeps so that sim time advances real_time_factor times faster than wall time.

    If the simulation falls behind by more than max_lag of wall time it re-anchors instead of racing to catch
    up, so a stall (a slow camera frame, a loaded CPU) does not produce a burst of fast-forwarded time.
    """

    def __init__(self, real_time_factor, max_lag=0.5, clock=time.monotonic, sleep=time.sleep):
        self.real_time_factor = real_time_factor
        self.max_lag = max_lag
        self._clock = clock
        self._sleep = sleep
        self._anchor = None    # (wall, sim)

    def wait_until(self, sim_time):
        if self.real_time_factor <= 0.0:
            return
        now = self._clock()
        if self._anchor is None:
            self._anchor = (now, sim_time)
            return
        target = self._anchor[0] + (sim_time - self._anchor[1]) / self.real_time_factor
        if target > now:
            self._sleep(target - now)
        elif now - target > self.max_lag:
            self._anchor = (now, sim_time)
