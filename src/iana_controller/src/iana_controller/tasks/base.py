"""Common base of IANA's tasks: interruption follows the thesis' table."""
from iana_controller import interrupt_rules
from iana_controller.ports import GoalStatus
from iana_controller.task import Outcome, Task


class IanaTask(Task):
    def interruptible_by(self, task):
        return interrupt_rules.may_interrupt(self.type_name, task.type_name)


class ActionStep:
    """One goal of one action, with the timeout for a server that is missing or died."""

    def __init__(self, port, name, server_timeout):
        """server_timeout [s]: how long the goal may wait for a connected server."""
        self._port = port
        self._name = name
        self._server_timeout = server_timeout
        self._handle = None
        self._waiting_since = None

    @property
    def active(self):
        return self._handle is not None

    def begin(self, goal, now):
        self.cancel()
        self._handle = self._port.send(goal)
        self._waiting_since = None

    def poll(self, now):
        """None while the goal runs, else the Outcome (and the step is no longer active)."""
        if self._handle is None:
            return None
        status = self._handle.status()
        if status == GoalStatus.SUCCEEDED:
            self._handle = None
            return Outcome(True)
        if status == GoalStatus.FAILED:
            message = self._handle.message
            self._handle = None
            return Outcome(False, "%s failed: %s" % (self._name, message or "no reason given"))
        if status == GoalStatus.WAITING:
            if self._waiting_since is None:
                self._waiting_since = now
            elif now - self._waiting_since > self._server_timeout:
                self.cancel()
                return Outcome(False, "%s: no action server for %.1f s" % (self._name, self._server_timeout))
        else:
            self._waiting_since = None
        return None

    def cancel(self):
        if self._handle is not None:
            handle, self._handle = self._handle, None
            handle.cancel()
