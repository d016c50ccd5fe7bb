#!/usr/bin/env python3
"""Action-level rostest of iana_navigation against fake drivers (fake_drivers.py): results tell success
from failure, go_to preempts explore, cancel, GoToResult.final_pose, and never two drivers at once."""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped

import iana_msgs.msg as msg

# where the test's static TF puts base_footprint in map (navigation_actions.test)
ROBOT_XY = (0.7, 0.2)


def target(x, y, frame="map"):
    p = PoseStamped()
    p.header.frame_id = frame
    p.pose.position.x, p.pose.position.y = x, y
    p.pose.orientation.w = 1.0
    return p


class NavigationActions(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.explore = actionlib.SimpleActionClient("iana/navigation/explore", msg.ExploreAction)
        cls.random = actionlib.SimpleActionClient("iana/navigation/explore_random", msg.ExploreRandomAction)
        cls.go_to = actionlib.SimpleActionClient("iana/navigation/go_to", msg.GoToAction)
        for c in (cls.explore, cls.random, cls.go_to):
            assert c.wait_for_server(rospy.Duration(60.0)), "navigation action server missing"
        # The first test must not race the fakes' start-up on a loaded machine (CI failed test_explore_cancel
        # once): wait until the fake drivers serve, and give iana_navigation's own clients time to connect.
        from move_base_msgs.msg import MoveBaseAction
        for name, action in (("move_base", MoveBaseAction), ("iana/driver/explore_frontier", msg.ExploreAction),
                             ("iana/driver/explore_random", msg.ExploreRandomAction)):
            assert actionlib.SimpleActionClient(name, action).wait_for_server(rospy.Duration(60.0)), \
                "fake driver %s missing" % name
        end = rospy.Time.now() + rospy.Duration(60.0)
        while not rospy.has_param("fake_drivers/history") and rospy.Time.now() < end:
            rospy.sleep(0.1)

    def tearDown(self):
        self.assertEqual(rospy.get_param("fake_drivers/max_active"), 1, "two drivers were active at once")

    def wait_started(self, name, before):
        """Until the fake driver `name` has started a goal after `before` goals in its history."""
        end = rospy.Time.now() + rospy.Duration(30.0)
        while rospy.Time.now() < end:
            history = rospy.get_param("fake_drivers/history")
            if len(history) > before and history[-1] == name:
                return
            rospy.sleep(0.05)
        self.fail("%s never started (history %s)" % (name, rospy.get_param("fake_drivers/history")))

    def test_go_to_success_reports_the_final_pose(self):
        self.go_to.send_goal(msg.GoToGoal(target_pose=target(1.0, 2.0)))
        self.assertTrue(self.go_to.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.go_to.get_state(), GoalStatus.SUCCEEDED)
        r = self.go_to.get_result()
        self.assertEqual(r.error_code, msg.GoToResult.NONE)
        self.assertEqual(r.final_pose.header.frame_id, "map")
        self.assertAlmostEqual(r.final_pose.pose.position.x, ROBOT_XY[0], places=3)
        self.assertAlmostEqual(r.final_pose.pose.position.y, ROBOT_XY[1], places=3)

    def test_go_to_unreachable_is_a_failure(self):
        self.go_to.send_goal(msg.GoToGoal(target_pose=target(-1.0, 0.0)))
        self.assertTrue(self.go_to.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.go_to.get_state(), GoalStatus.ABORTED)
        r = self.go_to.get_result()
        self.assertEqual(r.error_code, msg.GoToResult.NO_PATH)
        self.assertIn("no collision-free path", r.error_message)
        self.assertEqual(r.final_pose.header.frame_id, "map")

    def test_go_to_invalid_goal_never_reaches_move_base(self):
        before = len(rospy.get_param("fake_drivers/history"))
        self.go_to.send_goal(msg.GoToGoal(target_pose=target(float("nan"), 0.0)))
        self.assertTrue(self.go_to.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.go_to.get_state(), GoalStatus.ABORTED)
        self.assertEqual(self.go_to.get_result().error_code, msg.GoToResult.INVALID_GOAL)
        self.assertEqual(len(rospy.get_param("fake_drivers/history")), before)

    def test_explore_completes_with_its_result(self):
        self.explore.send_goal(msg.ExploreGoal(time_allowance=rospy.Duration(1.0), strategy="frontier"))
        self.assertTrue(self.explore.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.explore.get_state(), GoalStatus.SUCCEEDED)
        self.assertEqual(self.explore.get_result().error_code, msg.ExploreResult.NO_FRONTIERS_LEFT)

    def test_explore_cancel(self):
        before = len(rospy.get_param("fake_drivers/history"))
        self.explore.send_goal(msg.ExploreGoal(strategy="frontier"))
        self.wait_started("frontier", before)
        self.explore.cancel_goal()
        self.assertTrue(self.explore.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.explore.get_state(), GoalStatus.PREEMPTED)
        self.assertEqual(self.explore.get_result().error_code, msg.ExploreResult.PREEMPTED)

    def test_go_to_preempts_explore(self):
        before = len(rospy.get_param("fake_drivers/history"))
        self.explore.send_goal(msg.ExploreGoal(strategy="frontier"))
        self.wait_started("frontier", before)
        self.go_to.send_goal(msg.GoToGoal(target_pose=target(1.0, 1.0)))
        self.assertTrue(self.explore.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.explore.get_state(), GoalStatus.PREEMPTED)
        r = self.explore.get_result()
        self.assertEqual(r.error_code, msg.ExploreResult.PREEMPTED)
        self.assertIn("another navigation goal", r.error_message)
        self.assertTrue(self.go_to.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.go_to.get_state(), GoalStatus.SUCCEEDED)
        history = rospy.get_param("fake_drivers/history")[before:]
        self.assertEqual(history, ["frontier", "move_base"])

    def test_random_exploration_preempted_by_frontier_exploration(self):
        before = len(rospy.get_param("fake_drivers/history"))
        self.random.send_goal(msg.ExploreRandomGoal())
        self.wait_started("random", before)
        self.explore.send_goal(msg.ExploreGoal(time_allowance=rospy.Duration(1.0)))
        self.assertTrue(self.random.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.random.get_state(), GoalStatus.PREEMPTED)
        self.assertEqual(self.random.get_result().error_code, msg.ExploreRandomResult.PREEMPTED)
        self.assertTrue(self.explore.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.explore.get_state(), GoalStatus.SUCCEEDED)
        self.assertEqual(rospy.get_param("fake_drivers/history")[before:], ["random", "frontier"])

    def test_explore_with_random_strategy_times_out_as_success(self):
        self.explore.send_goal(msg.ExploreGoal(time_allowance=rospy.Duration(1.0), strategy="random"))
        self.assertTrue(self.explore.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.explore.get_state(), GoalStatus.SUCCEEDED)
        r = self.explore.get_result()
        self.assertEqual(r.error_code, msg.ExploreResult.TIMEOUT)
        self.assertTrue(math.isclose(r.distance_traveled, 1.0))


if __name__ == "__main__":
    rospy.init_node("navigation_actions_test")
    rostest.rosrun("iana_navigation", "navigation_actions", NavigationActions)
