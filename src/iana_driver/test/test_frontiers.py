import math
import os
import random

import numpy as np
import pytest

from iana_driver.coverage import coverage
from iana_driver.frontier_explorer import COMPLETE, GOAL, RANDOM, STUCK, WAIT, FrontierExplorer, FrontierExplorerConfig
from iana_driver.frontiers import blocked_by_costmap, detect_frontiers, seen_through_cells
from iana_driver.grid import Grid, standable_mask
from iana_driver.selection import Blacklist, SelectionConfig, heading_change, is_current, select_frontier

RES = 0.1


def room(h=30, w=40):
    """Closed room, free inside, walls on the border."""
    d = np.zeros((h, w), dtype=np.int16)
    d[0, :] = d[-1, :] = d[:, 0] = d[:, -1] = 100
    return d


def grid(d):
    return Grid(d, RES)


def test_closed_room_has_no_frontier():
    fr, reach = detect_frontiers(grid(room()), (2.0, 1.5), robot_radius=0.2)
    assert reach.start is not None
    assert fr == []


def test_opening_gives_one_cluster_with_a_standable_goal():
    d = room()
    d[10:20, -1] = -1                  # 1 m opening in the east wall, unknown behind
    g = grid(d)
    fr, _ = detect_frontiers(g, (1.0, 1.5), robot_radius=0.2, min_size=0.3)
    assert len(fr) == 1
    f = fr[0]
    # The cells at the jambs are within the robot's radius of the wall: only the middle 8 border it.
    assert len(f.cells) == 8
    assert f.size == pytest.approx(0.8)
    assert standable_mask(g, 50, 0.2)[f.goal_cell]
    assert f.goal[0] == pytest.approx(3.85)            # last column before the opening
    assert 1.0 <= f.goal[1] <= 2.0
    assert f.path_distance == pytest.approx(2.8)      # BFS cells from column 10 to 38


def test_two_separate_openings_give_two_clusters_sorted_by_distance():
    d = room()
    d[10:20, -1] = -1
    d[-1, 3:10] = -1
    fr, _ = detect_frontiers(grid(d), (0.5, 2.5), robot_radius=0.2, min_size=0.3)
    assert len(fr) == 2
    assert fr[0].path_distance <= fr[1].path_distance
    assert fr[0].goal[1] > 2.5          # the north opening is the nearer one


def test_small_frontier_is_dropped():
    d = room()
    d[15:17, -1] = -1
    fr, _ = detect_frontiers(grid(d), (1.0, 1.5), robot_radius=0.2, min_size=0.3)
    assert fr == []


def test_frontier_behind_a_door_narrower_than_the_robot_is_unreachable():
    d = room(30, 60)
    d[:, 30] = 100
    d[14:17, 30] = 0                   # a 0.3 m gap: the 0.2 m radius robot does not fit
    d[1:-1, 31:-1] = -1               # unknown behind the wall
    fr, _ = detect_frontiers(grid(d), (1.0, 1.5), robot_radius=0.2)
    assert fr == []
    d[10:20, 30] = 0                   # widen it to 1 m
    fr, _ = detect_frontiers(grid(d), (1.0, 1.5), robot_radius=0.2)
    assert len(fr) == 1


def test_robot_on_unknown_or_occupied_gives_no_start():
    d = room()
    d[5:25, 5:35] = -1
    _, reach = detect_frontiers(grid(d), (2.0, 1.5), robot_radius=0.2, snap_radius=0.3)
    assert reach.start is None


def test_robot_next_to_a_wall_snaps_to_a_standable_cell():
    d = room()
    d[10:20, -1] = -1
    fr, reach = detect_frontiers(grid(d), (0.15, 1.5), robot_radius=0.2, snap_radius=0.3)
    assert reach.start is not None and len(fr) == 1


