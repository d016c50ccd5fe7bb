"""Window frontiers (looking out of the building) against door frontiers (into a room not yet entered)."""
import numpy as np

from iana_driver.frontier_explorer import FrontierExplorer, FrontierExplorerConfig
from iana_driver.frontiers import detect_frontiers, mark_window_frontiers
from iana_driver.grid import Grid
from iana_driver.selection import SelectionConfig, frontier_cost, select_frontier

RES = 0.1


def office():
    """A 9 x 7 m building (0.1 m cells) inside unknown surroundings: free corridor along the south facade
    (rows 6-15), whose glass (cols 60-79 of the outer wall) gave no return; north of the corridor a wall
    with a 1 m door (cols 20-29) into a 4 m deep room whose inside is unknown (its walls were seen)."""
    d = np.full((85, 100), -1, dtype=np.int16)
    d[5, 5:95] = 100                       # south facade
    d[5, 60:80] = -1                       # ... glass: unknown, the outside behind it too
    d[75, 5:95] = 100                      # north facade
    d[5:76, 5] = d[5:76, 94] = 100         # east and west walls
    d[6:16, 6:94] = 0                      # corridor
    d[16, 6:94] = 100                      # corridor's north wall
    d[16, 20:30] = 0                       # the door; the room behind (rows 17-74) stays unknown
    d[17:75, 50] = 100                     # the room's east wall (seen from elsewhere)
    return Grid(d, RES)


def frontiers_of(g, robot=(4.0, 1.0)):
    fr, _ = detect_frontiers(g, robot, robot_radius=0.2, min_size=0.3)
    return mark_window_frontiers(g, fr, 50, margin=1.2, radius=1.5, room_area=3.0)


def test_the_glass_is_a_window_and_the_door_is_not():
    fr = frontiers_of(office())
    assert len(fr) == 2
    window = [f for f in fr if f.centroid[1] < 1.0]
    door = [f for f in fr if f.centroid[1] > 1.5]
    assert len(window) == 1 and len(door) == 1
    assert window[0].window
    assert not door[0].window          # within 1.2 m of nothing: the envelope's edges are the facades


def test_a_door_next_to_the_facade_is_no_window_when_a_room_lies_behind_it():
    d = office().data.copy()
    d[14:17, 6:94] = -1                # the corridor ends at row 13, its door 1.05 m from the facade's edge
    d[14, 6:94] = 100
    d[14, 20:30] = 0                   # door into the unknown north of row 14
    fr = frontiers_of(Grid(d, RES))
    door = [f for f in fr if f.centroid[1] > 1.2]
    assert len(door) == 1
    assert door[0].centroid[1] - 0.5 < 1.2     # near enough to the facade to be looked at
    assert not door[0].window


def test_a_small_pocket_at_the_facade_is_a_window():
    d = office().data.copy()
    d[16, 20:30] = 100                 # close the door: only the glass and a pocket behind a desk are left
    d[6:9, 30:40] = 100                # desk 0.3 m from the facade
    d[6:9, 31:39] = -1                 # its inside, unseen
    fr = frontiers_of(Grid(d, RES))
    assert fr and all(f.window for f in fr)


def test_no_occupied_cell_marks_nothing():
    g = Grid(np.full((20, 20), -1, dtype=np.int16), RES)
    g.data[5:15, 5:15] = 0
    fr, _ = detect_frontiers(g, (1.0, 1.0), robot_radius=0.2, min_size=0.3)
    assert fr and not any(f.window for f in mark_window_frontiers(g, fr, 50, 1.2, 1.5, 3.0))


def test_window_penalty_lets_a_farther_door_win():
    pose = (7.0, 1.0, 0.0)             # beside the glass, farther from the door
    fr = frontiers_of(office(), pose[:2])
    window = next(f for f in fr if f.window)
    door = next(f for f in fr if not f.window)
    assert window.path_distance < door.path_distance
    cfg = SelectionConfig()
    assert frontier_cost(cfg, window, pose) - frontier_cost(SelectionConfig(window_penalty=0.0), window, pose) \
        == cfg.window_penalty
    assert select_frontier(cfg, fr, pose) is door
    assert select_frontier(SelectionConfig(window_penalty=0.0), fr, pose) is window


def test_explorer_goes_to_the_door_before_the_window():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, goal_clearance=0.3, seen_range=0.0))
    d = ex.update(office(), (7.0, 1.0, 0.0), 0.0)
    assert d.kind == "goal"
    assert d.goal[1] > 1.0             # the door's goal, north of the corridor's middle
    off = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, goal_clearance=0.3, seen_range=0.0,
                                                  selection=SelectionConfig(window_penalty=0.0)))
    assert off.update(office(), (7.0, 1.0, 0.0), 0.0).goal[1] < 1.0


GLASS_Y = 0.6      # the south facade's row 5 ends at y 0.6: the glass line the lidar never sees


