"""ReadSign: a detour of an exploration to a door-sign viewpoint, so the zoom camera can read it.

iana_text_recognition publishes where base_footprint should stand to see a sign that is not
read yet; this task drives there, waits until the sign is read (its viewpoint leaves the list),
the text node has read a given number of frames taken there, or the dwell time (a cap) is over,
and reports the viewpoint as visited however it ended, so the text side does not ask again.
Counting frames rather than seconds: under load the text node reads fewer frames a second, and
a fixed wait then left viewpoints after one frame or none (full-stack runs of issue 9).
"""
from iana_controller.ports import GoToGoal
from iana_controller.tasks.base import ActionStep, IanaTask
from iana_controller.validation import normalised_pose


class ReadSignTask(IanaTask):
    type_name = "ReadSign"
    # Not reaching a viewpoint is not the user's problem: logged, not published as an error.
    reports_failures = False

    def __init__(self, viewpoint, go_to_port, server_timeout, dwell, still_unread, report_visited,
                 frames_read_since=None, frames=0):
        """viewpoint: ports.Pose; dwell [s]: longest wait at the viewpoint;
        still_unread() -> bool: the viewpoint is still in the latest list;
        report_visited(viewpoint): called once, when the task shuts down;
        frames_read_since(t) -> int: OCR results of images taken at or after t [s];
        frames: leave after that many results from the viewpoint (0 or no counter: the dwell only)."""
        super().__init__("read the door sign seen from (%.2f, %.2f)" % (viewpoint.x, viewpoint.y))
        self.viewpoint = viewpoint
        self._nav = ActionStep(go_to_port, "go_to", server_timeout)
        self._dwell = float(dwell)
        self._still_unread = still_unread
        self._report_visited = report_visited
        self._frames_read_since = frames_read_since if int(frames) > 0 else None
        self._frames = int(frames)
        self._dwell_since = None  # time of arrival; None while driving

    def _approach(self, now):
        self._dwell_since = None
        if not self._still_unread():  # read on the way (or meanwhile): nothing left to do
            self.terminate(True, "sign already read")
            return
        self._nav.begin(GoToGoal(normalised_pose(self.viewpoint)), now)

    def on_start(self, now):
        self._approach(now)

    def on_resume(self, now):
        # A greeting may have turned the robot or the camera: stand at the viewpoint again.
        self._approach(now)

    def on_update(self, now):
        if self._dwell_since is None:
            outcome = self._nav.poll(now)
            if outcome is None:
                return
            if not outcome.succeeded:
                self.terminate(False, outcome.reason)
                return
            self._dwell_since = now
        if not self._still_unread():
            self.terminate(True, "sign read")
        elif self._frames_read_since is not None and self._frames_read() >= self._frames:
            self.terminate(True, "sign not read in %d frames" % self._frames)
        elif now - self._dwell_since >= self._dwell:
            self.terminate(True, "sign not read within %.1f s" % self._dwell)

    def _frames_read(self):
        try:
            return int(self._frames_read_since(self._dwell_since))
        except Exception:  # a broken counter must not end the detour early: the dwell still caps it
            return 0

    def on_interrupt(self, now):
        self._nav.cancel()
        self._dwell_since = None

    def on_shutdown(self, now):
        self._nav.cancel()
        self._report_visited(self.viewpoint)