def test_nearest_strategy_and_cost_strategy_with_gain():
    d = room(30, 80)
    d[10:17, -1] = -1                      # short opening far east (0.7 m)
    d[-1, 60:78] = -1                      # long opening near the north-east (1.8 m)
    g = grid(d)
    pose = (6.0, 1.5, 0.0)
    fr, _ = detect_frontiers(g, pose[:2], robot_radius=0.2, min_size=0.3)
    assert len(fr) == 2
    nearest = select_frontier(SelectionConfig(strategy="nearest"), fr, pose)
    assert nearest is fr[0]
    gainy = select_frontier(SelectionConfig(distance_weight=0.1, gain_weight=2.0, heading_weight=0.0), fr, pose)
    assert gainy.size == max(f.size for f in fr)


def test_heading_change():
    assert heading_change((0, 0, 0), (1, 0)) == pytest.approx(0)
    assert heading_change((0, 0, 0), (-1, 0)) == pytest.approx(math.pi)
    assert heading_change((0, 0, math.pi / 2), (1, 0)) == pytest.approx(math.pi / 2)


class F:
    def __init__(self, goal, dist, size=1.0):
        self.goal, self.path_distance, self.size = goal, dist, size


def test_hysteresis_keeps_the_current_goal_against_a_slightly_better_one():
    cfg = SelectionConfig(heading_weight=0.0, gain_weight=0.0, hysteresis_bonus=1.0)
    a, b = F((5.0, 0.0), 5.0), F((0.0, 4.5), 4.5)
    assert select_frontier(cfg, [a, b], (0, 0, 0)) is b
    assert select_frontier(cfg, [a, b], (0, 0, 0), current_goal=(5.0, 0.1)) is a
    c = F((0.0, 3.0), 3.0)             # much better: switch
    assert select_frontier(cfg, [a, c], (0, 0, 0), current_goal=(5.0, 0.1)) is c


def test_blacklist_skips_goals_and_random_is_size_weighted():
    bl = Blacklist(0.5)
    a, b = F((1.0, 0.0), 1.0, size=0.5), F((3.0, 0.0), 3.0, size=4.5)
    bl.add((1.2, 0.1))
    cfg = SelectionConfig(strategy="nearest")
    assert select_frontier(cfg, [a, b], (0, 0, 0), blacklist=bl) is b
    bl.add((3.0, 0.0))
    assert select_frontier(cfg, [a, b], (0, 0, 0), blacklist=bl) is None
    rng = random.Random(7)
    picks = [select_frontier(SelectionConfig(strategy="random"), [a, b], (0, 0, 0), rng=rng) for _ in range(400)]
    share = sum(p is b for p in picks) / len(picks)
    assert 0.8 < share < 0.97           # expected 0.9


def test_unknown_strategy_rejected():
    with pytest.raises(ValueError):
        FrontierExplorer(FrontierExplorerConfig(selection=SelectionConfig(strategy="closest-ish")))


def open_room():
    d = room()
    d[10:20, -1] = -1
    return grid(d)


def test_explorer_goal_then_complete_when_closed():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2))
    dec = ex.update(open_room(), (1.0, 1.5, 0.0), 0.0)
    assert dec.kind == GOAL and dec.goal is not None
    assert ex.update(grid(room()), (1.0, 1.5, 0.0), 1.0).kind == WAIT       # confirm first
    assert ex.update(grid(room()), (1.0, 1.5, 0.0), 2.0).kind == WAIT
    assert ex.update(grid(room()), (1.0, 1.5, 0.0), 3.0).kind == COMPLETE


def test_failed_goal_is_blacklisted_then_random_then_stuck():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, max_random_fallbacks=2, max_goal_failures=5,
                                                 seen_range=0.0))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    assert ex.update(g, pose, 0.0).kind == GOAL
    ex.goal_failed("aborted")
    assert ex.update(g, pose, 1.0).kind == RANDOM
    assert ex.blacklist.points            # kept until random_done
    ex.random_done()
    assert ex.update(g, pose, 2.0).kind == GOAL
    ex.goal_failed("aborted")
    assert ex.update(g, pose, 3.0).kind == RANDOM
    ex.random_done()
    ex.update(g, pose, 4.0)
    ex.goal_failed("aborted")
    assert ex.update(g, pose, 5.0).kind == STUCK


