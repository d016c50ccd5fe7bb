"""Commands and person events through the controller core: the issue's cases and bad input."""
import math

import pytest
from conftest import FakeActionPort, FakePersonStore, check_notification_guarantees

from iana_controller.controller import Controller, ControllerConfig, Ports
from iana_controller.ports import ExploreGoal, GoToGoal, MapLabel, Pose
from iana_controller.task import TaskState
from iana_controller.task_system import TaskSystem
from iana_controller.validation import MAX_NAME_LENGTH

FACES = [(0.1,) * 128]


class Rig:
    def __init__(self, phrases):
        self.errors = []
        self.finished = []
        self.ports = Ports(FakeActionPort(), FakeActionPort(), FakeActionPort(), FakeActionPort(), FakePersonStore())
        self.system = TaskSystem(0.1, on_finished=self._finished)
        self.controller = Controller(self.system, self.ports, phrases, ControllerConfig(5.0, 60.0),
                                     report_error=lambda command, reason: self.errors.append((command, reason)))
        self.now = 1000.0

    def _finished(self, task):
        self.finished.append(task)
        self.controller.task_finished(task)

    def tick(self, seconds=0.1):
        self.now += seconds
        self.system.tick(self.now)

    def running(self):
        tasks = [t for t in self.system.tasks() if t.state == TaskState.RUNNING]
        return tasks[0] if tasks else None

    def finish_say(self, succeeded=True):
        self.ports.say.last.finish(succeeded)
        self.tick()


@pytest.fixture
def rig(phrases):
    return Rig(phrases)


def test_explore_interrupted_by_greet_known_resumes_afterwards(rig):
    rig.controller.explore(rig.now + 300.0, rig.now)
    rig.tick()
    explore = rig.running()
    assert explore.type_name == "Explore"
    rig.controller.known_person_entered(7, "Ada", rig.now)
    rig.tick()
    assert explore.state == TaskState.INTERRUPTED and rig.running().type_name == "GreetKnown"
    assert rig.ports.explore.handles[0].cancelled
    assert rig.ports.say.last.goal.text == "Hallo Ada!"
    rig.finish_say()
    assert rig.running() is explore
    assert len(rig.ports.explore.handles) == 2 and not rig.ports.explore.last.cancelled
    assert rig.ports.explore.last.goal.time_allowance == pytest.approx(300.0 - 0.3, abs=1e-6)


def test_go_to_is_not_interrupted_by_another_go_to(rig):
    rig.controller.go_to(Pose("map", 1.0, 1.0), rig.now)
    rig.tick()
    first = rig.running()
    rig.controller.go_to(Pose("map", 2.0, 2.0), rig.now)
    rig.tick()
    assert rig.running() is first
    second = [t for t in rig.system.tasks() if t is not first][0]
    assert second.state == TaskState.PENDING
    assert [h.goal for h in rig.ports.go_to.handles] == [GoToGoal(Pose("map", 1.0, 1.0))]
    rig.ports.go_to.last.finish(True)
    rig.tick()
    assert rig.running() is second
    assert rig.ports.go_to.last.goal == GoToGoal(Pose("map", 2.0, 2.0))


def test_go_to_is_interrupted_by_a_greeting(rig):
    rig.controller.go_to(Pose("map", 1.0, 1.0), rig.now)
    rig.tick()
    rig.controller.known_person_entered(7, "Ada", rig.now)
    rig.tick()
    assert rig.running().type_name == "GreetKnown"


def test_unknown_person_is_greeted_asked_and_stored(rig):
    rig.controller.unknown_person_entered(42, FACES, rig.now)
    rig.tick()
    assert rig.running().type_name == "GreetUnknown"
    rig.finish_say()
    assert rig.running().type_name == "GetToKnow"
    rig.finish_say()  # the question
    rig.controller.person_name(42, "  Grace Hopper ")
    rig.tick()
    assert [c[:2] for c in rig.ports.person_store.calls] == [("Grace Hopper", FACES)]
    rig.finish_say()  # the thanks
    assert rig.system.tasks() == []
    assert rig.errors == []


def test_a_person_who_introduced_themself_gets_a_goodbye_by_name(rig):
    rig.controller.unknown_person_entered(42, FACES, rig.now)
    rig.tick()
    rig.finish_say()
    rig.finish_say()
    rig.controller.person_name(42, "Grace")
    rig.tick()
    rig.finish_say()
    assert rig.system.tasks() == []
    rig.controller.unknown_person_left(42, rig.now)
    rig.tick()
    assert rig.running().type_name == "GoodbyeKnown"
    assert rig.ports.say.last.goal.text == "Tschüss, Grace!"


def test_get_to_know_ends_without_storing_anything_when_the_person_leaves(rig):
    rig.controller.unknown_person_entered(42, FACES, rig.now)
    rig.tick()
    rig.finish_say()
    get_to_know = rig.running()
    assert get_to_know.type_name == "GetToKnow"
    rig.controller.unknown_person_left(42, rig.now)
    rig.tick()
    assert get_to_know.state == TaskState.SHUTDOWN and get_to_know.outcome.cancelled
    rig.controller.person_name(42, "Grace")  # a late name is rejected, not stored
    rig.tick()
    assert rig.ports.person_store.calls == []
    assert rig.errors and rig.errors[-1][0] == "person_name"
    assert rig.running().type_name == "GoodbyeUnknown"


