"""Scoring of the full-stack benchmark (no ROS): a GoToLabel is judged against the label it was sent to."""

from collections import namedtuple

import numpy as np
import pytest

from iana_text_recognition import full_exploration_scoring as scoring

Point = namedtuple('Point', 'x y')
Pose = namedtuple('Pose', 'position')
Label = namedtuple('Label', 'kind text pose approach_pose')
ROOM, LINE = 0, 1


def label(text, x, y, ax, ay, kind=ROOM):
    return Label(kind, text, Pose(Point(x, y)), Pose(Point(ax, ay)))


def test_a_goto_label_is_judged_against_the_label_published_when_its_task_started():
    """Session 4, run 4: SLAM's optimisation right after the exploration moved 5.2H14 by 0.33 m; the controller
    drove to the moved label, the benchmark compared with its copy from the end of the exploration."""
    history = scoring.LabelHistory()
    history.add(1499.1, [label('5.2H14', 19.90, 1.21, 19.90, 0.21), label('Projektraum', 19.90, 1.21, 19.90, 0.21, LINE)])
    history.add(1506.6, [label('5.2H14', 20.23, 1.16, 20.21, 0.16)])
    history.add(1751.3, [label('5.2H14', 20.29, 1.18, 20.28, 0.18)])
    truth = (20.38, 0.21, 1.5708)
    at_end_of_exploration = scoring.find_text(history.at(1500.0), '5.2H14', ROOM)
    sent_to = scoring.find_text(history.at(1751.5), '5.2H14', ROOM)
    stale = scoring.distance(truth[:2], (at_end_of_exploration.approach_pose.position.x,
                                         at_end_of_exploration.approach_pose.position.y))
    miss = scoring.distance(truth[:2], (sent_to.approach_pose.position.x, sent_to.approach_pose.position.y))
    assert stale == pytest.approx(0.48, abs=0.01)
    assert miss == pytest.approx(0.10, abs=0.01)
    assert not scoring.goto_reached(True, True, [], stale, 0.35)
    assert scoring.goto_reached(True, True, [], miss, 0.35)
    # An error on iana/controller/errors, a task that never ran or never ended is not reached, however close.
    assert not scoring.goto_reached(True, True, ['GoToLabel#38: no plan'], miss, 0.35)
    assert not scoring.goto_reached(False, True, [], miss, 0.35)
    assert not scoring.goto_reached(True, False, [], miss, 0.35)
    # Before the first message there is nothing; a name line is not a room number.
    assert list(history.at(10.0)) == []
    assert scoring.find_text(history.at(1500.0), 'Projektraum', ROOM) is None
    assert scoring.find_text(history.latest(), '5.2H14', ROOM).pose.position.x == 20.29
    with pytest.raises(ValueError):
        history.add(1000.0, [])


def test_facing_error_is_the_angle_between_heading_and_target():
    assert scoring.facing_error_deg((0.0, 0.0, 0.0), (1.0, 0.0)) == pytest.approx(0.0)
    assert scoring.facing_error_deg((0.0, 0.0, 0.0), (0.0, -1.0)) == pytest.approx(90.0)
    assert scoring.facing_error_deg((0.0, 0.0, 3.0), (-1.0, 0.0)) == pytest.approx(8.1, abs=0.1)


def test_known_free_share_compares_grids_of_other_resolution_and_origin():
    truth = np.full((10, 10), 100, np.int16)
    truth[2:8, 2:8] = 0                       # 36 free cells of 0.1 m: x, y in [0.2, 0.8]
    slam = np.full((20, 20), -1, np.int16)    # 0.05 m cells, origin (0.1, 0.1)
    slam[:, :8] = 0                           # known free up to x = 0.5: half of the true free area
    assert scoring.known_free_share(truth, 0.1, (0.0, 0.0), slam, 0.05, (0.1, 0.1)) == pytest.approx(0.5)
    slam[:, :] = 30                           # "likely free" but above the threshold: not known free
    assert scoring.known_free_share(truth, 0.1, (0.0, 0.0), slam, 0.05, (0.1, 0.1)) == 0.0
    assert scoring.known_free_share(np.full((3, 3), 100, np.int16), 0.1, (0, 0), slam, 0.05, (0, 0)) == 0.0
