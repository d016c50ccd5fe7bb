"""Range checks for the node's durations (ROS-free): a bad value gets a logged error and the default, so the node
keeps running with a sane value instead of spinning (poll_period 0) or never waiting (negative or NaN timeouts)."""
import math


def checked_duration(name, value, default, allow_zero=False):
    """(seconds, error): value as float if finite and > 0 (>= 0 with allow_zero), else (default, message)."""
    try:
        seconds = float(value)
    except (TypeError, ValueError):
        seconds = float("nan")
    if math.isfinite(seconds) and (seconds > 0.0 or (allow_zero and seconds == 0.0)):
        return seconds, None
    return default, "iana_navigation: ~%s = %r is not a duration %s 0 s; using the default %.2f s" % (
        name, value, ">=" if allow_zero else ">", default)