def test_no_progress_blacklists_the_goal():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, progress_timeout=10.0, seen_range=0.0))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    goal = ex.update(g, pose, 0.0).goal
    assert ex.update(g, pose, 9.0).kind == GOAL
    moved = (pose[0] + 1.0, pose[1], 0.0)  # progress resets the clock
    assert ex.update(g, moved, 15.0).kind == GOAL
    assert not ex.blacklist.contains(goal)
    assert ex.update(g, moved, 26.0).kind == RANDOM
    assert ex.blacklist.contains(goal)


def test_robot_off_the_map_asks_for_random_driving():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2))
    dec = ex.update(open_room(), (50.0, 50.0, 0.0), 0.0)
    assert dec.kind == RANDOM and dec.duration == ex.cfg.off_map_duration < ex.cfg.random_duration


def test_coverage_against_ground_truth():
    truth = grid(room())
    explored = np.full(truth.data.shape, -1, dtype=np.int16)
    explored[:, :20] = truth.data[:, :20]
    cov = coverage(truth, grid(explored), (1.0, 1.5))
    assert cov == pytest.approx(19 / 38, abs=1e-6)
    assert coverage(truth, truth, (1.0, 1.5)) == 1.0
    shifted = Grid(truth.data.copy(), RES, origin_x=-1.0)        # same map 1 m off: part outside
    assert coverage(truth, shifted, (1.0, 1.5)) < 1.0


def test_reached_goal_whose_frontier_stays_is_not_revisited():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    goal = ex.update(g, pose, 0.0).goal
    ex.goal_reached()
    ex.cfg.complete_confirmations = 1
    # the frontier is still there (glass): the map gets seen_delay s to show the view from the goal, then it ends
    assert ex.update(g, goal + (0.0,), 1.0).kind == WAIT
    assert ex.update(g, goal + (0.0,), 1.0 + ex.cfg.seen_delay).kind == COMPLETE


def test_goal_leaves_cells_blocked_in_move_base_costmap():
    d = room()
    d[10:20, -1] = -1                  # opening in the east wall
    g = grid(d)
    free_goal = detect_frontiers(g, (1.0, 1.5), robot_radius=0.2)[0][0].goal
    # move_base's costmap (finer, other origin) marks the last two columns before the opening as inscribed
    costmap = Grid(np.zeros((60, 80), np.int16), 0.05)
    costmap.data[:, 74:78] = 99
    blocked = blocked_by_costmap(g, costmap, 99)
    assert blocked[:, 37:39].all() and not blocked[:, :37].any()
    fr, _ = detect_frontiers(g, (1.0, 1.5), robot_radius=0.2, goal_blocked=blocked, goal_search=0.3)
    assert len(fr) == 1
    assert not blocked[fr[0].goal_cell]
    assert fr[0].goal[0] < free_goal[0] - 0.15          # moved back out of the inscribed zone
    # nothing within goal_search outside the zone: no goal, the frontier is not offered
    costmap.data[:, 60:78] = 100
    blocked = blocked_by_costmap(g, costmap, 99)
    assert detect_frontiers(g, (1.0, 1.5), robot_radius=0.2, goal_blocked=blocked, goal_search=0.3)[0] == []
    assert not blocked_by_costmap(g, None, 99).any()


def test_explorer_uses_the_costmap_for_goals():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, goal_search=0.3))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    costmap = Grid(np.full((30, 40), 100, np.int16), RES)    # everything lethal: no frontier has a goal
    dec = ex.update(g, pose, 0.0, costmap)
    assert dec.kind in (WAIT, COMPLETE) and ex.goal is None
    costmap.data[:, :] = 0
    assert ex.update(g, pose, 1.0, costmap).kind == GOAL


def test_repeatedly_failing_goal_area_is_given_up_and_exploration_completes():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, max_goal_failures=2, max_random_fallbacks=5,
                                                 complete_confirmations=1))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    assert ex.update(g, pose, 0.0).kind == GOAL
    ex.goal_failed("no progress")
    assert ex.update(g, pose, 1.0).kind == RANDOM
    ex.random_done()                         # the thesis forgets the blacklist after a random drive ...
    assert ex.update(g, pose, 2.0).kind == GOAL
    ex.goal_failed("no progress")            # ... but a second failure of the same area gives it up
    assert ex.given_up.points
    dec = ex.update(g, pose, 3.0)
    assert dec.kind == COMPLETE and "given up" in dec.reason