def test_a_person_leaving_during_the_greeting_gets_neither_question_nor_goodbye(rig):
    rig.controller.unknown_person_entered(42, FACES, rig.now)
    rig.tick()
    rig.controller.unknown_person_left(42, rig.now)
    rig.tick()
    assert rig.system.tasks() == []
    assert [t.type_name for t in rig.finished] == ["GreetUnknown"]


def test_known_person_leaving_after_the_greeting_gets_a_goodbye(rig):
    rig.controller.known_person_entered(7, "Ada", rig.now)
    rig.tick()
    rig.finish_say()
    rig.controller.known_person_left(7, "Ada", rig.now)
    rig.tick()
    assert rig.ports.say.last.goal.text == "Tschüss, Ada!"


def test_known_person_entering_twice_is_greeted_once(rig):
    rig.controller.known_person_entered(7, "Ada", rig.now)
    rig.controller.known_person_entered(7, "Ada", rig.now)
    rig.tick()
    assert len(rig.system.tasks()) == 1


def test_name_typed_during_the_greeting_is_kept(rig):
    rig.controller.unknown_person_entered(42, FACES, rig.now)
    rig.tick()
    rig.controller.person_name(42, "Grace")
    rig.tick()
    rig.finish_say()  # greeting
    rig.finish_say()  # question
    assert rig.ports.person_store.calls[0][0] == "Grace"


def test_unknown_person_without_face_vectors_is_only_greeted(rig):
    rig.controller.unknown_person_entered(42, [], rig.now)
    rig.tick()
    rig.finish_say()
    assert rig.system.tasks() == []


def test_go_to_label_resolves_against_the_map_labels(rig):
    door = Pose("map", 3.0, 4.0)
    rig.controller.map_labels([MapLabel("5.2C", door), MapLabel("Prof. Muster", Pose("map", 9.0, 9.0))])
    rig.controller.go_to_label("prof.   MUSTER", rig.now)
    rig.tick()
    assert rig.ports.go_to.last.goal == GoToGoal(Pose("map", 9.0, 9.0))


def test_go_to_label_uses_labels_that_arrive_while_it_waits(rig):
    rig.controller.go_to(Pose("map", 1.0, 1.0), rig.now)
    rig.tick()
    rig.controller.go_to_label("5.2C", rig.now)  # queued behind the GoTo
    rig.tick()
    rig.controller.map_labels([MapLabel("5.2C", Pose("map", 3.0, 4.0))])
    rig.ports.go_to.last.finish(True)
    rig.tick()
    assert rig.ports.go_to.last.goal == GoToGoal(Pose("map", 3.0, 4.0))
    assert rig.errors == []


def test_go_to_label_unknown_is_a_spoken_and_reported_error(rig):
    rig.controller.map_labels([MapLabel("5.2C", Pose("map", 3.0, 4.0))])
    rig.controller.go_to_label("Mensa", rig.now)
    rig.tick()
    assert rig.ports.say.last.goal.text == "Ich kenne keinen Ort namens Mensa."
    rig.finish_say()
    assert rig.errors == [("GoToLabel", "unknown label 'Mensa'")]
    assert rig.ports.go_to.handles == []


def test_cancel_command(rig):
    task_id = rig.controller.explore_random(0.0, rig.now)
    rig.tick()
    rig.controller.cancel(task_id)
    rig.tick()
    assert rig.system.tasks() == [] and rig.ports.explore_random.last.cancelled
    assert rig.errors == []  # a cancelled task is not an error
    rig.controller.cancel(task_id)
    rig.tick()
    assert rig.errors == [("cancel", "no task with id %d" % task_id)]


def test_a_missing_action_server_fails_the_task_with_a_reason_and_the_next_task_runs(rig):
    rig.ports.go_to.connected = False
    rig.controller.go_to(Pose("map", 1.0, 1.0), rig.now)
    rig.controller.go_to(Pose("map", 2.0, 2.0), rig.now)
    rig.tick()
    rig.ports.go_to.connected = True
    for _ in range(52):
        rig.tick()
    assert rig.errors and rig.errors[0][0] == "GoTo" and "no action server" in rig.errors[0][1]
    assert rig.running().type_name == "GoTo" and rig.ports.go_to.last.goal.pose.x == 2.0


BAD_POSES = [
    Pose("map", math.nan, 0.0),
    Pose("map", 0.0, math.inf),
    Pose("map", 0.0, 0.0, 0.0, 0.0, 0.0, math.nan, 1.0),
    Pose("map", 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 2.0),
    Pose("", 0.0, 0.0),
    Pose("/map", 0.0, 0.0),
]


