"""A bumper pressed while move_base drives to a frontier goal: the goal fails and the robot backs off."""
import numpy as np

from iana_driver.frontier_explorer import COMPLETE, GOAL, RANDOM, FrontierExplorer, FrontierExplorerConfig
from iana_driver.grid import Grid

RES = 0.1


def two_openings():
    d = np.zeros((30, 60), dtype=np.int16)
    d[0, :] = d[-1, :] = d[:, 0] = d[:, -1] = 100
    d[10:20, -1] = -1                  # east opening (2.7 m from the robot)
    d[10:20, 0] = -1                   # west opening (farther)
    return Grid(d, RES)


def explorer(**kw):
    return FrontierExplorer(FrontierExplorerConfig(robot_radius=0.2, seen_range=0.0, bump_escape_duration=4.0,
                                                   complete_confirmations=1, **kw))


def test_a_bump_fails_the_goal_and_backs_off_briefly_keeping_the_blacklist():
    ex = explorer()
    g, pose = two_openings(), (3.3, 1.5, 0.0)
    first = ex.update(g, pose, 0.0)
    assert first.kind == GOAL and first.goal[0] > 3.3         # the nearer, eastern opening
    ex.bumped()
    assert ex.goal is None and ex.bumps == 1 and ex.goals_failed == 1
    back_off = ex.update(g, pose, 1.0)
    assert back_off.kind == RANDOM and back_off.duration == 4.0 and "bumper" in back_off.reason
    ex.random_done()
    assert ex.blacklist.contains(first.goal)                  # not forgotten like after a long random drive
    nxt = ex.update(g, pose, 6.0)
    assert nxt.kind == GOAL and nxt.goal[0] < 3.3            # the other opening


def test_a_second_bump_in_the_same_area_gives_it_up():
    ex = explorer(max_goal_failures=2)
    d = two_openings().data.copy()
    d[10:20, 0] = 100                                        # only the east opening
    g, pose = Grid(d, RES), (3.3, 1.5, 0.0)
    assert ex.update(g, pose, 0.0).kind == GOAL
    ex.bumped()
    assert ex.update(g, pose, 1.0).kind == RANDOM
    ex.random_done()
    # the only frontier is blacklisted: a normal random fallback, which forgets the blacklist afterwards
    fallback = ex.update(g, pose, 6.0)
    assert fallback.kind == RANDOM and fallback.duration is None
    ex.random_done()
    assert ex.update(g, pose, 7.0).kind == GOAL
    ex.bumped()
    assert ex.given_up.points
    assert ex.update(g, pose, 8.0).kind == RANDOM             # the back-off first
    ex.random_done()
    assert ex.update(g, pose, 9.0).kind == COMPLETE


def test_other_random_drives_still_forget_the_blacklist():
    ex = explorer(max_goal_failures=5)
    d = two_openings().data.copy()
    d[10:20, 0] = 100
    g, pose = Grid(d, RES), (3.3, 1.5, 0.0)
    ex.update(g, pose, 0.0)
    ex.goal_failed("aborted")
    assert ex.update(g, pose, 1.0).kind == RANDOM
    ex.random_done()
    assert not ex.blacklist.points