def test_robot_standing_still_through_goals_gets_an_escape_drive_then_stuck():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, progress_timeout=100.0, stuck_timeout=30.0,
                                                 max_escapes=2, seen_range=0.0))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    assert ex.update(g, pose, 0.0).kind == GOAL
    wiggle = (1.1, 1.55, 1.0)                      # within stuck_radius: still standing
    assert ex.update(g, wiggle, 29.0).kind == GOAL
    dec = ex.update(g, pose, 31.0)
    assert dec.kind == RANDOM and "stayed within" in dec.reason
    assert not ex.blacklist.points                 # the goal is not blamed
    ex.random_done()
    assert ex.update(g, pose, 32.0).kind == GOAL
    moved = (2.0, 1.5, 0.0)                        # moving resets the watchdog
    assert ex.update(g, moved, 50.0).kind == GOAL
    assert ex.update(g, moved, 79.0).kind == GOAL
    assert ex.update(g, moved, 81.0).kind == RANDOM
    assert ex.update(g, moved, 112.0).kind == STUCK   # max_escapes drives without reaching a goal


def test_reaching_a_goal_resets_the_escape_count():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, progress_timeout=100.0, max_escapes=1,
                                                 seen_range=0.0))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    ex.update(g, pose, 0.0)
    assert ex.update(g, pose, 31.0).kind == RANDOM
    ex.random_done()
    ex.update(g, pose, 32.0)
    ex.goal_reached()
    assert ex.escapes == 0
    assert ex.update(g, pose, 63.0).kind == RANDOM


# (the tests above that hold the robot still for many seconds switch seen_range off: a real lidar would have
# mapped the opening in that time, the static test grid does not)


def glass_room():
    """Room whose east wall is a window the lidar sees through: the cells behind it stay unknown."""
    d = room(30, 60)
    d[1:-1, 40:-1] = -1                 # "outside" behind the glass at column 40: never mapped
    return grid(d)


VIEWS = [(2.6, 1.3), (2.6, 1.5), (2.6, 1.7), (2.8, 1.3), (2.8, 1.5), (2.8, 1.7)]   # six poses near the glass


def test_unknown_cells_seen_over_free_cells_from_enough_views_are_seen_through():
    g = glass_room()
    cells = [(15, 40), (5, 40)]
    assert seen_through_cells(g, cells, VIEWS, 50, 3.0, views=6).all()
    assert not seen_through_cells(g, cells, VIEWS[:5], 50, 3.0, views=6).any()     # too few views
    assert not seen_through_cells(g, cells, VIEWS, 50, 1.0, views=6).any()          # beyond seen_range
    assert not seen_through_cells(g, cells, [], 50, 3.0).any()
    d = g.data.copy()
    d[1:-1, 35] = 100                   # a wall between viewpoints and cells: no line of sight
    assert not seen_through_cells(Grid(d, RES), cells, VIEWS, 50, 3.0, views=6).any()
    d = g.data.copy()
    d[1:-1, 33:35] = -1                 # unknown strip on the way: the lidar may not have looked there
    assert not seen_through_cells(Grid(d, RES), cells, VIEWS, 50, 3.0, views=6).any()
    d = g.data.copy()
    d[4:7, 39] = -1                     # a ragged end of the free area right before the cell does not matter
    d[14:17, 39] = -1
    assert seen_through_cells(Grid(d, RES), cells, VIEWS, 50, 3.0, views=6).all()


def test_frontier_behind_glass_is_dropped_once_enough_past_poses_looked_at_it():
    g = glass_room()
    fr, _ = detect_frontiers(g, (1.0, 1.5), robot_radius=0.2)
    assert len(fr) == 1                                      # the window is a frontier at first
    far = [(x - 2.0, y) for x, y in VIEWS]
    fr, _ = detect_frontiers(g, (1.0, 1.5), robot_radius=0.2, viewpoints=far, seen_range=2.0)
    assert len(fr) == 1                                      # too far from where the robot looked
    fr, _ = detect_frontiers(g, (1.0, 1.5), robot_radius=0.2, viewpoints=VIEWS, seen_range=2.0)
    assert fr == []


