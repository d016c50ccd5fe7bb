#!/usr/bin/env python3
"""rostest node: moves the head through its driver and reads back its state.

Used for the firmware in simavr behind arduino_controller and for the software head;
~driver_node names the node whose limit parameters apply (default arduino_controller).
"""
import math
import threading
import time
import unittest

import rospy
import rostest
from iana_msgs.msg import PanTilt
from sensor_msgs.msg import JointState


class FirmwareInTheLoop(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.state = None
        cls.joints = None
        rospy.Subscriber('iana/camera/pan_tilt', PanTilt, cls.on_state)
        rospy.Subscriber('joint_states', JointState, cls.on_joints)
        # Latched, and connected before the first command: a message published before the
        # subscriber connects would otherwise be lost.
        cls.cmd = rospy.Publisher('iana/camera/set_pan_tilt', PanTilt, queue_size=1, latch=True)
        deadline = time.monotonic() + 30.0
        while cls.cmd.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.05)

    @classmethod
    def on_state(cls, msg):
        with cls.lock:
            cls.state = msg

    @classmethod
    def on_joints(cls, msg):
        with cls.lock:
            cls.joints = msg

    def wait_for(self, predicate, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                if predicate(self.state, self.joints):
                    return True
            time.sleep(0.05)
        return False

    def command(self, pan, tilt):
        msg = PanTilt()
        msg.header.stamp = rospy.Time.now()
        msg.pan, msg.tilt = pan, tilt
        self.cmd.publish(msg)

    def at(self, pan, tilt, tol=0.003):
        return lambda s, j: s is not None and abs(s.pan - pan) < tol and abs(s.tilt - tilt) < tol

    def test_1_state_arrives_at_home(self):
        self.assertTrue(self.wait_for(self.at(0.0, 0.0), 30.0), 'no state from the simulated firmware')
        self.assertTrue(self.wait_for(lambda s, j: j is not None, 5.0))
        self.assertEqual(list(self.joints.name), ['pan_joint', 'tilt_joint'])

    def test_2_moves_and_reports(self):
        self.wait_for(self.at(0.0, 0.0), 30.0)
        self.command(0.4, -0.2)
        self.assertTrue(self.wait_for(self.at(0.4, -0.2), 10.0), 'head did not reach (0.4, -0.2): %s' % self.state)
        with self.lock:
            self.assertAlmostEqual(self.joints.position[0], 0.4, delta=0.003)
            self.assertAlmostEqual(self.joints.position[1], -0.2, delta=0.003)

    def test_3_nan_is_ignored_and_limits_clamp(self):
        self.command(0.1, 0.1)
        self.assertTrue(self.wait_for(self.at(0.1, 0.1), 10.0))
        self.command(float('nan'), 0.5)
        time.sleep(1.0)
        with self.lock:
            self.assertAlmostEqual(self.state.pan, 0.1, delta=0.003)
            self.assertAlmostEqual(self.state.tilt, 0.1, delta=0.003)
        self.command(-3.0, 2.0)   # beyond pan_min and tilt_max of config/arduino_controller.yaml
        driver = rospy.get_param('~driver_node', 'arduino_controller')
        lim_pan = rospy.get_param('/%s/pan_min' % driver)
        lim_tilt = rospy.get_param('/%s/tilt_max' % driver)
        self.assertTrue(self.wait_for(self.at(lim_pan, lim_tilt), 10.0), 'not clamped: %s' % self.state)
        self.assertTrue(math.isfinite(self.state.pan))


if __name__ == '__main__':
    rospy.init_node('firmware_in_the_loop_check')
    rostest.rosrun('iana_camera_pan_tilt', 'firmware_in_the_loop', FirmwareInTheLoop)
