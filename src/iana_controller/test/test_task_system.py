"""Thesis §3.5.2.2 / §3.5.3: the task system's notification guarantees and scheduling."""
import random

import pytest
from conftest import RecordingTask, check_notification_guarantees

from iana_controller.runner import FixedRateRunner
from iana_controller.task import Task, TaskState
from iana_controller.task_system import TaskSystem


class ListLog:
    def __init__(self):
        self.lines = []

    def info(self, text):
        self.lines.append(("info", text))

    def warning(self, text):
        self.lines.append(("warning", text))

    def error(self, text):
        self.lines.append(("error", text))

    def of(self, level):
        return [text for lvl, text in self.lines if lvl == level]


@pytest.fixture
def log():
    return ListLog()


@pytest.fixture
def system(log):
    return TaskSystem(0.1, log=log)


def test_start_comes_once_and_before_the_first_update(system):
    task = RecordingTask(updates=3)
    system.submit(task, 0.0)
    for step in range(6):
        system.tick(float(step))
    assert task.names() == ["start", "update", "update", "update", "shutdown"]
    assert task.state == TaskState.SHUTDOWN


def test_start_and_first_update_in_the_same_tick_are_in_order(system):
    task = RecordingTask()
    system.submit(task, 0.0)
    system.tick(0.0)
    assert task.names() == ["start", "update"]


def test_no_update_between_interrupt_and_resume(system):
    background = RecordingTask("Background", interruptible_by={"*"})
    system.submit(background, 0.0)
    system.tick(0.0)
    system.submit(RecordingTask("Urgent", updates=3), 1.0)
    for step in range(1, 5):
        system.tick(float(step))
    names = background.names()
    interrupt, resume = names.index("interrupt"), names.index("resume")
    assert "update" not in names[interrupt:resume]
    assert names[resume + 1] == "update"
    assert background.state == TaskState.RUNNING


def test_shutdown_exactly_once_and_last_on_termination(system):
    task = RecordingTask(updates=1)
    system.submit(task, 0.0)
    for step in range(5):
        system.tick(float(step))
    system.shutdown(9.0)
    assert task.names().count("shutdown") == 1
    assert task.names()[-1] == "shutdown"


def test_a_task_that_does_not_override_interruptible_by_is_never_interrupted(system):
    plain = Task("plain")
    assert plain.interruptible_by(RecordingTask("Anything")) is False
    first = RecordingTask("First")  # interruptible by nothing
    second = RecordingTask("Second", updates=1)
    system.submit(first, 0.0)
    system.submit(second, 0.0)
    system.tick(0.0)
    assert first.state == TaskState.RUNNING and second.state == TaskState.PENDING
    first.terminate()
    system.tick(1.0)
    assert second.names()[0] == "start"


def test_terminated_flag_ends_the_task_and_starts_the_next(system):
    first, second = RecordingTask("A"), RecordingTask("A")
    system.submit(first, 0.0)
    system.submit(second, 0.0)
    system.tick(0.0)
    assert not first.terminated
    first.terminate(False, "gave up")
    assert first.terminated
    system.tick(1.0)
    assert first.state == TaskState.SHUTDOWN and first.outcome.reason == "gave up"
    assert second.state == TaskState.RUNNING


def test_at_most_one_task_runs(system):
    tasks = [RecordingTask("T%d" % i, interruptible_by={"*"}) for i in range(5)]
    for task in tasks:
        system.submit(task, 0.0)
        system.tick(0.0)
        assert sum(t.state == TaskState.RUNNING for t in tasks) == 1


def test_interrupted_tasks_resume_most_recent_first(system):
    journal = []
    a = RecordingTask("A", interruptible_by={"*"}, journal=journal)
    b = RecordingTask("B", interruptible_by={"*"}, journal=journal)
    c = RecordingTask("C", updates=1, journal=journal)
    for task in (a, b, c):
        system.submit(task, 0.0)
        system.tick(0.0)
    # C ran once and ended in the same tick, so B (the newest interrupted) resumed.
    assert [t.state for t in (a, b, c)] == [TaskState.INTERRUPTED, TaskState.RUNNING, TaskState.SHUTDOWN]
    b.terminate()
    system.tick(1.0)
    resumes = [t.type_name for t, event in journal if event == "resume"]
    assert resumes == ["B", "A"]


def test_pending_tasks_that_cannot_interrupt_each_other_stay_in_order(system):
    running = RecordingTask("Goto")
    system.submit(running, 0.0)
    system.tick(0.0)
    journal = []
    waiting = [RecordingTask("Goto", updates=1, journal=journal) for _ in range(3)]
    for task in waiting:
        system.submit(task, 0.0)
    system.tick(0.0)
    assert [t.id for t in system.tasks()] == [running.id] + [t.id for t in waiting]
    running.terminate()
    for step in range(10):
        system.tick(float(step))
    assert [t.id for t, event in journal if event == "start"] == [t.id for t in waiting]