def test_explorer_counts_only_poses_older_than_seen_delay_and_a_standing_robot_proves_nothing():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=3.0, seen_delay=4.0, seen_views=6,
                                                 complete_confirmations=1))
    g = glass_room()
    for t in range(10):                # standing: one trail pose, the frontier stays
        assert ex.update(g, (2.7, 1.5, 0.0), float(t)).kind == GOAL
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=3.0, seen_delay=4.0, seen_views=6,
                                                 complete_confirmations=1, goal_reached_radius=0.0,
                                                 trail_spacing=0.1, last_look=False))
    for t, (x, y) in enumerate(VIEWS):  # driving about in front of the window
        assert ex.update(g, (x, y, 0.0), float(t)).kind == GOAL
    assert ex.update(g, (2.7, 1.5, 0.0), 7.0).kind == GOAL          # the last poses are younger than 4 s
    assert ex.update(g, (2.7, 1.5, 0.0), 10.0).kind == COMPLETE     # still unknown: glass, not a frontier


def test_goal_within_reached_radius_counts_as_reached():
    d = room(30, 80)
    d[10:20, -1] = -1
    d[-1, 5:15] = -1
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, goal_reached_radius=0.4))
    g = grid(d)
    first = ex.update(g, (1.0, 1.5, 0.0), 0.0).goal
    near = (first[0] - 0.3, first[1], 0.0)
    dec = ex.update(g, near, 1.0)
    assert ex.goals_reached == 1 and [xy for t, xy, _ in ex.pending_visits] == [first]
    assert dec.kind == GOAL and math.hypot(dec.goal[0] - first[0], dec.goal[1] - first[1]) > 1.0
    ex.update(g, near, 1.0 + ex.cfg.seen_delay)
    assert ex.visited.contains(first) and ex.pending_visits == []


def test_hysteresis_follows_a_frontier_whose_goal_moves():
    cfg = SelectionConfig(heading_weight=0.0, gain_weight=0.0, hysteresis_bonus=1.0, same_goal_radius=0.5)
    a, b = F((5.0, 0.0), 5.0), F((0.0, 4.5), 4.5)
    a.centroid, b.centroid = (5.8, 0.0), (0.0, 5.2)
    # a's goal moved 0.8 m since it was chosen (its frontier shrank), its centroid 0.6 m: still the current one
    assert is_current(cfg, a, (5.0, 0.8), (5.8, 0.6))
    assert select_frontier(cfg, [a, b], (0, 0, 0), (5.0, 0.8), current_centroid=(5.8, 0.6)) is a
    assert select_frontier(cfg, [a, b], (0, 0, 0), (5.0, 0.8)) is b          # by the goal alone it would flip
    assert not is_current(cfg, a, None)


def test_costmap_unknown_cells_are_no_goal():
    g = open_room()
    costmap = Grid(np.zeros((30, 40), np.int16), RES)
    costmap.data[:, 30:] = -1
    blocked = blocked_by_costmap(g, costmap, 99)
    assert blocked[:, 30:].all() and not blocked[:, :30].any()


def test_goal_keeps_the_body_off_unknown_cells():
    g = glass_room()                   # unknown from x = 4.0 m (column 40)
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, goal_unknown_clearance=0.2,
                                                 goal_search=0.5))
    goal = ex.update(g, (1.0, 1.5, 0.0), 0.0).goal
    assert goal[0] <= 4.0 - 0.2
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, goal_unknown_clearance=0.0))
    assert ex.update(g, (1.0, 1.5, 0.0), 0.0).goal[0] == pytest.approx(3.95)
    # specks of unknown between lidar beams inside the known area do not push goals away
    d = g.data.copy()
    d[2:28:3, 5:38:3] = -1
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, goal_unknown_clearance=0.2,
                                                 goal_search=0.5, min_frontier_size=0.3))
    dec = ex.update(Grid(d, RES), (1.0, 1.5, 0.0), 0.0)
    assert dec.kind == GOAL and 3.5 <= dec.goal[0] <= 3.8