def window_goal(**cfg):
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, goal_clearance=0.3, seen_range=0.0, **cfg))
    d = office().data.copy()
    d[16, 20:30] = 100                 # no door: the window is the only frontier
    d[17:75, 6:94] = 0                 # the rooms behind the wall were seen (their unknown would block the corridor)
    dec = ex.update(Grid(d, RES), (7.0, 1.0, 0.0), 0.0)
    assert dec.kind == "goal" and len(dec.frontiers) == 1 and dec.frontiers[0].window
    return dec.goal


def test_a_window_goal_keeps_window_unknown_clearance_from_the_glass():
    # imvs_office session 6: window goals 0.3 m from the unknown were 0.3 m from the unseen south glass, and the
    # robot touched it after 6 of them
    assert window_goal()[1] - GLASS_Y >= 0.6
    assert window_goal(window_unknown_clearance=0.3)[1] - GLASS_Y < 0.6    # the old rule: nearer


def test_a_door_goal_keeps_the_ordinary_unknown_clearance():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, goal_clearance=0.3, seen_range=0.0))
    dec = ex.update(office(), (7.0, 1.0, 0.0), 0.0)
    door = [f for f in dec.frontiers if not f.window]
    assert len(door) == 1 and 1.7 - door[0].goal[1] < 0.6     # the unknown begins at the door line (y 1.7)


def test_a_window_frontier_without_a_goal_that_far_from_the_glass_is_dropped():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, goal_clearance=0.3, seen_range=0.0,
                                                 complete_confirmations=1))
    d = office().data.copy()
    d[16, 20:30] = 100
    d[11:17, 6:94] = -1                # the corridor is only 0.5 m deep now: no cell 0.6 m from the glass
    d[11, 6:94] = 100
    dec = ex.update(Grid(d, RES), (7.0, 0.8, 0.0), 0.0)
    assert not [f for f in dec.frontiers if f.window]
    assert dec.kind == "complete"



class _F:
    def __init__(self, goal, dist, size=1.0):
        self.goal, self.path_distance, self.size = goal, dist, size


def test_start_weight_finishes_the_area_near_the_start_first():
    # robot 4 m east of the start in a corridor: a room door 4.5 m back at the start, the corridor's end 4 m ahead
    near_start, ahead = _F((0.0, -1.0), 4.5), _F((8.0, 0.0), 4.0)
    pose = (4.0, 0.0, 0.0)
    plain = SelectionConfig(heading_weight=0.0, start_weight=0.0)
    assert select_frontier(plain, [near_start, ahead], pose) is ahead
    cfg = SelectionConfig(heading_weight=0.0, start_weight=0.5)
    assert select_frontier(cfg, [near_start, ahead], pose, start=(0.0, 0.0)) is near_start
    assert frontier_cost(cfg, ahead, pose, (0.0, 0.0)) - frontier_cost(cfg, ahead, pose) == 0.5 * 8.0
    # farther along, what lies ahead wins again: only near-ties change
    assert select_frontier(cfg, [_F((0.0, -1.0), 12.0), _F((16.0, 0.0), 2.0)], (14.0, 0.0, 0.0),
                           start=(0.0, 0.0)).goal == (16.0, 0.0)


def test_the_explorer_measures_from_its_first_pose():
    ex = FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0))
    ex.update(office(), (7.0, 1.0, 0.0), 0.0)
    ex.update(office(), (6.0, 1.0, 0.0), 1.0)
    assert ex.start == (7.0, 1.0)



def test_a_window_goal_along_the_glass_costs_more_than_one_reached_from_the_room():
    import pytest
    from iana_driver.frontiers import mark_glass_approaches
    from iana_driver.selection import SelectionConfig, select_frontier
    d = np.zeros((80, 160), dtype=np.int16)       # 8 m x 4 m at 0.05 m
    d[-1, :] = d[:, 0] = d[:, -1] = 100
    d[:10, :] = -1                                # 0.5 m unknown band along the south: the glass
    g = Grid(d, 0.05)

    class W:
        def __init__(self, goal):
            self.goal, self.window, self.path_distance, self.size, self.glass_approach = goal, True, 0.0, 1.0, 0.0
    robot = (1.0, 1.0)                            # at a window goal, 0.5 m from the band
    along, across = W((5.0, 1.0)), W((4.0, 1.0))
    across_robot = (4.0, 3.5)
    mark_glass_approaches(g, [along], robot, 0.9)
    mark_glass_approaches(g, [across], across_robot, 0.9)
    assert along.glass_approach == pytest.approx(4.0, abs=0.15)   # the whole 4 m line runs 0.5 m from the band
    assert across.glass_approach < 0.5                            # only its end, from the room
    plain = W((5.0, 1.0))
    mark_glass_approaches(g, [plain], robot, 0.0)
    assert plain.glass_approach == 0.0                            # clearance 0: off
    along.path_distance, far = 4.0, W((3.0, 3.0))
    far.path_distance, far.glass_approach = 6.0, 0.0
    cfg = SelectionConfig(heading_weight=0.0, gain_weight=0.0, window_approach_penalty=3.0)
    assert select_frontier(cfg, [along, far], (1.0, 1.0, 0.0)) is far
    assert select_frontier(SelectionConfig(heading_weight=0.0, gain_weight=0.0), [along, far], (1.0, 1.0, 0.0)) is along
