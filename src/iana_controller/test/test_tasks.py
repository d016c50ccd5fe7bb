"""Each task's use of its actions: goals, cancel on interrupt and shutdown, resume, failures."""
import pytest
from conftest import FakeActionPort, FakePersonStore

from iana_controller.ports import ExploreGoal, GoalStatus, GoToGoal, MapLabel, Pose, SayGoal, StoreResult
from iana_controller.task import TaskState
from iana_controller.task_system import TaskSystem
from iana_controller.tasks import (
    ExploreRandomTask, ExploreTask, GetToKnowTask, GoodbyeKnownTask, GoToLabelTask, GoToTask, GreetKnownTask)
from iana_controller.tasks.get_to_know import STORING, WAITING_FOR_NAME

TIMEOUT = 5.0


@pytest.fixture
def system():
    return TaskSystem(0.1)


def run(system, start, stop, step=1.0):
    t = start
    while t <= stop:
        system.tick(t)
        t += step


def test_explore_sends_the_time_left_and_resumes_with_what_is_left(system):
    nav = FakeActionPort()
    task = ExploreTask(until=160.0, now=100.0, port=nav, server_timeout=TIMEOUT)
    assert task.description == "explore for 60 s"
    system.submit(task, 100.0)
    system.tick(100.0)
    assert nav.last.goal == ExploreGoal(60.0)
    system.submit(GreetKnownTask(1, "Ada", _Phrases(), FakeActionPort(), TIMEOUT), 110.0)
    system.tick(110.0)
    assert nav.handles[0].cancelled and task.state == TaskState.INTERRUPTED
    system.tasks()[0].terminate()
    system.tick(130.0)
    assert task.state == TaskState.RUNNING and nav.last.goal == ExploreGoal(30.0)
    nav.last.finish(True)
    system.tick(131.0)
    assert task.outcome.succeeded


def test_explore_resumed_after_its_deadline_ends_without_a_goal(system):
    nav = FakeActionPort()
    task = ExploreRandomTask(until=120.0, now=100.0, port=nav, server_timeout=TIMEOUT)
    system.submit(task, 100.0)
    system.tick(100.0)
    system.submit(GreetKnownTask(1, "Ada", _Phrases(), FakeActionPort(), TIMEOUT), 101.0)
    system.tick(101.0)
    system.tasks()[0].terminate()
    system.tick(125.0)
    assert task.state == TaskState.SHUTDOWN and task.outcome.succeeded
    assert len(nav.handles) == 1


def test_explore_without_deadline_sends_zero(system):
    nav = FakeActionPort()
    task = ExploreTask(until=0.0, now=5.0, port=nav, server_timeout=TIMEOUT)
    assert "complete" in task.description
    system.submit(task, 5.0)
    system.tick(5.0)
    assert nav.last.goal == ExploreGoal(0.0)


def test_go_to_fails_with_the_servers_reason(system):
    nav = FakeActionPort()
    task = GoToTask(Pose("map", 1.0, 2.0), nav, TIMEOUT)
    system.submit(task, 0.0)
    system.tick(0.0)
    assert nav.last.goal == GoToGoal(Pose("map", 1.0, 2.0))
    nav.last.finish(False, "no path")
    system.tick(1.0)
    assert task.outcome.succeeded is False and "no path" in task.outcome.reason


def test_missing_server_fails_the_task_after_the_timeout_and_the_next_runs(system):
    nav = FakeActionPort(connected=False)
    stuck = GoToTask(Pose("map", 1.0, 2.0), nav, TIMEOUT)
    queued = GoToTask(Pose("map", 3.0, 4.0), FakeActionPort(), TIMEOUT)
    system.submit(stuck, 0.0)
    system.submit(queued, 0.0)
    run(system, 0.0, 5.0)
    assert stuck.state == TaskState.RUNNING
    system.tick(6.0)
    assert stuck.state == TaskState.SHUTDOWN and "no action server" in stuck.outcome.reason
    assert nav.last.cancelled
    assert queued.state == TaskState.RUNNING


def test_a_server_that_dies_fails_the_task_after_the_timeout(system):
    nav = FakeActionPort()
    task = ExploreTask(0.0, 0.0, nav, TIMEOUT)
    system.submit(task, 0.0)
    run(system, 0.0, 10.0)
    assert task.state == TaskState.RUNNING
    nav.last.lose_server()
    run(system, 11.0, 16.0)
    assert task.state == TaskState.RUNNING
    system.tick(17.0)
    assert task.state == TaskState.SHUTDOWN and not task.outcome.succeeded


def test_cancel_cancels_the_goal(system):
    nav = FakeActionPort()
    task = GoToTask(Pose("map", 1.0, 2.0), nav, TIMEOUT)
    system.submit(task, 0.0)
    system.tick(0.0)
    system.cancel(task.id)
    system.tick(1.0)
    assert nav.last.cancelled and task.outcome.cancelled


def test_shutdown_cancels_the_goal(system):
    nav = FakeActionPort()
    system.submit(ExploreTask(0.0, 0.0, nav, TIMEOUT), 0.0)
    system.tick(0.0)
    system.shutdown(1.0)
    assert nav.last.cancelled


def test_go_to_label_drives_to_the_approach_pose(system, phrases):
    nav, say = FakeActionPort(), FakeActionPort()
    door = Pose("map", 4.0, -1.0, 0.0, 0.0, 0.0, 0.7071068, 0.7071068)
    labels = {"5.2c": MapLabel("5.2C", door)}
    task = GoToLabelTask("  5.2c ", labels.get, nav, say, phrases, TIMEOUT)
    system.submit(task, 0.0)
    system.tick(0.0)
    assert nav.last.goal == GoToGoal(door) and say.handles == []
    nav.last.finish(True)
    system.tick(1.0)
    assert task.outcome.succeeded


