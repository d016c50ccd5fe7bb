#!/usr/bin/env python3
"""Rostest node: robot_state_publisher publishes the URDF's frames with the mounts IANA relies on."""
import math
import unittest

import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import JointState


def _yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class TestRobotDescription(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.buffer = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.buffer)

    def lookup(self, parent, child, timeout=20.0):
        return self.buffer.lookup_transform(parent, child, rospy.Time(0), rospy.Duration(timeout)).transform

    def test_laser_is_mounted_rotated_half_a_turn(self):
        t = self.lookup('base_footprint', 'laser')
        self.assertAlmostEqual(abs(_yaw(t.rotation)), math.pi, places=3)
        self.assertGreater(t.translation.z, 0.2)

    def test_pan_joint_turns_the_wide_camera(self):
        # joint_states says pan = 0.5 rad; the camera link must be turned by that much about z.
        pub = rospy.Publisher('joint_states', JointState, queue_size=1)
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        yaw = None
        while rospy.Time.now() < deadline and not rospy.is_shutdown():
            pub.publish(JointState(name=['pan_joint', 'tilt_joint'], position=[0.5, 0.0],
                                   header=rospy.Header(stamp=rospy.Time.now())))
            rospy.sleep(0.1)
            try:
                yaw = _yaw(self.lookup('base_link', 'wide_camera_link', 1.0).rotation)
            except tf2_ros.TransformException:
                continue
            if abs(yaw - 0.5) < 1e-3:
                break
        self.assertAlmostEqual(yaw, 0.5, places=3)

    def test_optical_frames_look_along_z(self):
        t = self.lookup('zoom_camera_link', 'zoom_camera_optical_frame').rotation
        # optical z axis = link x axis: rotate (0,0,1) by q and expect (1,0,0).
        x, y, z, w = t.x, t.y, t.z, t.w
        zx = 2 * (x * z + w * y)
        self.assertAlmostEqual(zx, 1.0, places=3)


if __name__ == '__main__':
    rospy.init_node('robot_description_tf')
    rostest.rosrun('iana_description', 'robot_description_tf', TestRobotDescription)
