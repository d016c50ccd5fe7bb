"""Only one driver at a time (thesis 3.6): whoever wants the base acquires it; the current holder is asked
to stop and the newcomer waits until it has released (its downstream goal cancelled and finished)."""
import threading


class Lease:
    def __init__(self, name):
        self.name = name
        self._stop = threading.Event()

    @property
    def stop_requested(self):
        return self._stop.is_set()


class DriverArbiter:
    def __init__(self):
        self._cond = threading.Condition()
        self._holder = None
        self.history = []      # names in the order they were granted (tests, diagnostics)

    @property
    def holder(self):
        with self._cond:
            return self._holder.name if self._holder else None

    def acquire(self, name, timeout=None):
        """A Lease once the previous holder released, or None after timeout s."""
        lease = Lease(name)
        with self._cond:
            if self._holder is not None:
                self._holder._stop.set()
            ok = self._cond.wait_for(lambda: self._holder is None, timeout)
            if not ok:
                return None
            self._holder = lease
            self.history.append(name)
            return lease

    def release(self, lease):
        with self._cond:
            if self._holder is lease:
                self._holder = None
                self._cond.notify_all()
