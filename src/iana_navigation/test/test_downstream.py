"""run_goal against a fake action client on a fake clock: status and result arrive at separate times."""
from iana_navigation.downstream import run_goal
from iana_navigation.results import PREEMPTED, SUCCEEDED

ACTIVE = 1   # actionlib_msgs GoalStatus.ACTIVE


class Clock:
    def __init__(self):
        self.t = 0.0
        self.sleeps = 0

    def now(self):
        return self.t

    def sleep(self, s):
        self.t += s
        self.sleeps += 1

    def is_shutdown(self):
        return self.t > 1000.0       # a loop that never ends fails the test instead of hanging it


class Client:
    """Goal status `state` from status_at s, result from result_at s (None: never), like two actionlib topics."""

    def __init__(self, clock, state=SUCCEEDED, status_at=0.2, result_at=0.5, cancel_state=PREEMPTED):
        self.clock, self.state, self.status_at, self.result_at = clock, state, status_at, result_at
        self.cancel_state = cancel_state
        self.sent = []
        self.cancelled_at = None

    def send_goal(self, goal, feedback_cb=None):
        self.sent.append(goal)

    def cancel_goal(self):
        self.cancelled_at = self.clock.now()
        self.state, self.status_at = self.cancel_state, self.clock.now() + 0.3
        if self.result_at is not None:
            self.result_at = self.status_at + 0.4

    def get_state(self):
        return self.state if self.clock.now() >= self.status_at else ACTIVE

    def get_result(self):
        if self.result_at is None or self.clock.now() < self.result_at:
            return None
        return {"error_code": 4, "state": self.state}

    def get_goal_status_text(self):
        return "time allowance used up" if self.clock.now() >= self.status_at else ""


def run(client, clock, stop=lambda: None):
    return run_goal(client, "goal", None, stop, clock, poll_period=0.05, handover_timeout=10.0, result_timeout=2.0)


def test_a_terminal_status_before_its_result_waits_for_the_result():
    clock = Clock()
    client = Client(clock, status_at=0.2, result_at=0.5)
    state, result, text = run(client, clock)
    assert state == SUCCEEDED
    assert result == {"error_code": 4, "state": SUCCEEDED}   # was None: reported as error_code NONE
    assert text == "time allowance used up"
    assert 0.5 <= clock.t < 0.6
    assert client.sent == ["goal"]


def test_a_result_that_never_comes_ends_after_result_timeout():
    clock = Clock()
    client = Client(clock, state=SUCCEEDED, status_at=0.2, result_at=None)
    state, result, _ = run(client, clock)
    assert state == SUCCEEDED and result is None
    assert 2.2 <= clock.t < 2.4


def test_a_result_already_there_costs_no_wait():
    clock = Clock()
    client = Client(clock, status_at=0.2, result_at=0.2)
    state, result, _ = run(client, clock)
    assert result is not None
    assert clock.t < 0.3


def test_a_stop_cancels_and_returns_the_result_of_the_cancelled_goal():
    clock = Clock()
    client = Client(clock, status_at=100.0, result_at=100.0)
    state, result, why = run(client, clock, stop=lambda: "cancelled" if clock.now() >= 1.0 else None)
    assert state == "preempted" and why == "cancelled"
    assert 1.0 <= client.cancelled_at < 1.1
    assert result == {"error_code": 4, "state": PREEMPTED}    # status at +0.3 s, result at +0.7 s
    assert clock.t >= client.cancelled_at + 0.7


def test_a_driver_that_never_stops_is_left_after_handover_timeout():
    clock = Clock()
    client = Client(clock, status_at=100.0, result_at=None, cancel_state=ACTIVE)
    state, result, _ = run(client, clock, stop=lambda: "preempted by another navigation goal")
    assert state == "preempted" and result is None
    assert 10.0 <= clock.t < 10.2
