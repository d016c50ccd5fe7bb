"""Checks of user commands and person events; each returns a reason string, or None if valid."""
import math
import unicodedata

MAX_NAME_LENGTH = 64   # characters; iana_msgs/Person.name and PersonName.name allow 1..64
MAX_LABEL_LENGTH = 64  # characters; door-sign lines are short, longer input is not a label


def text_problem(text, what, max_length):
    if not isinstance(text, str):
        return "%s is not text" % what
    if not text.strip():
        return "%s is empty" % what
    if len(text) > max_length:
        return "%s has %d characters, at most %d are allowed" % (what, len(text), max_length)
    for character in text:
        if unicodedata.category(character).startswith("C"):
            return "%s contains the non-printable character U+%04X" % (what, ord(character))
    return None


def name_problem(name):
    return text_problem(name, "name", MAX_NAME_LENGTH)


def label_problem(label):
    return text_problem(label, "label", MAX_LABEL_LENGTH)


def normalise_label(label):
    """Labels compare case-insensitively with runs of whitespace collapsed (iana_msgs/GoToLabel)."""
    return " ".join(label.split()).casefold()


def until_problem(until, now):
    """until [s] is absolute; 0 means no limit."""
    if not math.isfinite(until):
        return "time limit is not a finite number"
    if until != 0.0 and until <= now:
        return "time limit %.3f s lies %.3f s in the past" % (until, now - until)
    return None


def pose_problem(pose):
    if not pose.frame_id or pose.frame_id.startswith("/"):
        return "goal frame_id %r is empty or starts with '/'" % (pose.frame_id,)
    values = (pose.x, pose.y, pose.z, pose.qx, pose.qy, pose.qz, pose.qw)
    if not all(math.isfinite(v) for v in values):
        return "goal pose contains NaN or infinity"
    norm = math.sqrt(pose.qx ** 2 + pose.qy ** 2 + pose.qz ** 2 + pose.qw ** 2)
    if norm != 0.0 and abs(norm - 1.0) > QUATERNION_NORM_TOLERANCE:
        return "goal orientation is not a unit quaternion (norm %.3f)" % norm
    return None


# A UI that builds quaternions from yaw in float32 is off by ~1e-7; anything beyond 1 %
# is a different kind of mistake (degrees, Euler angles) that should not be guessed away.
QUATERNION_NORM_TOLERANCE = 0.01


def normalised_pose(pose):
    """The pose with a unit quaternion; an all-zero quaternion means "keep the initial heading"
    (the thesis' Goto(x, y) form) and becomes the identity."""
    norm = math.sqrt(pose.qx ** 2 + pose.qy ** 2 + pose.qz ** 2 + pose.qw ** 2)
    if norm == 0.0:
        q = (0.0, 0.0, 0.0, 1.0)
    else:
        q = (pose.qx / norm, pose.qy / norm, pose.qz / norm, pose.qw / norm)
    return type(pose)(pose.frame_id, pose.x, pose.y, pose.z, *q)
