"""ReadSign: door-sign detours of an exploration (the controller side of issue 9's contract)."""
import math

import pytest
from conftest import FakeActionPort, FakePersonStore

from iana_controller.controller import Controller, ControllerConfig, Ports
from iana_controller.frame_log import FrameLog
from iana_controller.ports import Pose
from iana_controller.sign_viewpoints import SignViewpoints
from iana_controller.task import TaskState
from iana_controller.task_system import TaskSystem
from iana_controller.tasks import ReadSignTask

SIGN_A = Pose("map", 2.0, 1.0, qz=math.sqrt(0.5), qw=math.sqrt(0.5))  # facing +y
SIGN_B = Pose("map", -3.0, 4.0)


class Rig:
    def __init__(self, phrases, **config):
        self.errors = []
        self.visited = []
        self.finished = []
        self.ports = Ports(FakeActionPort(), FakeActionPort(), FakeActionPort(), FakeActionPort(),
                           FakePersonStore(), sign_visited=self.visited.append)
        self.system = TaskSystem(0.1, on_finished=self._finished)
        settings = dict(server_timeout=5.0, name_timeout=60.0)
        settings.update(config)
        self.controller = Controller(self.system, self.ports, phrases, ControllerConfig(**settings),
                                     report_error=lambda command, reason: self.errors.append((command, reason)))
        self.now = 1000.0

    def _finished(self, task):
        self.finished.append(task)
        self.controller.task_finished(task)

    def tick(self, seconds=0.1, times=1):
        for _ in range(times):
            self.now += seconds
            self.system.tick(self.now)

    def running(self):
        tasks = [t for t in self.system.tasks() if t.state == TaskState.RUNNING]
        return tasks[0] if tasks else None

    def explore(self):
        self.controller.explore(0.0, self.now)
        self.tick()
        assert self.running().type_name == "Explore"
        return self.running()

    def arrive(self):
        """The go_to goal of the running ReadSign succeeds."""
        self.ports.go_to.last.finish(True)
        self.tick()


@pytest.fixture
def rig(phrases):
    return Rig(phrases)


def test_new_viewpoint_interrupts_explore_drives_there_waits_and_explore_resumes(rig):
    explore = rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    read = rig.running()
    assert read.type_name == "ReadSign" and explore.state == TaskState.INTERRUPTED
    assert rig.ports.explore.handles[0].cancelled
    goal = rig.ports.go_to.last.goal.pose
    assert (goal.frame_id, goal.x, goal.y) == ("map", 2.0, 1.0)
    assert goal.qz == pytest.approx(SIGN_A.qz) and goal.qw == pytest.approx(SIGN_A.qw)
    rig.arrive()
    rig.tick(1.0, times=5)  # 5 s at the viewpoint, the sign still unread
    assert rig.running() is read and rig.visited == []
    rig.tick(1.0, times=2)
    assert read.state == TaskState.SHUTDOWN and read.outcome.succeeded
    assert rig.visited == [SIGN_A]
    assert rig.running() is explore and len(rig.ports.explore.handles) == 2
    assert rig.errors == []


def test_a_sign_read_during_the_wait_ends_it_early(rig):
    rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    read = rig.running()
    rig.arrive()
    rig.tick(1.0)
    rig.controller.sign_viewpoints([])  # text recognition read it and dropped the viewpoint
    rig.tick()
    rig.tick()
    assert read.state == TaskState.SHUTDOWN and read.outcome.reason == "sign read"
    assert rig.visited == [SIGN_A] and rig.running().type_name == "Explore"


def test_at_most_one_read_sign_per_viewpoint_within_the_radius(rig):
    rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    rig.arrive()
    rig.tick(1.0, times=7)
    assert rig.running().type_name == "Explore"
    moved = Pose("map", SIGN_A.x + 0.3, SIGN_A.y + 0.3, qw=1.0)  # 0.42 m away: the same sign
    rig.controller.sign_viewpoints([moved])
    rig.tick(times=3)
    assert rig.running().type_name == "Explore"
    assert len([t for t in rig.finished if t.type_name == "ReadSign"]) == 1


def test_two_viewpoints_are_read_one_after_the_other_then_explore_resumes(rig):
    explore = rig.explore()
    rig.controller.sign_viewpoints([SIGN_A, SIGN_B])
    rig.tick()
    rig.arrive()
    rig.tick(1.0, times=7)
    second = rig.running()
    assert second.type_name == "ReadSign" and second.viewpoint.x == SIGN_B.x
    assert explore.state == TaskState.INTERRUPTED
    rig.arrive()
    rig.tick(1.0, times=7)
    assert rig.visited == [SIGN_A, SIGN_B] and rig.running() is explore


