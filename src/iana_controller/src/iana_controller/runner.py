"""Calls TaskSystem.tick at a fixed rate (thesis §3.5.2: Update in a constant interval)."""
import logging
import time

_LOG = logging.getLogger("iana_controller")


class FixedRateRunner:
    """Ticks on absolute deadlines so the rate does not drift with the tick's own duration.

    A tick that overruns its slot is reported and the schedule restarts from now instead of
    bursting to catch up: a burst would deliver several updates with almost no time between
    them, which is worse for polling tasks than one late update.
    """

    def __init__(self, system, now, clock=time.monotonic, sleep=time.sleep, log=_LOG):
        """now(): the time handed to the tasks (ROS time in the node); clock/sleep: monotonic wall time."""
        self._system = system
        self._now = now
        self._clock = clock
        self._sleep = sleep
        self._log = log

    def run(self, should_stop):
        interval = self._system.update_interval
        deadline = self._clock()
        try:
            while not should_stop():
                self._system.tick(self._now())
                deadline += interval
                delay = deadline - self._clock()
                if delay > 0.0:
                    self._sleep(delay)
                elif -delay >= interval:
                    self._log.warning("controller tick overran its %.3f s slot by %.3f s" % (interval, -delay))
                    deadline = self._clock()
        finally:
            self._system.shutdown(self._now())
