"""Sanitising incoming commands: NaN, infinite or out-of-range values never reach the physics."""
import math


def sanitize_velocity(v, w, max_v, max_w):
    """Returns (v, w, problem): finite values inside +-max, and a description of what was wrong (or None).

    A non-finite component stops the robot (a broken command must not keep it moving); a too-large one is
    clamped to the limit, as the Kobuki firmware does.
    """
    if not (math.isfinite(v) and math.isfinite(w)):
        return 0.0, 0.0, 'non-finite velocity command (linear.x=%r, angular.z=%r): stopping' % (v, w)
    problem = None
    if abs(v) > max_v or abs(w) > max_w:
        problem = 'velocity command (%.3g m/s, %.3g rad/s) beyond the limits (%.3g m/s, %.3g rad/s): clamped' % (
            v, w, max_v, max_w)
    return max(-max_v, min(max_v, v)), max(-max_w, min(max_w, w)), problem


def sanitize_pan_tilt(pan, tilt, limit):
    """Returns (pan, tilt, problem) with both angles inside +-limit [rad]; non-finite input gives None angles."""
    if not (math.isfinite(pan) and math.isfinite(tilt)):
        return None, None, 'non-finite pan/tilt command (%r, %r): ignored' % (pan, tilt)
    problem = None
    if abs(pan) > limit or abs(tilt) > limit:
        problem = 'pan/tilt command (%.3g, %.3g) rad beyond +-%.3g rad: clamped' % (pan, tilt, limit)
    return max(-limit, min(limit, pan)), max(-limit, min(limit, tilt)), problem