@pytest.mark.parametrize("pose", BAD_POSES)
def test_bad_go_to_poses_are_rejected(rig, pose):
    assert rig.controller.go_to(pose, rig.now) is None
    rig.tick()
    assert rig.system.tasks() == [] and len(rig.errors) == 1 and rig.errors[0][0] == "go_to"


def test_go_to_without_orientation_uses_the_identity(rig):
    rig.controller.go_to(Pose("map", 1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0), rig.now)
    rig.tick()
    assert rig.ports.go_to.last.goal.pose.qw == 1.0


@pytest.mark.parametrize("command", ["explore", "explore_random"])
@pytest.mark.parametrize("offset", [-0.001, -3600.0])
def test_time_limits_in_the_past_are_rejected(rig, command, offset):
    assert getattr(rig.controller, command)(rig.now + offset, rig.now) is None
    rig.tick()
    assert rig.system.tasks() == [] and "past" in rig.errors[0][1]


BAD_NAMES = ["", "   ", "x" * (MAX_NAME_LENGTH + 1), "Ada\x00", "Ada\nLovelace", "Ada\x1b[31m", "A\u200bda"]


@pytest.mark.parametrize("name", BAD_NAMES)
def test_bad_names_are_rejected(rig, name):
    rig.controller.unknown_person_entered(42, FACES, rig.now)
    rig.tick()
    rig.finish_say()
    assert rig.controller.person_name(42, name) is None
    rig.tick()
    assert rig.ports.person_store.calls == []
    assert rig.errors and rig.errors[-1][0] == "person_name"


def test_a_name_of_64_characters_with_umlauts_is_accepted(rig):
    rig.controller.unknown_person_entered(42, FACES, rig.now)
    rig.tick()
    rig.finish_say()
    rig.finish_say()
    name = ("Jürgen Müller-Lüdenscheidt " * 3)[:MAX_NAME_LENGTH]
    assert len(name) == MAX_NAME_LENGTH
    assert rig.controller.person_name(42, name)
    rig.tick()
    assert rig.ports.person_store.calls[0][0] == name.strip()


def test_unknown_person_ids_are_rejected(rig):
    rig.controller.person_name(99, "Ada")
    rig.controller.unknown_person_left(99, rig.now)
    rig.controller.known_person_left(5, "Bob", rig.now)
    rig.tick()
    assert [e[0] for e in rig.errors] == ["person_name", "unknown_person_left", "known_person_left"]
    assert rig.system.tasks() == []


@pytest.mark.parametrize("label", ["", " ", "x" * 65, "Raum\t5"])
def test_bad_labels_are_rejected(rig, label):
    assert rig.controller.go_to_label(label, rig.now) is None
    assert rig.errors[0][0] == "go_to_label"


def test_known_person_with_a_bad_name_is_rejected(rig):
    assert rig.controller.known_person_entered(7, "", rig.now) is None
    assert rig.controller.known_person_entered(0, "Ada", rig.now) is None
    assert len(rig.errors) == 2


def test_controller_keeps_running_after_bad_input(rig):
    rig.controller.go_to(BAD_POSES[0], rig.now)
    rig.controller.person_name(1, "\x07")
    rig.controller.explore(rig.now - 5, rig.now)
    rig.controller.explore(rig.now + 5, rig.now)
    rig.tick()
    assert rig.running().type_name == "Explore"
    assert rig.ports.explore.last.goal == ExploreGoal(pytest.approx(4.9))


def test_shutdown_with_an_interrupted_stack_notifies_every_real_task_once(rig):
    rig.controller.explore(0.0, rig.now)
    rig.tick()
    rig.controller.go_to(Pose("map", 1.0, 1.0), rig.now)
    rig.tick()
    rig.controller.go_to(Pose("map", 2.0, 2.0), rig.now)
    rig.controller.known_person_entered(7, "Ada", rig.now)
    rig.tick()
    states = [t.state for t in rig.system.tasks()]
    assert states == [TaskState.RUNNING, TaskState.INTERRUPTED, TaskState.INTERRUPTED, TaskState.PENDING]
    tasks = rig.system.tasks()
    rig.system.shutdown(rig.now)
    assert [t.state for t in tasks] == [TaskState.SHUTDOWN] * 4
    assert sorted(t.id for t in rig.finished) == sorted(t.id for t in tasks)
    assert all(not h.status().name == "ACTIVE" or h.cancelled for port in
               (rig.ports.explore, rig.ports.go_to, rig.ports.say) for h in port.handles)
    assert rig.errors == []


def test_check_helper_detects_violations():
    """The guarantee checker used above must be able to fail."""
    from conftest import RecordingTask
    task = RecordingTask()
    task.events = [("update", 0, TaskState.RUNNING), ("shutdown", 1, TaskState.SHUTDOWN)]
    assert check_notification_guarantees(task)
    task.events = [("start", 0, TaskState.RUNNING), ("shutdown", 1, TaskState.SHUTDOWN),
                   ("shutdown", 2, TaskState.SHUTDOWN)]
    assert check_notification_guarantees(task)
