#!/usr/bin/env python3
"""Stand-ins for move_base and the two explorers, for the action-level rostest of iana_navigation.

Each server runs until cancelled, except: move_base succeeds after 1 s for targets with x >= 0 (publishing
feedback at the target, which the test expects back as GoToResult.final_pose) and aborts at once with
move_base's "no collision-free path" text for x < 0; the frontier explorer ends NO_FRONTIERS_LEFT after
time_allowance when that is > 0. Every server counts how many of them are executing at once and keeps the
maximum in the parameter ~max_active (the only-one-driver check) and the names in order in ~history.
It also broadcasts a static map -> base_footprint at (~robot_x, ~robot_y), the robot's pose for final_pose.
"""
import threading

import actionlib
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseFeedback, MoveBaseResult

import iana_msgs.msg as msg


class FakeDrivers:
    def __init__(self):
        self.lock = threading.Lock()
        self.active = 0
        self.max_active = 0
        self.history = []
        rospy.set_param("~max_active", 0)
        rospy.set_param("~history", [])
        self.servers = {
            "move_base": actionlib.SimpleActionServer("move_base", MoveBaseAction, self.move_base, False),
            "frontier": actionlib.SimpleActionServer("iana/driver/explore_frontier", msg.ExploreAction,
                                                     self.frontier, False),
            "random": actionlib.SimpleActionServer("iana/driver/explore_random", msg.ExploreRandomAction,
                                                   self.random, False),
        }
        for s in self.servers.values():
            s.start()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = "map", "base_footprint"
        t.transform.translation.x = rospy.get_param("~robot_x", 0.0)
        t.transform.translation.y = rospy.get_param("~robot_y", 0.0)
        t.transform.rotation.w = 1.0
        self.tf = tf2_ros.StaticTransformBroadcaster()
        self.tf.sendTransform(t)

    def _enter(self, name):
        with self.lock:
            self.active += 1
            self.max_active = max(self.max_active, self.active)
            self.history.append(name)
            rospy.set_param("~max_active", self.max_active)
            rospy.set_param("~history", self.history)

    def _leave(self):
        with self.lock:
            self.active -= 1

    def _end(self, setter, *args):
        """Leave, then report the terminal state: a real driver has stopped before its client learns the
        goal ended, so the next driver may start at once. (Leaving after the report let iana_navigation start
        the next fake before this one had counted itself out: a false 'two drivers active' under CI load.)"""
        self._leave()
        setter(*args)

    def _run(self, server, seconds=None, feedback=None):
        """Wait until preempted (True) or seconds passed (False); a short stop delay like a braking base."""
        end = rospy.Time.now() + rospy.Duration(seconds) if seconds else None
        while not rospy.is_shutdown():
            if server.is_preempt_requested():
                rospy.sleep(0.3)
                return True
            if end is not None and rospy.Time.now() >= end:
                return False
            if feedback is not None:
                server.publish_feedback(feedback)
            rospy.sleep(0.05)
        return True

    def move_base(self, goal):
        s = self.servers["move_base"]
        self._enter("move_base")
        if goal.target_pose.pose.position.x < 0:
            self._end(s.set_aborted, MoveBaseResult(), "goal unreachable in the map: no collision-free path to the goal")
            return
        fb = MoveBaseFeedback(base_position=goal.target_pose)
        if self._run(s, 1.0, fb):
            self._end(s.set_preempted, MoveBaseResult(), "goal cancelled")
        else:
            self._end(s.set_succeeded, MoveBaseResult(), "goal reached")

    def frontier(self, goal):
        s, R = self.servers["frontier"], msg.ExploreResult
        self._enter("frontier")
        allowance = goal.time_allowance.to_sec()
        if self._run(s, allowance if allowance > 0 else None,
                     msg.ExploreFeedback(frontiers_left=3, distance_traveled=1.5)):
            self._end(s.set_preempted, R(error_code=R.PREEMPTED, distance_traveled=1.5), "cancelled")
        else:
            self._end(s.set_succeeded, R(error_code=R.NO_FRONTIERS_LEFT, distance_traveled=2.0),
                      "exploration complete")

    def random(self, goal):
        s, R = self.servers["random"], msg.ExploreRandomResult
        self._enter("random")
        allowance = goal.time_allowance.to_sec()
        if self._run(s, allowance if allowance > 0 else None):
            self._end(s.set_preempted, R(error_code=R.PREEMPTED, distance_traveled=0.5), "cancelled")
        else:
            self._end(s.set_succeeded, R(error_code=R.TIMEOUT, distance_traveled=1.0), "time allowance used up")


if __name__ == "__main__":
    rospy.init_node("fake_drivers")
    FakeDrivers()
    rospy.spin()
