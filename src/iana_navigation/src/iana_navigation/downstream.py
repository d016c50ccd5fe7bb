"""One goal on a downstream action server (move_base, an explorer) from send to result, free of ROS imports.

The node passes actionlib's SimpleActionClient and a clock over rospy (now() s, sleep(s), is_shutdown()); the tests
pass fakes.
"""
from iana_navigation.results import ABORTED, LOST, PREEMPTED, RECALLED, REJECTED, SUCCEEDED

TERMINAL = (SUCCEEDED, ABORTED, REJECTED, PREEMPTED, RECALLED, LOST)


def await_result(client, clock, poll_period, timeout):
    """The goal's result message, waiting up to timeout s for it once its status is terminal.

    actionlib sends status and result on two topics: the terminal status can arrive first, and get_result() is None
    until the result does (an imvs_office exploration that ran out of time was reported with error_code NONE).
    None if no result came within timeout (a LOST goal, a server that died)."""
    end = clock.now() + timeout
    result = client.get_result()
    while result is None and clock.now() < end and not clock.is_shutdown():
        clock.sleep(poll_period)
        result = client.get_result()
    return result


def run_goal(client, goal, feedback, stop_reason, clock, poll_period, handover_timeout, result_timeout):
    """Send goal and follow it to its end. stop_reason() returns why to stop now (cancel, a new driver) or None.

    Returns (state, result, text): state is the terminal GoalStatus or "preempted" (stopped, or shutdown)."""
    client.send_goal(goal, feedback_cb=feedback)
    while not clock.is_shutdown():
        why = stop_reason()
        if why:
            client.cancel_goal()
            end = clock.now() + handover_timeout
            while client.get_state() not in TERMINAL and clock.now() < end and not clock.is_shutdown():
                clock.sleep(poll_period)
            result = await_result(client, clock, poll_period, result_timeout) \
                if client.get_state() in TERMINAL else None
            return "preempted", result, why
        state = client.get_state()
        if state in TERMINAL:
            return state, await_result(client, clock, poll_period, result_timeout), client.get_goal_status_text()
        clock.sleep(poll_period)
    client.cancel_goal()
    return "preempted", None, "shutdown"
