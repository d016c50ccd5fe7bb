import math
import random

import numpy as np
import pytest

from iana_driver.coverage import coverage
from iana_driver.frontier_explorer import COMPLETE, GOAL, RANDOM, STUCK, WAIT, FrontierExplorer, FrontierExplorerConfig
from iana_driver.frontiers import blocked_by_costmap, detect_frontiers
from iana_driver.grid import Grid, standable_mask
from iana_driver.selection import Blacklist, SelectionConfig, heading_change, select_frontier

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
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, max_random_fallbacks=2, max_goal_failures=5))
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
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, progress_timeout=10.0))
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
    assert ex.update(open_room(), (50.0, 50.0, 0.0), 0.0).kind == RANDOM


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
    dec = ex.update(g, goal + (0.0,), 1.0)     # the frontier is still there (glass)
    assert dec.kind == COMPLETE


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
                                                 max_escapes=2))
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
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, progress_timeout=100.0, max_escapes=1))
    g, pose = open_room(), (1.0, 1.5, 0.0)
    ex.update(g, pose, 0.0)
    assert ex.update(g, pose, 31.0).kind == RANDOM
    ex.random_done()
    ex.update(g, pose, 32.0)
    ex.goal_reached()
    assert ex.escapes == 0
    assert ex.update(g, pose, 63.0).kind == RANDOM