def test_goal_of_a_frontier_in_a_narrow_gap_lies_outside_the_gap():
    d = room()
    d[13:18, -1] = -1                  # 0.5 m gap in the east wall: the robot (0.2 m) fits, barely
    occupied = np.argwhere(d == 100)
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, goal_clearance=0.35,
                                                 goal_unknown_clearance=0.0, goal_search=0.8))
    dec = ex.update(grid(d), (1.0, 1.5, 0.0), 0.0)
    assert dec.kind == GOAL
    r, c = grid(d).to_cell(*dec.goal)
    assert np.hypot(occupied[:, 0] - r, occupied[:, 1] - c).min() * RES >= 0.35 - 1e-9
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, goal_clearance=0.0,
                                                 goal_unknown_clearance=0.0))
    assert ex.update(grid(d), (1.0, 1.5, 0.0), 0.0).goal[0] == pytest.approx(3.85)   # in the gap's mouth


def test_a_goal_chosen_within_reach_is_left_to_move_base():
    # standing start: SLAM's map is a small disc, the first goal lies next to the robot
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, goal_reached_radius=0.4))
    g = open_room()
    pose = (3.3, 1.5, 0.0)
    goal = ex.update(g, pose, 0.0).goal
    assert math.hypot(goal[0] - pose[0], goal[1] - pose[1]) < 0.8
    assert ex.update(g, pose, 1.0).goal == goal and ex.goals_reached == 0


def test_small_first_map_without_clear_goal_cells_still_gets_goals():
    # the first map of a standing robot: a 1.2 m known square in unknown space; no cell is 0.6 m from the unknown
    d = np.full((40, 40), -1, dtype=np.int16)
    d[14:26, 14:26] = 0
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, goal_unknown_clearance=0.6,
                                                 goal_search=1.0, complete_confirmations=1))
    dec = ex.update(grid(d), (2.0, 2.0, 0.0), 0.0)
    assert dec.kind == GOAL                    # not COMPLETE: the looser goal rule places one



def no_return_wedge_map():
    """IANA SLAM's map of the plain test_room 12 s into a run of e74774f, robot at pose: known within the lidar's
    6 m except a 30 deg wedge from the robot to the far east wall, 7 m away. SLAM drops no-return beams, so
    the cells along those beams stay unknown right up to the robot."""
    d = np.load(os.path.join(os.path.dirname(__file__), "data", "test_room_no_return_wedge.npz"))
    return Grid(d["data"].astype(np.int16), float(d["resolution"]), *map(float, d["origin"])), tuple(d["pose"])


def test_goal_of_a_no_return_wedge_lies_beside_its_middle_not_at_its_tip():
    g, (x, y) = no_return_wedge_map()
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.25, complete_confirmations=1))
    dec = ex.update(g, (x, y, 0.0), 20.0)
    assert dec.kind == GOAL and len(dec.frontiers) == 1
    # e74774f put it at the tip, 0.4 m away: reached at once, nothing new seen, the only frontier "visited"
    assert math.hypot(dec.goal[0] - x, dec.goal[1] - y) > 1.5
    r, c = g.to_cell(*dec.goal)
    assert g.data[r, c] == 0 and ex.frontiers[0].path_distance > 1.5


def after_probes(ex, g, pose, t, dec):
    """The decision after the probes of visited frontiers (each reached at once, look-around, same map again)."""
    while dec.kind == GOAL and dec.reason.startswith("probe"):
        ex.goal_reached()
        t += 1.0
        assert ex.update(g, pose, t).kind == RANDOM              # drives off from the doorway
        ex.random_done()
        t += 1.0
        dec = ex.update(g, pose, t)
    return dec


