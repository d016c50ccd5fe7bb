#!/usr/bin/env python3
"""Sends iana/navigation/explore and follows coverage of the ground-truth free area over simulated time.

As a rostest (default) it asserts coverage >= ~min_coverage at the end. With ~benchmark true it only
prints the curve: 'CURVE t_s coverage_pct distance_m' lines and a 'RESULT' line.
"""
import sys
import threading
import unittest

import actionlib
import rospy
import rostest
from nav_msgs.msg import OccupancyGrid

import iana_msgs.msg as msg
from iana_driver.coverage import coverage
from iana_driver.grid import Grid


def to_grid(m):
    i = m.info
    return Grid.from_flat(m.data, i.width, i.height, i.resolution, i.origin.position.x, i.origin.position.y)


class Run:
    def __init__(self):
        self.truth = None
        self.map = None
        self.lock = threading.Lock()
        rospy.Subscriber("sim/ground_truth/map", OccupancyGrid, self.on_truth, queue_size=1)
        rospy.Subscriber("map", OccupancyGrid, self.on_map, queue_size=1, buff_size=2 ** 24)

    def on_truth(self, m):
        with self.lock:
            self.truth = to_grid(m)

    def on_map(self, m):
        with self.lock:
            self.map = to_grid(m)

    def coverage(self):
        with self.lock:
            truth, explored = self.truth, self.map
        if truth is None or explored is None:
            return 0.0
        return coverage(truth, explored, (0.0, 0.0))     # the simulator's map origin is the start pose

    def explore(self, strategy, allowance, sample_period, target=None):
        client = actionlib.SimpleActionClient("iana/navigation/explore", msg.ExploreAction)
        if not client.wait_for_server(rospy.Duration(120.0)):
            raise RuntimeError("iana/navigation/explore not available")
        while self.truth is None and not rospy.is_shutdown():
            rospy.sleep(0.5)
        distance = [0.0]
        client.send_goal(msg.ExploreGoal(time_allowance=rospy.Duration(allowance), strategy=strategy),
                         feedback_cb=lambda fb: distance.__setitem__(0, fb.distance_traveled))
        start = rospy.Time.now()
        curve = []
        while not rospy.is_shutdown():
            t = (rospy.Time.now() - start).to_sec()
            c = self.coverage()
            curve.append((t, c, distance[0]))
            print("CURVE %.1f %.1f %.1f" % (t, 100 * c, distance[0]))
            sys.stdout.flush()
            if client.wait_for_result(rospy.Duration(sample_period)):
                break
            if target is not None and c >= target:
                break
        t = (rospy.Time.now() - start).to_sec()
        rospy.sleep(2.5)          # SLAM publishes the map every 2 s: take the final one
        c = self.coverage()
        curve.append((t, c, distance[0]))
        state, res = client.get_state(), client.get_result()
        if state not in (actionlib.GoalStatus.SUCCEEDED, actionlib.GoalStatus.ABORTED):
            client.cancel_goal()
            client.wait_for_result(rospy.Duration(10.0))
        print("RESULT strategy=%s state=%d code=%s text=%r t=%.1f coverage=%.1f distance=%.1f" % (
            strategy, state, res.error_code if res else None, client.get_goal_status_text(), t, 100 * c,
            distance[0]))
        sys.stdout.flush()
        return curve, state, res


class ExploreTestRoom(unittest.TestCase):
    def test_frontier_exploration_covers_the_room(self):
        run = Run()
        min_cov = rospy.get_param("~min_coverage", 0.9)
        curve, state, res = run.explore(rospy.get_param("~strategy", "frontier"),
                                        rospy.get_param("~time_allowance", 600.0), 5.0, target=None)
        final = curve[-1][1]
        self.assertGreaterEqual(final, min_cov, "coverage %.1f %% (curve %s)" % (100 * final, curve[-10:]))
        # The explorer must end by itself, with a defined result: complete, or STUCK when a last frontier stays
        # unreachable (seen once: 97.5 % with one frontier behind the cabinet after 3 random fallbacks).
        self.assertIsNotNone(res, "explore gave no result (state %d)" % state)
        self.assertIn(res.error_code, (msg.ExploreResult.NO_FRONTIERS_LEFT, msg.ExploreResult.STUCK),
                      "explore ended %d: %s" % (state, res))


def main():
    rospy.init_node("explore_coverage")
    if rospy.get_param("~benchmark", False):
        Run().explore(rospy.get_param("~strategy", "frontier"), rospy.get_param("~time_allowance", 600.0),
                      rospy.get_param("~sample_period", 5.0))
        return
    rostest.rosrun("iana_navigation", "explore_test_room", ExploreTestRoom)


if __name__ == "__main__":
    main()
