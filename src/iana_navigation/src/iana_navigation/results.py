"""move_base's outcome -> GoToResult error codes (the thesis' node reported SUCCEEDED on any outcome)."""
import math

# GoalStatus values (actionlib_msgs), copied so this module stays free of ROS imports
SUCCEEDED, ABORTED, REJECTED, PREEMPTED, RECALLED, LOST = 3, 4, 5, 2, 8, 9

NONE, INVALID_GOAL, NO_PATH, BLOCKED, TIMEOUT, PREEMPTED_CODE, NAVIGATION_UNAVAILABLE = 0, 1, 2, 3, 4, 5, 6


def goto_error_code(state, text):
    """(error_code, succeeded) for a finished move_base goal with its status text."""
    text = (text or "").lower()
    if state == SUCCEEDED:
        return NONE, True
    if state in (PREEMPTED, RECALLED):
        return PREEMPTED_CODE, False
    if "rejected" in text or "not finite" in text or "quaternion" in text or "transform" in text:
        return INVALID_GOAL, False
    if "unreachable" in text or "no collision-free path" in text or "no path" in text or "no map" in text:
        return NO_PATH, False
    return BLOCKED, False


def pose_is_valid(x, y, qx, qy, qz, qw):
    values = (x, y, qx, qy, qz, qw)
    if not all(math.isfinite(v) for v in values):
        return False
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    return abs(n - 1.0) < 1e-2