def test_a_reached_goal_counts_as_visited_only_once_the_map_can_show_the_view_from_it():
    g, (x, y) = no_return_wedge_map()
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.25, complete_confirmations=1))
    ex.update(g, (x, y, 0.0), 20.0)
    ex.goal_reached()                           # move_base: reached; SLAM's next map is up to 2 s away
    for t in (21.0, 22.0, 23.0):
        assert ex.update(g, (x, y, 0.0), t).kind == WAIT
    # the map never changed: the frontier stays like one behind glass and is visited; after one probe of the
    # doorway (the wedge is no window: the room's walls surround it) the map counts as closed
    dec = ex.update(g, (x, y, 0.0), 20.0 + ex.cfg.seen_delay)
    assert dec.kind == GOAL and dec.reason.startswith("probe") and ex.visited.points
    assert after_probes(ex, g, (x, y, 0.0), 30.0, dec).kind == COMPLETE and ex.probes == 1


def standing_start_map(known_half=6):
    """The first map of a standing robot (SLAM adds no scans until it moves or turns): a small known square."""
    d = np.full((40, 40), -1, dtype=np.int16)
    d[20 - known_half:20 + known_half, 20 - known_half:20 + known_half] = 0
    return grid(d)


def test_a_goal_beside_the_robot_reached_without_the_map_growing_is_not_visited_but_looked_around_from():
    # lab_ipa, c6d306e: the first goal 0.13 m from the start was reported reached by move_base at once, the map
    # did not grow, the frontier became visited and exploration ended "complete" at 8.4 % after 11 s
    g, pose = standing_start_map(), (2.0, 2.0, 0.0)
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, complete_confirmations=1))
    dec = ex.update(g, pose, 0.0)
    assert dec.kind == GOAL and math.hypot(dec.goal[0] - 2.0, dec.goal[1] - 2.0) <= 2 * ex.cfg.goal_reached_radius
    ex.goal_reached()
    assert ex.update(g, pose, 1.0).kind == WAIT
    dec = ex.update(g, pose, 1.0 + ex.cfg.seen_delay)
    assert dec.kind == RANDOM and dec.duration == ex.cfg.look_around_duration
    assert not ex.visited.points
    ex.random_done()
    # the same map again (the drive showed nothing): the frontier is still a goal, and a second idle reach at the
    # same place counts as visited, so a closed nook cannot keep the robot looking around for ever
    dec = ex.update(g, pose, 10.0)
    assert dec.kind == GOAL
    ex.goal_reached()
    dec = after_probes(ex, g, pose, 20.0, ex.update(g, pose, 10.0 + ex.cfg.seen_delay))
    assert dec.kind == COMPLETE and len(ex.visited.points) == 1


def test_a_goal_beside_the_robot_whose_reach_grew_the_map_is_visited_as_usual():
    small, bigger, pose = standing_start_map(6), standing_start_map(12), (2.0, 2.0, 0.0)
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, complete_confirmations=1))
    goal = ex.update(small, pose, 0.0).goal
    ex.goal_reached()
    # the robot turned at the goal: SLAM added scans, the known square grew from 1.44 to 5.76 m^2
    dec = ex.update(bigger, pose, ex.cfg.seen_delay)
    assert dec.kind != RANDOM and ex.visited.contains(goal) and not ex.looked_around.points


def test_a_far_goal_reached_without_the_map_growing_is_visited_at_once():
    # glass: a frontier the robot drove to and that stays is visited (Yamauchi); no look-around for it
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, complete_confirmations=1))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    goal = ex.update(g, pose, 0.0).goal
    assert math.hypot(goal[0] - 1.0, goal[1] - 1.5) > 2 * ex.cfg.goal_reached_radius
    ex.goal_reached()
    assert ex.update(g, goal + (0.0,), ex.cfg.seen_delay).kind == COMPLETE


def glass_room_seen_from_views():
    """(grid, explorer): glass_room() after the explorer saw it from VIEWS (1 s apart, seen-through rule on)."""
    g = glass_room()
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=3.0, seen_delay=4.0, seen_views=6,
                                                 complete_confirmations=1, goal_reached_radius=0.0,
                                                 trail_spacing=0.1))
    for t, (x, y) in enumerate(VIEWS):
        ex.update(g, (x, y, 0.0), float(t))
    return g, ex