def test_go_to_label_unknown_is_spoken_and_fails(system, phrases):
    nav, say = FakeActionPort(), FakeActionPort()
    task = GoToLabelTask("Raum 99", {}.get, nav, say, phrases, TIMEOUT)
    system.submit(task, 0.0)
    system.tick(0.0)
    assert nav.handles == []
    assert say.last.goal == SayGoal("Ich kenne keinen Ort namens Raum 99.", "de")
    say.last.finish(True)
    system.tick(1.0)
    assert task.outcome.succeeded is False and "Raum 99" in task.outcome.reason


def test_greet_and_goodbye_say_their_phrases(system, phrases):
    say = FakeActionPort()
    greet = GreetKnownTask(7, "Ada", phrases, say, TIMEOUT)
    bye = GoodbyeKnownTask(7, "Ada", phrases, say, TIMEOUT)
    system.submit(greet, 0.0)
    system.submit(bye, 0.0)
    system.tick(0.0)
    # Greetings are interruptible by every task, so the goodbye went first.
    assert say.last.goal == SayGoal("Tschüss, Ada!", "de")
    say.last.finish(True)
    system.tick(1.0)
    assert say.last.goal == SayGoal("Hallo Ada!", "de") and greet.state == TaskState.RUNNING
    say.last.finish(True)
    system.tick(2.0)
    assert greet.outcome.succeeded and bye.outcome.succeeded


def test_an_interrupted_greeting_is_said_again_on_resume(system, phrases):
    say = FakeActionPort()
    greet = GreetKnownTask(7, "Ada", phrases, say, TIMEOUT)
    system.submit(greet, 0.0)
    system.tick(0.0)
    system.submit(GoToTask(Pose("map", 0.0, 0.0), FakeActionPort(), TIMEOUT), 1.0)
    system.tick(1.0)
    assert say.handles[0].cancelled
    system.tasks()[0].terminate()
    system.tick(2.0)
    assert len(say.handles) == 2 and say.last.goal.text == say.handles[0].goal.text


def _get_to_know(phrases, store, say=None):
    say = say or FakeActionPort()
    return GetToKnowTask(3, [(0.5,) * 128], phrases, say, store, TIMEOUT, name_timeout=30.0), say


def test_get_to_know_asks_stores_and_thanks(system, phrases):
    store = FakePersonStore()
    task, say = _get_to_know(phrases, store)
    system.submit(task, 0.0)
    system.tick(0.0)
    assert say.last.goal.text.startswith("Wie heisst du?")
    say.last.finish(True)
    system.tick(1.0)
    assert task.phase == WAITING_FOR_NAME and store.calls == []
    task.offer_name("Grace")
    system.tick(2.0)
    assert [(c[0], c[1]) for c in store.calls] == [("Grace", [(0.5,) * 128])]
    assert say.last.goal == SayGoal("Freut mich, Grace!", "de")
    say.last.finish(True)
    system.tick(3.0)
    assert task.outcome.succeeded and task.stored_person_id == 101


def test_get_to_know_gives_up_after_the_name_timeout_without_storing(system, phrases):
    store = FakePersonStore()
    task, say = _get_to_know(phrases, store)
    system.submit(task, 0.0)
    system.tick(0.0)
    say.last.finish(True)
    run(system, 1.0, 31.0)
    assert task.state == TaskState.RUNNING
    system.tick(32.0)
    assert task.outcome.succeeded is False and "no name" in task.outcome.reason
    assert store.calls == []


def test_get_to_know_wait_does_not_count_interrupted_time(system, phrases):
    store = FakePersonStore()
    task, say = _get_to_know(phrases, store)
    system.submit(task, 0.0)
    system.tick(0.0)
    say.last.finish(True)
    run(system, 1.0, 20.0)
    system.submit(GoToTask(Pose("map", 0.0, 0.0), FakeActionPort(), TIMEOUT), 21.0)
    system.tick(21.0)
    task.offer_name("Linus")  # typed while interrupted: kept for later
    system.tasks()[0].terminate()
    system.tick(500.0)
    assert task.state == TaskState.RUNNING and store.calls[0][0] == "Linus"


def test_get_to_know_reports_a_failed_store(system, phrases):
    store = FakePersonStore(auto=False)
    task, say = _get_to_know(phrases, store)
    system.submit(task, 0.0)
    system.tick(0.0)
    say.last.finish(False, "speaker broken")  # the question failed: still wait for the name
    task.offer_name("Ada")
    system.tick(1.0)
    assert task.phase == STORING
    system.tick(2.0)
    assert task.state == TaskState.RUNNING
    store.calls[0][2].complete(StoreResult(False, "database locked"))
    system.tick(3.0)
    assert task.outcome.succeeded is False and "database locked" in task.outcome.reason


def test_get_to_know_cancelled_stores_nothing(system, phrases):
    store = FakePersonStore()
    task, say = _get_to_know(phrases, store)
    system.submit(task, 0.0)
    system.tick(0.0)
    system.cancel(task.id, "person 3 left")
    system.tick(1.0)
    task.offer_name("Too late")
    system.tick(2.0)
    assert store.calls == [] and say.last.cancelled


class _Phrases:
    """Minimal stand-in where the phrase text does not matter."""

    language = "de"

    def say(self, key, **values):
        return key


def test_fake_handles_report_status():
    port = FakeActionPort()
    handle = port.send(SayGoal("x", "de"))
    assert handle.status() == GoalStatus.ACTIVE
