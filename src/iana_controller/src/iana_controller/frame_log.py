"""Stamps of the text node's results (texts_in_image), so ReadSign can wait for frames read
rather than for seconds: under load the text node reads fewer frames a second."""
import collections
import math
import threading


class FrameLog:
    """Thread-safe: ROS callbacks add, the task thread counts. Keeps the newest `size` stamps."""

    def __init__(self, size=100):
        self._stamps = collections.deque(maxlen=int(size))
        self._lock = threading.Lock()

    def add(self, stamp):
        """stamp [s]: the image's time (its header stamp); not finite or <= 0 (unstamped) is ignored."""
        stamp = float(stamp)
        if not math.isfinite(stamp) or stamp <= 0.0:
            return False
        with self._lock:
            self._stamps.append(stamp)
        return True

    def count_since(self, t):
        """Results of images taken at or after t [s]: a frame taken while driving there does not count."""
        with self._lock:
            return sum(1 for stamp in self._stamps if stamp >= t)
