"""Pairs a simulated camera's images with their camera_info and stamps each pair once, on arrival, the way a
camera driver stamps a frame at capture. ROS-free.

The simulator in hil_sim/ stamps in its own time (seconds since its start) while the real drivers and TF run on
the wall clock, so its frames cannot be passed on with their stamps. The two topics arrive in either order;
a frame is matched to the info of the same source stamp."""
from collections import OrderedDict


class FramePairer:
    def __init__(self, max_pending=4):
        self.max_pending = max_pending   # unmatched source stamps kept (a few frames at the camera's rate)
        self._pending = OrderedDict()    # source stamp -> [arrival, image, info]
        self.dropped = 0                 # halves that never found their partner

    def add(self, source_stamp, arrival, image=None, info=None):
        """One image or one camera_info with its source stamp and arrival time; returns (stamp, image, info)
        once both halves of that frame are in (stamp = arrival of the first half), else None."""
        entry = self._pending.get(source_stamp)
        if entry is None:
            entry = self._pending[source_stamp] = [arrival, None, None]
            while len(self._pending) > self.max_pending:
                self._pending.popitem(last=False)
                self.dropped += 1
        if image is not None:
            entry[1] = image
        if info is not None:
            entry[2] = info
        if entry[1] is None or entry[2] is None:
            return None
        del self._pending[source_stamp]
        return entry[0], entry[1], entry[2]
