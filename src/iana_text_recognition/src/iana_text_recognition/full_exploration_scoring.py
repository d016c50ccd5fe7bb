"""Scoring of the full-stack imvs_office benchmark against the simulator's truth (ROS-free; used by
benchmark/full_exploration_driver).

Labels move while the run goes on: SLAM optimises its graph and every sign follows its node (run 4 of session 4:
5.2H14 moved 0.33 m in the optimisation right after the exploration ended). The controller resolves a
GoToLabel when the task starts, so a GoToLabel is judged against the label as it was published then, not
against a copy taken at the end of the exploration: against that copy, run 4's 5.2H14 "ended 0.48 m from its
approach pose" although the robot stood 0.10 m from the approach pose it had been sent to.
"""

import bisect
import math
from typing import List, Optional, Sequence, Tuple

import numpy as np


class LabelHistory:
    """Every map_labels message of a run, by receive time [s]."""

    def __init__(self):
        self._times: List[float] = []
        self._labels: List[Sequence] = []

    def add(self, time: float, labels: Sequence) -> None:
        if self._times and time < self._times[-1]:
            raise ValueError('map_labels out of order (%.3f s after %.3f s)' % (time, self._times[-1]))
        self._times.append(float(time))
        self._labels.append(list(labels))

    def at(self, time: float) -> Sequence:
        """The labels published last at or before `time` ([] before the first message)."""
        i = bisect.bisect_right(self._times, time)
        return self._labels[i - 1] if i else []

    def latest(self) -> Sequence:
        return self._labels[-1] if self._labels else []


def find_text(labels: Sequence, text: str, kind: int) -> Optional[object]:
    for label in labels:
        if label.kind == kind and label.text == text:
            return label
    return None


def distance(a: Tuple[float, float], b: Tuple[float, float]) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


def facing_error_deg(pose: Tuple[float, float, float], target: Tuple[float, float]) -> float:
    """Angle between the robot's heading and the direction to `target` (0 = looking straight at it)."""
    bearing = math.atan2(target[1] - pose[1], target[0] - pose[0])
    return abs(math.degrees(math.atan2(math.sin(bearing - pose[2]), math.cos(bearing - pose[2]))))


def goto_reached(appeared: bool, finished: bool, errors: Sequence[str], miss: float, radius: float) -> bool:
    """A GoToLabel reached its label: the task ran, ended without an error, and the true pose is within
    `radius` of the approach pose the task was sent to."""
    return bool(appeared and finished and not errors and miss <= radius)


def grid_array(data, width: int, height: int) -> np.ndarray:
    return np.asarray(data, dtype=np.int16).reshape(height, width)


def known_free_share(truth: np.ndarray, truth_res: float, truth_origin: Tuple[float, float],
                     slam: np.ndarray, slam_res: float, slam_origin: Tuple[float, float],
                     free_threshold: int = 25) -> float:
    """Share of the true map's free cells that the SLAM map knows as free (same frame, any resolution)."""
    ys, xs = np.nonzero(truth == 0)
    if not len(xs):
        return 0.0
    wx = truth_origin[0] + (xs + 0.5) * truth_res
    wy = truth_origin[1] + (ys + 0.5) * truth_res
    cx = np.floor((wx - slam_origin[0]) / slam_res).astype(int)
    cy = np.floor((wy - slam_origin[1]) / slam_res).astype(int)
    inside = (cx >= 0) & (cy >= 0) & (cx < slam.shape[1]) & (cy < slam.shape[0])
    free = np.zeros(len(xs), dtype=bool)
    values = slam[cy[inside], cx[inside]]
    free[inside] = (values >= 0) & (values < free_threshold)
    return float(free.mean())
