#!/usr/bin/env python3
"""Thesis §5.4 in the simulator: three goals in sequence in the test room with obstacles, then one goal that
cannot be reached and one malformed goal. Positions are checked against the simulator's ground truth."""
import math
import threading
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from iana_msgs.msg import BumperEvent
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

# Thesis goals (5,0), (1,3), (0,0) from the start point. In iana_sim's rendering of the room (start at
# (1.0, 1.2)) the thesis' (5,0) lies inside the cabinet and (1,3) 0.2 m from the waste bin, so the nearest
# clear points are used: (4.5, -0.4) and (1.5, 3.0). The last goal is the start, as in the thesis.
GOALS = [(4.5, -0.4, 0.0), (1.5, 3.0, math.pi / 2), (0.0, 0.0, math.pi)]
# Inside the map's bounds but outside the L-shaped room (the notch east of the slanted wall): no path.
UNREACHABLE = (5.5, 3.8, 0.0)
GOAL_TIMEOUT = 90.0      # [s] sim time per goal; the longest leg is ~5 m at 0.5 m/s plus turns
MAX_FINAL_ERROR = 0.10   # [m] issue requirement, in the map frame the robot navigates in
# [m] against the simulator's ground truth. With the identity map->odom stand-in for SLAM, odometry drift
# (wheel slip, 2 deg gyro drift per turn) adds to the navigation error; the thesis measured up to 0.24 m.
MAX_TRUE_ERROR = 0.25
UNREACHABLE_ABORT_WITHIN = 30.0  # [s] issue requirement


def make_goal(x, y, yaw, frame='map'):
    g = MoveBaseGoal()
    g.target_pose.header.frame_id = frame
    g.target_pose.header.stamp = rospy.Time.now()
    g.target_pose.pose.position.x = x
    g.target_pose.pose.position.y = y
    g.target_pose.pose.orientation.z = math.sin(yaw / 2.0)
    g.target_pose.pose.orientation.w = math.cos(yaw / 2.0)
    return g


class ThesisNavigationTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.truth = None
        self.bumps = 0
        rospy.Subscriber('sim/ground_truth/pose', PoseStamped, self.on_truth)
        rospy.Subscriber('mobile_base/events/bumper', BumperEvent, self.on_bumper)
        self.tf = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        self.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(self.client.wait_for_server(rospy.Duration(60.0)), 'no move_base action server')

    def on_truth(self, msg):
        with self.lock:
            self.truth = msg.pose

    def on_bumper(self, msg):
        if msg.state == BumperEvent.PRESSED:
            with self.lock:
                self.bumps += 1

    def test_three_goals_then_unreachable_then_malformed(self):
        for x, y, yaw in GOALS:
            self.client.send_goal(make_goal(x, y, yaw))
            self.assertTrue(self.client.wait_for_result(rospy.Duration(GOAL_TIMEOUT)), 'goal (%g, %g) timed out' % (x, y))
            state = self.client.get_state()
            text = self.client.get_goal_status_text()
            self.assertEqual(state, GoalStatus.SUCCEEDED, 'goal (%g, %g): state %d, "%s"' % (x, y, state, text))
            rospy.sleep(0.5)
            with self.lock:
                p = self.truth.position
                q = self.truth.orientation
            true_err = math.hypot(p.x - x, p.y - y)
            t = self.tf.lookup_transform('map', 'base_footprint', rospy.Time(0), rospy.Duration(2.0)).transform
            err = math.hypot(t.translation.x - x, t.translation.y - y)
            q = t.rotation
            yaw_err = abs(math.atan2(math.sin(2 * math.atan2(q.z, q.w) - yaw), math.cos(2 * math.atan2(q.z, q.w) - yaw)))
            rospy.loginfo('goal (%.2f, %.2f): reached, error %.3f m in map (%.3f m ground truth), yaw error %.3f rad;'
                          ' "%s"', x, y, err, true_err, yaw_err, text)
            self.assertLess(err, MAX_FINAL_ERROR)
            self.assertLess(true_err, MAX_TRUE_ERROR)
            self.assertLess(yaw_err, 0.2)
        with self.lock:
            self.assertEqual(self.bumps, 0, 'the robot bumped into something')

        start = rospy.Time.now()
        self.client.send_goal(make_goal(*UNREACHABLE))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(UNREACHABLE_ABORT_WITHIN)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        text = self.client.get_goal_status_text()
        rospy.loginfo('unreachable goal aborted after %.1f s: "%s"', (rospy.Time.now() - start).to_sec(), text)
        self.assertIn('unreachable', text)

        bad = make_goal(float('nan'), 1.0, 0.0)
        self.client.send_goal(bad)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn('not finite', self.client.get_goal_status_text())

        wrong_frame = make_goal(1.0, 1.0, 0.0, frame='no_such_frame')
        self.client.send_goal(wrong_frame)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn('cannot transform', self.client.get_goal_status_text())


if __name__ == '__main__':
    rospy.init_node('navigation_rostest')
    rostest.rosrun('iana_move_base', 'thesis_navigation', ThesisNavigationTest)