def test_explore_random_is_interrupted_too(rig):
    rig.controller.explore_random(0.0, rig.now)
    rig.tick()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    assert rig.running().type_name == "ReadSign"


def test_no_read_sign_during_go_to_but_once_exploring_again(rig):
    explore = rig.explore()
    rig.controller.go_to(Pose("map", 5.0, 5.0), rig.now)
    rig.tick()
    go_to = rig.running()
    assert go_to.type_name == "GoTo" and explore.state == TaskState.INTERRUPTED
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick(times=3)
    assert rig.running() is go_to and len(rig.ports.go_to.handles) == 1
    rig.ports.go_to.last.finish(True)
    rig.tick(times=2)  # the GoTo ends, Explore resumes, and now the detour comes
    assert rig.running().type_name == "ReadSign"


def test_greeting_interrupts_read_sign_which_resumes_and_drives_again(rig):
    rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    read = rig.running()
    rig.arrive()
    rig.controller.known_person_entered(7, "Ada", rig.now)
    rig.tick()
    assert read.state == TaskState.INTERRUPTED and rig.running().type_name == "GreetKnown"
    rig.ports.say.last.finish(True)
    rig.tick()
    assert rig.running() is read and len(rig.ports.go_to.handles) == 2  # back to the viewpoint
    assert not rig.ports.go_to.last.cancelled
    rig.arrive()
    rig.tick(1.0, times=7)
    assert read.outcome.succeeded and rig.visited == [SIGN_A]


def test_unreachable_viewpoint_is_reported_visited_logged_not_a_ui_error(rig):
    explore = rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    rig.ports.go_to.last.finish(False, "no path")
    rig.tick()
    assert rig.visited == [SIGN_A] and rig.errors == []
    assert rig.running() is explore


def test_cancelled_read_sign_counts_as_visited(rig):
    rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    read = rig.running()
    rig.controller.cancel(read.id)
    rig.tick()
    assert rig.ports.go_to.last.cancelled and rig.visited == [SIGN_A]
    rig.tick(times=3)
    assert rig.running().type_name == "Explore"


def test_switched_off(phrases):
    rig = Rig(phrases, read_signs_while_exploring=False)
    rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick(times=3)
    assert rig.running().type_name == "Explore" and rig.ports.go_to.handles == []


def test_viewpoints_seen_before_the_exploration_are_read_when_it_starts(rig):
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    assert rig.running() is None
    rig.controller.explore(0.0, rig.now)
    rig.tick()
    assert rig.running().type_name == "ReadSign"


def test_bad_viewpoints_are_skipped_and_the_rest_used(rig):
    rig.explore()
    rig.controller.sign_viewpoints([Pose("map", float("nan"), 0.0), Pose("", 1.0, 1.0), SIGN_B])
    rig.tick()
    read = rig.running()
    assert read.type_name == "ReadSign" and read.viewpoint.x == SIGN_B.x
    assert rig.errors == []


def test_a_sign_already_read_when_the_task_starts_ends_it_at_once():
    nav, visited = FakeActionPort(), []
    task = ReadSignTask(SIGN_A, nav, 5.0, 6.0, lambda: False, visited.append)
    system = TaskSystem(0.1)
    system.submit(task, 0.0)
    system.tick(0.0)
    system.tick(0.1)
    assert task.state == TaskState.SHUTDOWN and nav.handles == [] and visited == [SIGN_A]


def test_shutdown_of_an_interrupted_read_sign_reports_once(rig):
    rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    rig.controller.go_to(Pose("map", 5.0, 5.0), rig.now)
    rig.tick()
    rig.system.shutdown(rig.now)
    assert rig.visited == [SIGN_A]


def test_sign_viewpoints_radius():
    signs = SignViewpoints(0.5)
    signs.update([SIGN_A, SIGN_B])
    assert signs.next_unclaimed() is SIGN_A
    signs.claim(SIGN_A)
    assert signs.next_unclaimed() is SIGN_B
    assert signs.is_listed(Pose("map", 2.4, 1.0)) and not signs.is_listed(Pose("map", 2.6, 1.0))