def test_a_new_task_goes_before_the_first_pending_task_it_may_interrupt(system):
    system.submit(RecordingTask("Blocker"), 0.0)
    lazy = RecordingTask("Lazy", interruptible_by={"Eager"})
    system.submit(lazy, 0.0)
    eager = RecordingTask("Eager")
    system.submit(eager, 0.0)
    system.tick(0.0)
    assert [t.type_name for t in system.tasks()] == ["Blocker", "Eager", "Lazy"]


def test_pending_task_runs_before_a_resume_if_it_may_interrupt_the_resumed_task(system):
    explore = RecordingTask("Explore", interruptible_by={"*"})
    goto1 = RecordingTask("GoTo", interruptible_by={"Greet"})
    goto2 = RecordingTask("GoTo", interruptible_by={"Greet"})
    for task in (explore, goto1, goto2):
        system.submit(task, 0.0)
    system.tick(0.0)
    assert [t.state for t in (explore, goto1, goto2)] == [TaskState.INTERRUPTED, TaskState.RUNNING, TaskState.PENDING]
    goto1.terminate()
    system.tick(1.0)
    # goto2 may interrupt Explore, so Explore is not resumed just to be interrupted again.
    assert goto2.state == TaskState.RUNNING
    assert explore.names().count("resume") == 0


def test_task_list_order_running_then_interrupted_newest_first_then_pending(log):
    published = []
    system = TaskSystem(0.1, log=log, on_change=published.append)
    a = RecordingTask("A", interruptible_by={"*"})
    b = RecordingTask("B", interruptible_by={"C"})
    c = RecordingTask("C")
    d = RecordingTask("D")
    for task in (a, b, c, d):
        system.submit(task, 0.0)
    system.tick(0.0)
    assert [s.type_name for s in published[-1]] == ["C", "B", "A", "D"]
    assert [s.state for s in published[-1]] == [TaskState.RUNNING, TaskState.INTERRUPTED,
                                               TaskState.INTERRUPTED, TaskState.PENDING]
    count = len(published)
    system.tick(1.0)  # nothing changed: nothing published
    assert len(published) == count


def test_shutdown_during_an_interrupted_stack_notifies_every_task_exactly_once(system):
    stack = [RecordingTask("S%d" % i, interruptible_by={"*"}) for i in range(3)]
    for task in stack:
        system.submit(task, 0.0)
        system.tick(0.0)
    pending = RecordingTask("P")
    blocker = RecordingTask("Blocker")
    system.submit(blocker, 0.0)
    system.tick(0.0)
    system.submit(pending, 0.0)
    system.tick(0.0)
    late = RecordingTask("Late")
    system.submit(late, 0.0)  # still in the inbox at shutdown
    system.shutdown(5.0)
    for task in stack + [pending, blocker, late]:
        assert task.names().count("shutdown") == 1, task
        assert task.names()[-1] == "shutdown"
        assert task.state == TaskState.SHUTDOWN
        assert check_notification_guarantees(task) == []
    assert pending.names() == ["shutdown"] and late.names() == ["shutdown"]
    assert system.tasks() == []
    assert system.submit(RecordingTask(), 6.0) is None
    system.shutdown(7.0)  # a second shutdown notifies nobody again
    assert all(t.names().count("shutdown") == 1 for t in stack)


def test_cancel_removes_a_task_in_any_state(system):
    a = RecordingTask("A", interruptible_by={"*"})
    b = RecordingTask("B")
    c = RecordingTask("C")
    for task in (a, b, c):
        system.submit(task, 0.0)
    system.tick(0.0)
    assert [a.state, b.state, c.state] == [TaskState.INTERRUPTED, TaskState.RUNNING, TaskState.PENDING]
    system.cancel(a.id)
    system.cancel(c.id)
    system.tick(1.0)
    assert a.names() == ["start", "interrupt", "shutdown"]  # never resumed
    assert c.names() == ["shutdown"]
    assert a.outcome.cancelled and c.outcome.cancelled
    system.cancel(b.id)
    system.tick(2.0)
    assert b.names()[-1] == "shutdown" and system.tasks() == []


def test_cancel_of_an_unknown_id_is_logged(system, log):
    system.cancel(12345)
    system.tick(0.0)
    assert any("12345" in line for line in log.of("warning"))


def test_a_failing_notification_ends_only_that_task(system, log):
    class Broken(RecordingTask):
        def on_update(self, now):
            super().on_update(now)
            raise RuntimeError("boom")

    broken, healthy = Broken("Broken"), RecordingTask("Healthy", updates=1)
    system.submit(broken, 0.0)
    system.submit(healthy, 0.0)
    for step in range(4):
        system.tick(float(step))
    assert broken.outcome.succeeded is False and "boom" in broken.outcome.reason
    assert healthy.names() == ["start", "update", "shutdown"]
    assert any("boom" in line for line in log.of("error"))


def test_a_failing_posted_event_does_not_stop_the_tick(system, log):
    task = RecordingTask()
    system.post(lambda now: 1 / 0)
    system.submit(task, 0.0)
    system.tick(0.0)
    assert task.state == TaskState.RUNNING
    assert any("ZeroDivisionError" in line for line in log.of("error"))


