import threading
import time

from iana_navigation.arbiter import DriverArbiter
from iana_navigation.results import (ABORTED, BLOCKED, INVALID_GOAL, NO_PATH, NONE, PREEMPTED, PREEMPTED_CODE,
                                     SUCCEEDED, goto_error_code, pose_is_valid)


def test_second_driver_waits_until_the_first_released():
    arb = DriverArbiter()
    active = []
    overlap = []

    def driver(name, hold):
        lease = arb.acquire(name, timeout=5)
        assert lease is not None
        active.append(name)
        if len(active) > 1:
            overlap.append(tuple(active))
        end = time.time() + hold
        while time.time() < end and not lease.stop_requested:
            time.sleep(0.005)
        time.sleep(0.05)      # stopping takes a while (downstream cancel)
        active.remove(name)
        arb.release(lease)

    t1 = threading.Thread(target=driver, args=("explore", 10.0))
    t1.start()
    time.sleep(0.05)
    assert arb.holder == "explore"
    t2 = threading.Thread(target=driver, args=("go_to", 0.1))
    t2.start()
    t1.join(3)
    t2.join(3)
    assert not t1.is_alive() and not t2.is_alive()
    assert overlap == []
    assert arb.history == ["explore", "go_to"]
    assert arb.holder is None


def test_acquire_times_out_when_the_holder_never_releases():
    arb = DriverArbiter()
    first = arb.acquire("a")
    assert arb.acquire("b", timeout=0.1) is None
    assert first.stop_requested
    arb.release(first)
    assert arb.acquire("b", timeout=0.1) is not None


def test_release_by_a_stale_lease_is_ignored():
    arb = DriverArbiter()
    a = arb.acquire("a")
    arb.release(a)
    b = arb.acquire("b")
    arb.release(a)
    assert arb.holder == "b"
    arb.release(b)


def test_move_base_outcomes_map_to_goto_codes():
    assert goto_error_code(SUCCEEDED, "goal reached") == (NONE, True)
    assert goto_error_code(PREEMPTED, "goal cancelled") == (PREEMPTED_CODE, False)
    assert goto_error_code(ABORTED, "rejected: goal position is not finite (NaN/inf)")[0] == INVALID_GOAL
    assert goto_error_code(ABORTED, "goal unreachable in the map: goal is in an obstacle")[0] == NO_PATH
    assert goto_error_code(ABORTED, "failed to find a valid plan/control even after 4 recovery")[0] == BLOCKED


def test_pose_validation():
    assert pose_is_valid(1, 2, 0, 0, 0, 1)
    assert not pose_is_valid(float("nan"), 2, 0, 0, 0, 1)
    assert not pose_is_valid(1, 2, 0, 0, 0, 0)
