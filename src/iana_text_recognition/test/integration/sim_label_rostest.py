#!/usr/bin/env python3
"""rostest node: waits for map_labels from the simulated zoom camera and checks where the sign landed."""

import math
import os
import sys
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped

from iana_msgs.msg import MapLabel, MapLabels


class SimLabelTest(unittest.TestCase):
    def test_sign_label_near_the_true_sign(self):
        rospy.init_node('sim_label_rostest')
        identity = TransformStamped()
        identity.header.frame_id, identity.child_frame_id = 'map', 'odom'
        identity.header.stamp = rospy.Time(0)
        identity.transform.rotation.w = 1.0
        broadcaster = tf2_ros.StaticTransformBroadcaster()
        broadcaster.sendTransform(identity)
        latest = []
        rospy.Subscriber('map_labels', MapLabels, latest.append)
        room, line = rospy.get_param('~room_number'), rospy.get_param('~name_line')
        x, y = rospy.get_param('~x'), rospy.get_param('~y')

        def found():
            if not latest:
                return None
            texts = {(l.kind, l.text): l for l in latest[-1].labels}
            if (MapLabel.KIND_ROOM_NUMBER, room) in texts and (MapLabel.KIND_NAME_LINE, line) in texts:
                return texts[(MapLabel.KIND_ROOM_NUMBER, room)]
            return None

        deadline = rospy.get_rostime() + rospy.Duration(200.0)  # sim time runs at about wall speed
        while not rospy.is_shutdown() and found() is None and rospy.get_rostime() < deadline:
            rospy.sleep(0.5)
        label = found()
        self.assertIsNotNone(label, 'labels: %s' % ([[(l.kind, l.text) for l in m.labels] for m in latest[-1:]]))
        self.assertEqual(latest[-1].header.frame_id, 'map')
        error = math.hypot(label.pose.position.x - x, label.pose.position.y - y)
        self.assertLess(error, 0.5, 'sign placed at (%.2f, %.2f)' % (label.pose.position.x, label.pose.position.y))
        self.assertAlmostEqual(label.pose.position.z, 1.40, delta=0.2)
        # The approach pose stands in front of the sign (towards the robot), facing the wall (+x).
        self.assertLess(label.approach_pose.position.x, label.pose.position.x - 0.4)
        yaw = 2 * math.atan2(label.approach_pose.orientation.z, label.approach_pose.orientation.w)
        self.assertGreater(math.cos(yaw), 0.9)


if __name__ == '__main__':
    rostest.rosrun('iana_text_recognition', 'sim_label_rostest', SimLabelTest, sys.argv)