def test_follow_ups_are_admitted_when_a_task_ends_by_itself_but_not_when_cancelled(system):
    follow = RecordingTask("Follow")
    first = RecordingTask("First", updates=1)
    first.follow_ups = lambda: [follow]
    cancelled_follow = RecordingTask("Never")
    second = RecordingTask("Second")
    second.follow_ups = lambda: [cancelled_follow]
    system.submit(first, 0.0)
    system.submit(second, 0.0)
    system.tick(0.0)
    # A follow-up continues the work of the task that ended, so it starts before Second.
    assert follow.state == TaskState.RUNNING and follow.id is not None
    assert second.state == TaskState.PENDING
    system.cancel(second.id)
    for step in range(1, 3):
        system.tick(float(step))
    assert second.names() == ["shutdown"]
    assert cancelled_follow.names() == [] and cancelled_follow.id is None


def test_update_overrunning_the_interval_is_warned(log):
    clock = [0.0]

    class Slow(RecordingTask):
        def on_update(self, now):
            super().on_update(now)
            clock[0] += 0.25  # this update "takes" 0.25 s

    system = TaskSystem(0.1, clock=lambda: clock[0], log=log)
    system.submit(Slow("Slow"), 0.0)
    system.tick(0.0)
    warnings = log.of("warning")
    assert len(warnings) == 1 and "Slow" in warnings[0] and "0.250" in warnings[0]


def test_fast_updates_are_not_warned(log):
    system = TaskSystem(0.1, clock=lambda: 0.0, log=log)
    system.submit(RecordingTask(), 0.0)
    for step in range(3):
        system.tick(float(step))
    assert log.of("warning") == []


def test_runner_updates_at_a_fixed_rate_and_shuts_down(log):
    clock = [100.0]
    system = TaskSystem(0.1, clock=lambda: clock[0], log=log)
    task = RecordingTask()
    system.submit(task, clock[0])
    ticks = []

    def sleep(seconds):
        clock[0] += seconds

    runner = FixedRateRunner(system, now=lambda: clock[0], clock=lambda: clock[0], sleep=sleep, log=log)
    original_tick = system.tick

    def tick(now):
        ticks.append(now)
        clock[0] += 0.03  # each tick costs 30 ms of the 100 ms slot
        original_tick(now)

    system.tick = tick
    runner.run(should_stop=lambda: len(ticks) >= 5)
    assert [round(b - a, 9) for a, b in zip(ticks, ticks[1:])] == [0.1] * 4
    assert [e[0] for e in task.events].count("update") == 5
    assert task.names()[-1] == "shutdown"


def test_runner_restarts_its_schedule_after_an_overrun(log):
    clock = [0.0]
    system = TaskSystem(0.1, clock=lambda: clock[0], log=log)
    ticks = []
    costs = iter([0.35, 0.01, 0.01, 0.01])

    def tick(now):
        ticks.append(clock[0])
        clock[0] += next(costs)

    system.tick = tick
    runner = FixedRateRunner(system, now=lambda: clock[0], clock=lambda: clock[0],
                             sleep=lambda s: clock.__setitem__(0, clock[0] + s), log=log)
    runner.run(should_stop=lambda: len(ticks) >= 4)
    assert any("overran" in line for line in log.of("warning"))
    # No burst of catch-up ticks after the slow one: the gaps stay one interval.
    assert all(b - a >= 0.1 - 1e-9 for a, b in zip(ticks[1:], ticks[2:]))


@pytest.mark.parametrize("seed", range(40))
def test_random_schedules_keep_every_guarantee(seed, log):
    """Random submits, cancels, self-terminations and a final shutdown; every task's log obeys §3.5.2.2."""
    rng = random.Random(seed)
    system = TaskSystem(0.1, log=log)
    kinds = ["A", "B", "C", "D"]
    tasks = []
    for step in range(200):
        action = rng.random()
        now = float(step)
        if action < 0.25:
            allowed = set(rng.sample(kinds, rng.randint(0, len(kinds))))
            task = RecordingTask(rng.choice(kinds), interruptible_by=allowed,
                                 updates=rng.choice([None, 1, 3, 8]))
            tasks.append(task)
            system.submit(task, now)
        elif action < 0.33 and tasks:
            system.cancel(rng.choice(tasks).id)
        elif action < 0.38 and system.tasks():
            rng.choice(system.tasks()).terminate(rng.random() < 0.5, "random")
        system.tick(now)
        assert sum(t.state == TaskState.RUNNING for t in tasks) <= 1
        if any(t.state in (TaskState.PENDING, TaskState.INTERRUPTED) for t in system.tasks()):
            assert any(t.state == TaskState.RUNNING for t in system.tasks())
    system.shutdown(1000.0)
    assert tasks
    for task in tasks:
        assert check_notification_guarantees(task) == [], (task, task.names())
