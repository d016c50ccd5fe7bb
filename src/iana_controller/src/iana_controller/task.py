"""The task of the thesis' task system (§3.5.2): states, notifications, interruption, termination."""
import enum
from dataclasses import dataclass


class TaskState(enum.IntEnum):
    """Values equal iana_msgs/Task's constants, so the node copies them without a table."""

    PENDING = 0
    RUNNING = 1
    INTERRUPTED = 2
    SHUTDOWN = 3


@dataclass(frozen=True)
class Outcome:
    """How a task ended; reason is shown to the user when it failed by itself.

    cancelled: ended from outside (cancel command, person left, system shutdown), not a failure.
    """

    succeeded: bool
    reason: str = ""
    cancelled: bool = False


class Task:
    """Base class of every task.

    The task system owns ``state``, ``id`` and ``created`` and calls the ``on_*``
    notifications; a task only reads them and ends itself with ``terminate()``.
    Every notification receives ``now``, the controller's clock in seconds (ROS time in
    the node, so simulated time works).
    """

    type_name = "Task"

    def __init__(self, description=""):
        self.id = None
        self.created = None
        self.state = TaskState.PENDING
        self.description = description
        self._outcome = None

    # -- termination (thesis §3.5.2.4: the Terminated flag) --------------------------
    @property
    def terminated(self):
        return self._outcome is not None

    @property
    def outcome(self):
        return self._outcome

    def terminate(self, succeeded=True, reason="", cancelled=False):
        """Ask the task system to end this task; the first call decides the outcome."""
        if self._outcome is None:
            self._outcome = Outcome(bool(succeeded), reason, bool(cancelled))

    # -- interruption (thesis §3.5.2.3) ------------------------------------------------
    def interruptible_by(self, task):
        """A task that does not say otherwise cannot be interrupted."""
        return False

    # -- work that follows a successful end --------------------------------------------
    def follow_ups(self):
        """Tasks the task system admits after this one ended by itself (greet, then ask the name).

        Not called when the task was cancelled or the system shut down."""
        return []

    # -- notifications (thesis §3.5.2.2) -----------------------------------------------
    def on_start(self, now):
        pass

    def on_update(self, now):
        pass

    def on_interrupt(self, now):
        pass

    def on_resume(self, now):
        pass

    def on_shutdown(self, now):
        pass

    def __repr__(self):
        return "%s#%s(%s)" % (self.type_name, self.id, self.state.name)
