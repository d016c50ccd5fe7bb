"""What tasks need from the outside world, as plain types; the node implements them with actionlib.

A task never blocks: it sends a goal, gets a handle, and polls ``status()`` in its updates.
"""
import enum
from dataclasses import dataclass, field
from typing import List, Tuple


class GoalStatus(enum.Enum):
    WAITING = "waiting"      # no server connected (not yet, or not any more)
    ACTIVE = "active"        # sent to a connected server, no result yet
    SUCCEEDED = "succeeded"
    FAILED = "failed"        # aborted, rejected, or a result with an error code


@dataclass(frozen=True)
class Pose:
    """A goal pose: position in m and orientation as a unit quaternion, in frame_id."""

    frame_id: str
    x: float
    y: float
    z: float = 0.0
    qx: float = 0.0
    qy: float = 0.0
    qz: float = 0.0
    qw: float = 1.0


@dataclass(frozen=True)
class ExploreGoal:
    time_allowance: float  # s; 0 = no limit


@dataclass(frozen=True)
class GoToGoal:
    pose: Pose


@dataclass(frozen=True)
class SayGoal:
    text: str
    language: str


@dataclass(frozen=True)
class StoreResult:
    success: bool
    message: str = ""
    person_id: int = 0


@dataclass(frozen=True)
class MapLabel:
    text: str
    approach_pose: Pose


@dataclass
class FaceVectors:
    """Opaque face embeddings handed from the person event to the person store."""

    vectors: List[Tuple[float, ...]] = field(default_factory=list)


class GoalHandle:
    """Interface of one sent goal."""

    def status(self):
        raise NotImplementedError

    @property
    def message(self):
        """Why the goal failed (empty otherwise)."""
        return ""

    def cancel(self):
        raise NotImplementedError


class ActionPort:
    """Interface of one action client; send() must not block."""

    def send(self, goal):
        raise NotImplementedError


class PendingStore:
    """Interface of a running person-store call; done() and result() must not block."""

    def done(self):
        raise NotImplementedError

    def result(self):
        raise NotImplementedError


class PersonStore:
    """Interface of the person-data service; add() must not block."""

    def add(self, name, face_vectors):
        raise NotImplementedError