def test_a_frontier_hidden_as_seen_through_gets_one_visit_before_the_map_counts_as_closed():
    # houseexpo_4fe5: a door into a room deeper than the lidar's range looks like glass (no return); the
    # seen-through rule cut its frontier below min_frontier_size and exploration ended "complete" at 57 %
    g, ex = glass_room_seen_from_views()
    dec = ex.update(g, (2.7, 1.5, 0.0), 10.0)
    assert dec.kind == GOAL and len(dec.frontiers) == 1 and "last look" in dec.reason   # the "glass"
    assert dec.goal[0] > 3.3                                        # at the window, beside column 40 (x 4.0)
    ex.goal_reached()
    at_goal = dec.goal + (0.0,)
    assert ex.update(g, at_goal, 11.0).kind == WAIT                 # the map gets seen_delay s to show the view
    # it stayed unknown: visited; this "glass" is inside the walls (no window): one probe, then the map is closed
    dec = after_probes(ex, g, at_goal, 20.0, ex.update(g, at_goal, 11.0 + ex.cfg.seen_delay))
    assert dec.kind == COMPLETE and ex.probes == 1


def test_the_last_look_through_a_door_opens_the_room_behind_it():
    g, ex = glass_room_seen_from_views()
    goal = ex.update(g, (2.7, 1.5, 0.0), 10.0).goal
    ex.goal_reached()
    # from the goal the lidar reached the room's walls: a bigger room, a new frontier further east
    d = room(30, 90)
    d[1:-1, 70:-1] = -1
    dec = ex.update(grid(d), goal + (0.0,), 11.0 + ex.cfg.seen_delay)
    assert dec.kind == GOAL and dec.goal[0] > 6.0


def deep_room_behind_a_door():
    """A room, and west of its west wall a room deeper than the lidar's range behind a 1.8 m door: the beams through
    the door gave no return, so the cells behind the door line are unknown (houseexpo_4fe5's west door)."""
    d = np.full((60, 120), -1, dtype=np.int16)
    d[10:50, 60:110] = 0
    d[10, 60:110] = d[49, 60:110] = d[10:50, 109] = 100
    d[10:50, 60] = 100
    d[26:44, 60] = 0                    # the door (18 cells), unknown beyond
    d[11:14, 20:60] = 100               # a wall of the deep room the lidar reached through the door (the wedge)
    return grid(d)


def test_a_visited_door_frontier_that_is_no_window_gets_a_probe_to_the_doorway_then_a_drive_off():
    g = deep_room_behind_a_door()
    pose = (8.0, 3.5, 0.0)
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, complete_confirmations=1))
    dec = ex.update(g, pose, 0.0)
    assert dec.kind == GOAL and len(dec.frontiers) == 1 and not dec.frontiers[0].window
    goal = dec.goal
    assert goal[0] > 6.2                                            # goal_unknown_clearance: 0.3 m before the door
    ex.goal_reached()
    at_goal = goal + (3.1,)
    dec = ex.update(g, at_goal, ex.cfg.seen_delay)                   # visited, nothing else: a probe
    assert dec.kind == GOAL and dec.reason.startswith("probe") and ex.visited.contains(goal)
    probe = dec.goal
    assert probe[0] < goal[0] - 0.15 and probe[0] < 6.1              # in the doorway: the cell next to the frontier
    assert ex.update(g, (probe[0] + 0.3, probe[1], 3.1), 5.0).goal == probe   # 0.3 m off is not reached
    dec = ex.update(g, (probe[0] + 0.1, probe[1], 3.1), 6.0)          # reached within probe_reached_radius
    assert dec.kind == RANDOM and dec.duration == ex.cfg.look_around_duration
    ex.random_done()
    # the drive off showed nothing: no second probe of the same door
    assert ex.update(g, at_goal, 20.0).kind == COMPLETE and ex.probes == 1


def test_a_window_frontier_is_not_probed():
    # open_room's opening is in its outer wall: the building's edge, glass; visited, no probe, complete
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, complete_confirmations=1))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    goal = ex.update(g, pose, 0.0).goal
    ex.goal_reached()
    assert ex.update(g, goal + (0.0,), ex.cfg.seen_delay).kind == COMPLETE and ex.probes == 0
