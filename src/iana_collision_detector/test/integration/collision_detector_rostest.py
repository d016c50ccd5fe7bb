#!/usr/bin/env python3
"""Feeds scans through the running collision_detector and checks what it publishes."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Float32


def make_scan(front, rear):
    """360 beams at 1 deg in frame laser; laser angle pi is the robot's front (lidar mounted backwards)."""
    scan = LaserScan()
    scan.header.frame_id = 'laser'
    scan.angle_min = -math.pi
    scan.angle_increment = math.radians(1.0)
    scan.angle_max = scan.angle_min + 359 * scan.angle_increment
    scan.range_min = 0.15
    scan.range_max = 12.0
    scan.ranges = [5.0] * 360
    scan.ranges[180] = rear      # laser angle 0
    scan.ranges[0] = front       # laser angle -pi == pi
    scan.ranges[5] = front + 0.1
    return scan


class CollisionDetectorWiring(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.distances = []
        self.considered = None
        rospy.Subscriber('iana/collision_detector/collision_ahead', Float32, self.on_distance)
        rospy.Subscriber('iana/collision_detector/considered_scan', LaserScan, self.on_considered)
        self.pub = rospy.Publisher('scan', LaserScan, queue_size=5)
        self.tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = 'base_link'
        t.child_frame_id = 'laser'
        t.transform.translation.z = 0.38
        t.transform.rotation.z = 1.0  # yaw pi, as in the URDF
        self.tf.sendTransform(t)

    def on_distance(self, msg):
        with self.lock:
            self.distances.append(msg.data)

    def on_considered(self, msg):
        with self.lock:
            self.considered = msg

    def publish_until(self, scan, predicate, timeout=15.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            self.pub.publish(scan)
            rospy.sleep(0.1)
            with self.lock:
                if predicate():
                    return True
        return False

    def test_front_obstacle_from_tf_mount(self):
        scan = make_scan(front=0.8, rear=0.3)
        self.assertTrue(self.publish_until(scan, lambda: self.distances and self.considered is not None),
                        'no collision_ahead / considered_scan published')
        with self.lock:
            self.assertAlmostEqual(self.distances[-1], 0.8, places=5)  # not the 0.3 m behind the robot
            ranges = self.considered.ranges
        self.assertFalse(math.isnan(ranges[0]))
        self.assertTrue(math.isnan(ranges[180]))
        self.assertEqual(sum(0 if math.isnan(r) else 1 for r in ranges), 45)

        bad = make_scan(front=0.5, rear=0.3)
        bad.angle_increment = 0.0  # malformed: must be ignored, node must survive
        with self.lock:
            self.distances = []
        for _ in range(5):
            self.pub.publish(bad)
            rospy.sleep(0.05)
        self.assertTrue(self.publish_until(make_scan(front=1.5, rear=0.3),
                                           lambda: self.distances and abs(self.distances[-1] - 1.5) < 1e-5))
        with self.lock:
            self.assertNotIn(0.5, [round(d, 3) for d in self.distances])


if __name__ == '__main__':
    rospy.init_node('collision_detector_rostest')
    rostest.rosrun('iana_collision_detector', 'collision_detector_wiring', CollisionDetectorWiring)