def test_a_viewpoint_that_left_the_list_and_came_back_is_read_again_up_to_the_cap(phrases):
    rig = Rig(phrases, sign_max_reads=2)
    rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    rig.arrive()
    rig.tick(1.0, times=7)  # dwell over, not read
    assert rig.visited == [SIGN_A] and rig.running().type_name == "Explore"
    rig.controller.sign_viewpoints([SIGN_A])  # republished without a break: no second detour
    rig.tick(times=3)
    assert rig.running().type_name == "Explore"
    rig.controller.sign_viewpoints([])        # text recognition dropped it after the visit ...
    rig.tick()
    again = Pose("map", SIGN_A.x + 0.1, SIGN_A.y, qz=SIGN_A.qz, qw=SIGN_A.qw)
    rig.controller.sign_viewpoints([again])   # ... and offers it again: the sign was read only once
    rig.tick()
    second = rig.running()
    assert second.type_name == "ReadSign" and second.viewpoint is again
    assert rig.ports.go_to.last.goal.pose.x == pytest.approx(2.1)
    rig.arrive()
    rig.tick(1.0, times=7)
    assert rig.visited == [SIGN_A, again] and rig.running().type_name == "Explore"
    rig.controller.sign_viewpoints([])
    rig.controller.sign_viewpoints([SIGN_A])  # a third listing: the cap of 2 is reached
    rig.tick(times=3)
    assert rig.running().type_name == "Explore"
    assert len([t for t in rig.finished if t.type_name == "ReadSign"]) == 2


def test_sign_viewpoints_claims_are_released_only_by_leaving_the_list():
    signs = SignViewpoints(0.5, max_reads=3)
    signs.update([SIGN_A, SIGN_B])
    signs.claim(SIGN_A)
    signs.update([SIGN_A, SIGN_B])
    assert signs.next_unclaimed() is SIGN_B
    signs.claim(SIGN_B)
    signs.update([SIGN_B])            # A left: B keeps its claim
    signs.update([SIGN_A, SIGN_B])
    assert signs.next_unclaimed() is SIGN_A
    signs.claim(SIGN_A)
    assert signs.next_unclaimed() is None
    for _ in range(2):                # reads 2 and 3 of A happened; the 4th is never offered
        signs.update([])
        signs.update([SIGN_A])
        if signs.next_unclaimed() is not None:
            signs.claim(SIGN_A)
    signs.update([])
    signs.update([SIGN_A])
    assert signs.next_unclaimed() is None


def _frames_rig(phrases, frames=3, dwell=12.0):
    log = FrameLog()
    r = Rig(phrases, sign_dwell=dwell, sign_frames=frames)
    r.ports.frames_read_since = log.count_since
    return r, log


def test_read_sign_leaves_after_n_frames_read_at_the_viewpoint(phrases):
    rig, log = _frames_rig(phrases)
    rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    read = rig.running()
    log.add(rig.now - 0.05)  # taken while driving there: does not count
    rig.arrive()
    for _ in range(2):
        rig.tick(1.0)
        log.add(rig.now - 0.5)
    rig.tick(0.1)
    assert rig.running() is read and rig.visited == []  # 2 of 3 frames
    rig.tick(1.0)
    log.add(rig.now - 0.5)
    rig.tick(0.1)
    assert read.state == TaskState.SHUTDOWN and read.outcome.succeeded and "3 frames" in read.outcome.reason
    assert rig.visited == [SIGN_A] and rig.running().type_name == "Explore"


def test_frames_that_do_not_come_leave_at_the_cap_and_a_broken_counter_is_the_cap(phrases):
    rig, log = _frames_rig(phrases, dwell=12.0)
    rig.explore()
    rig.controller.sign_viewpoints([SIGN_A])
    rig.tick()
    read = rig.running()
    rig.arrive()
    log.add(rig.now + 1.0)  # one frame only in 11 s: a starved text node
    rig.tick(1.0, times=11)
    assert rig.running() is read
    rig.tick(1.0, times=2)
    assert read.state == TaskState.SHUTDOWN and "12.0 s" in read.outcome.reason

    def broken(_t):
        raise RuntimeError("no counter")
    rig2 = Rig(phrases, sign_dwell=6.0, sign_frames=3)
    rig2.ports.frames_read_since = broken
    rig2.explore()
    rig2.controller.sign_viewpoints([SIGN_A])
    rig2.tick()
    read = rig2.running()
    rig2.arrive()
    rig2.tick(1.0, times=5)
    assert rig2.running() is read
    rig2.tick(1.0, times=2)
    assert read.state == TaskState.SHUTDOWN and "6.0 s" in read.outcome.reason


def test_frame_log_counts_stamps_since_and_ignores_bad_ones():
    log = FrameLog(size=3)
    assert log.add(10.0) and log.add(11.0)
    assert not log.add(float("nan")) and not log.add(0.0) and not log.add(-1.0)
    assert log.count_since(10.5) == 1 and log.count_since(10.0) == 2 and log.count_since(12.0) == 0
    for stamp in (12.0, 13.0, 14.0):
        log.add(stamp)
    assert log.count_since(0.0) == 3  # only the newest `size` kept
