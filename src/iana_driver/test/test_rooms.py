"""The robot's room (rooms.py), the selection's room_bonus, and resuming a preempted exploration."""
import numpy as np
import pytest

from iana_driver.frontier_explorer import GOAL, FrontierExplorer, FrontierExplorerConfig
from iana_driver.frontiers import detect_frontiers
from iana_driver.grid import Grid
from iana_driver.rooms import mark_room_frontiers, room_mask
from iana_driver.selection import SelectionConfig, select_frontier

RES = 0.05


def two_rooms(door=1.0):
    """8 m x 4 m, split at x = 4 m by a wall with a door of `door` m; free inside, walls on the border."""
    d = np.zeros((80, 160), dtype=np.int16)
    d[0, :] = d[-1, :] = d[:, 0] = d[:, -1] = 100
    d[:, 80] = 100
    lo = 40 - int(round(door / RES / 2))
    d[lo:lo + int(round(door / RES)), 80] = 0
    return d


def test_a_door_splits_the_free_space_into_two_rooms():
    g = Grid(two_rooms(1.0), RES)
    west = room_mask(g, (2.0, 2.0), 50, 0.65)
    assert west is not None
    assert west[40, 40]                        # the west room's middle
    assert not west[40, 120]                   # the east room's middle
    assert not west[40, 95]                    # 0.75 m behind the door
    assert west[int(0.4 / RES), 40]            # 0.4 m from the west room's south wall (goal_clearance 0.35)
    assert west[1, 40] and west[10, 79]        # cells at its walls belong to it
    assert not west[10, 81]                    # but not the cell behind the thin wall


def test_an_opening_wider_than_twice_door_clearance_joins_the_rooms():
    g = Grid(two_rooms(2.0), RES)
    west = room_mask(g, (2.0, 2.0), 50, 0.65)
    assert west[40, 120]


def test_a_robot_beside_the_door_belongs_to_its_room():
    g = Grid(two_rooms(1.0), RES)
    beside = room_mask(g, (3.5, 2.0), 50, 0.65)                     # 0.5 m before it, in the west room
    assert beside is not None and beside[40, 40] and not beside[40, 120]
    assert room_mask(g, (2.0, 2.0), 50, 0.0) is None                # switched off


def test_frontiers_in_the_robot_s_room_are_marked():
    d = two_rooms(1.0)
    d[-1, 20:50] = -1                          # opening in the west room's north wall
    d[-1, 110:140] = -1                        # and in the east room's
    g = Grid(d, RES)
    fr, _ = detect_frontiers(g, (3.0, 2.0), robot_radius=0.22, min_size=0.3)
    assert len(fr) == 2
    mark_room_frontiers(g, fr, (3.0, 2.0), 50, 0.65)
    by_x = sorted(fr, key=lambda f: f.goal[0])
    assert by_x[0].in_room and not by_x[1].in_room


class F:
    def __init__(self, goal, dist, in_room=False):
        self.goal, self.path_distance, self.size, self.in_room = goal, dist, 1.0, in_room


def test_room_bonus_finishes_the_room_before_a_nearer_frontier_behind_its_door():
    corner = F((0.5, 3.5), 4.0, in_room=True)
    corridor = F((5.0, 2.0), 2.0)
    off = SelectionConfig(heading_weight=0.0, room_bonus=0.0)
    on = SelectionConfig(heading_weight=0.0, room_bonus=3.0)
    assert select_frontier(off, [corner, corridor], (2.0, 2.0, 0.0)) is corridor
    assert select_frontier(on, [corner, corridor], (2.0, 2.0, 0.0)) is corner
    far_corner = F((0.5, 3.5), 6.0, in_room=True)        # more than room_bonus farther: the nearer one wins
    assert select_frontier(on, [far_corner, corridor], (2.0, 2.0, 0.0)) is corridor


def test_room_bonus_must_be_finite_and_non_negative():
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError):
            SelectionConfig(room_bonus=bad).validate()
    with pytest.raises(ValueError):
        FrontierExplorerConfig(door_clearance=-0.1).validate()
    with pytest.raises(ValueError):
        FrontierExplorerConfig(resume_memory=float("nan")).validate()


def test_the_explorer_goes_to_the_room_s_frontier_first():
    d = two_rooms(1.0)
    d[-1, 10:30] = -1                          # 1 m opening, west room, 2.5 m away by path from (3.0, 2.0)
    d[-1, 95:115] = -1                         # 1 m opening, east room, ~2 m away through the door
    g = Grid(d, RES)
    # window_penalty 0: the openings lie at the map's edge and would count as windows (no room bonus for those)
    cfg = FrontierExplorerConfig(robot_radius=0.22, seen_range=0.0,
                                 selection=SelectionConfig(heading_weight=0.0, window_penalty=0.0))
    pose = (3.6, 2.0, 0.0)
    plain = FrontierExplorer(cfg).update(g, pose, 0.0)
    cfg_room = FrontierExplorerConfig(robot_radius=0.22, seen_range=0.0,
                                      selection=SelectionConfig(heading_weight=0.0, window_penalty=0.0, room_bonus=3.0))
    roomy = FrontierExplorer(cfg_room).update(g, pose, 0.0)
    assert plain.kind == GOAL and roomy.kind == GOAL
    assert plain.goal[0] > 4.0                 # without the term: the east room's nearer frontier
    assert roomy.goal[0] < 4.0                 # with it: the west room's own frontier first


def test_a_resumed_exploration_keeps_its_memory_but_not_its_drive():
    d = two_rooms(1.0)
    d[-1, 20:50] = -1
    g = Grid(d, RES)
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.22, seen_range=0.0, resume_memory=100.0))
    first = ex.update(g, (3.0, 2.0, 0.0), 0.0)
    assert first.kind == GOAL
    ex.visited.add((7.0, 3.5))
    ex.given_up.add((6.0, 1.0))
    ex.blacklist.add((1.0, 1.0))
    ex.pause(10.0)
    assert ex.resumable(50.0) and not ex.resumable(111.0)
    ex.resume(50.0)
    assert not ex.resumable(51.0)              # resumed: running again
    assert ex.goal is None and ex.fallbacks == 0 and ex.blacklist.points == []
    assert ex.visited.contains((7.0, 3.5)) and ex.given_up.contains((6.0, 1.0))
    again = ex.update(g, (3.0, 2.0, 0.0), 50.0)
    assert again.kind == GOAL and again.goal == first.goal


def test_resume_memory_zero_never_resumes():
    ex = FrontierExplorer(FrontierExplorerConfig(resume_memory=0.0))
    ex.pause(10.0)
    assert ex.resumable(10.0) and not ex.resumable(10.5)


def test_room_bonus_leaves_window_frontiers_of_the_room_for_last():
    corner = F((0.5, 3.5), 4.0, in_room=True)
    glass = F((1.0, 0.5), 4.0, in_room=True)
    glass.window = True
    corridor = F((5.0, 2.0), 2.0)
    cfg = SelectionConfig(heading_weight=0.0, room_bonus=3.0, window_penalty=0.5)
    assert select_frontier(cfg, [glass, corridor], (2.0, 2.0, 0.0)) is corridor
    assert select_frontier(cfg, [glass, corner, corridor], (2.0, 2.0, 0.0)) is corner
