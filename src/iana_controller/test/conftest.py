"""Fakes of the controller's ports and a recording task, shared by the unit tests (no ROS)."""
import os
import sys

import pytest
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

from iana_controller.phrases import PhraseBook  # noqa: E402
from iana_controller.ports import GoalHandle, GoalStatus, PendingStore, PersonStore, StoreResult  # noqa: E402
from iana_controller.task import Task  # noqa: E402

CONFIG = os.path.join(os.path.dirname(__file__), "..", "config", "controller_node.yaml")


class FakeHandle(GoalHandle):
    def __init__(self, goal, connected):
        self.goal = goal
        self.cancelled = False
        self._status = GoalStatus.ACTIVE if connected else GoalStatus.WAITING
        self._message = ""

    def status(self):
        return self._status

    @property
    def message(self):
        return self._message

    def finish(self, succeeded=True, message=""):
        self._status = GoalStatus.SUCCEEDED if succeeded else GoalStatus.FAILED
        self._message = message

    def lose_server(self):
        self._status = GoalStatus.WAITING

    def cancel(self):
        self.cancelled = True


class FakeActionPort:
    """An action client whose server is either there (goals become ACTIVE) or not (WAITING)."""

    def __init__(self, connected=True):
        self.connected = connected
        self.handles = []

    def send(self, goal):
        handle = FakeHandle(goal, self.connected)
        self.handles.append(handle)
        return handle

    @property
    def last(self):
        return self.handles[-1]

    @property
    def active(self):
        return [h for h in self.handles if not h.cancelled and h.status() in (GoalStatus.ACTIVE, GoalStatus.WAITING)]


class FakePendingStore(PendingStore):
    def __init__(self):
        self._result = None

    def done(self):
        return self._result is not None

    def result(self):
        return self._result

    def complete(self, result):
        self._result = result


class FakePersonStore(PersonStore):
    def __init__(self, auto=True):
        self.auto = auto
        self.calls = []

    def add(self, name, face_vectors):
        pending = FakePendingStore()
        self.calls.append((name, face_vectors, pending))
        if self.auto:
            pending.complete(StoreResult(True, "", 100 + len(self.calls)))
        return pending


class RecordingTask(Task):
    """Records every notification; ends after `updates` updates (None = never by itself)."""

    def __init__(self, type_name="Recording", interruptible_by=(), updates=None, journal=None):
        super().__init__("recording %s" % type_name)
        self.type_name = type_name
        self.allowed = set(interruptible_by)
        self.remaining = updates
        self.events = []
        self.journal = journal  # shared list of (task, event) across tasks, for ordering checks

    def _record(self, name, now):
        self.events.append((name, now, self.state))
        if self.journal is not None:
            self.journal.append((self, name))

    def interruptible_by(self, task):
        return "*" in self.allowed or task.type_name in self.allowed

    def on_start(self, now):
        self._record("start", now)

    def on_update(self, now):
        self._record("update", now)
        if self.remaining is not None:
            self.remaining -= 1
            if self.remaining <= 0:
                self.terminate(True)

    def on_interrupt(self, now):
        self._record("interrupt", now)

    def on_resume(self, now):
        self._record("resume", now)

    def on_shutdown(self, now):
        self._record("shutdown", now)

    def names(self):
        return [e[0] for e in self.events]


def check_notification_guarantees(task):
    """Thesis §3.5.2.2 on one task's notification log; returns a list of violations."""
    names = task.names()
    problems = []
    if names.count("shutdown") != 1:
        problems.append("shutdown %d times" % names.count("shutdown"))
    elif names[-1] != "shutdown":
        problems.append("shutdown is not the last notification")
    if names.count("start") > 1:
        problems.append("start %d times" % names.count("start"))
    if "start" not in names and len(names) != 1:
        problems.append("notified without being started: %s" % names)
    running = False
    for index, name in enumerate(names):
        if name == "start":
            if index != 0:
                problems.append("start is not the first notification")
            running = True
        elif name == "update" and not running:
            problems.append("update at %d while not running" % index)
        elif name == "interrupt":
            if not running:
                problems.append("interrupt while not running")
            running = False
        elif name == "resume":
            if running or "interrupt" not in names[:index]:
                problems.append("resume without interrupt")
            running = True
    for name, _, state in task.events:
        if name == "update" and state.name != "RUNNING":
            problems.append("update in state %s" % state.name)
    return problems


@pytest.fixture
def config():
    with open(CONFIG) as stream:
        return yaml.safe_load(stream)


@pytest.fixture
def phrases(config):
    return PhraseBook(config["language"], config["phrases"])
