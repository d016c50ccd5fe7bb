#!/usr/bin/env python3
"""Rostest node: plays the TurtleBot 4 bag and checks slam_node's map, TF, pose and services."""
import os
import tempfile
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseWithCovarianceStamped
from map_msgs.srv import SaveMap
from nav_msgs.msg import MapMetaData, OccupancyGrid
from std_msgs.msg import String
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage

from bag_fixture import bag_path, play, stop, wait_for


class SlamBagTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('slam_bag_check')
        cls.maps, cls.metadata, cls.poses, cls.map_to_odom = [], [], [], []
        rospy.Subscriber('map', OccupancyGrid, cls.maps.append)
        rospy.Subscriber('map_metadata', MapMetaData, cls.metadata.append)
        rospy.Subscriber('slam/pose', PoseWithCovarianceStamped, cls.poses.append)
        rospy.Subscriber('/tf', TFMessage, cls._on_tf)
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        bag = bag_path()
        cls.player = play(bag)

    @classmethod
    def tearDownClass(cls):
        stop(cls.player)

    @classmethod
    def _on_tf(cls, msg):
        for t in msg.transforms:
            if t.header.frame_id == 'map' and t.child_frame_id == 'odom':
                cls.map_to_odom.append(t)

    def test_1_map_pose_and_tf(self):
        # 150 of the bag's 357 scans: about 20 s of driving, several rooms' worth of walls.
        self.assertTrue(wait_for(lambda: len(self.poses) > 150, 150.0), 'too few slam/pose messages: %d' % len(self.poses))
        maps_so_far = len(self.maps)
        self.assertTrue(wait_for(lambda: len(self.maps) > maps_so_far, 30.0), 'map not published repeatedly')
        grid = self.maps[-1]
        self.assertEqual(grid.header.frame_id, 'map')
        self.assertGreater(grid.info.width * grid.info.height, 0)
        self.assertAlmostEqual(grid.info.resolution, 0.05, places=6)
        occupied = sum(1 for v in grid.data if v == 100)
        free = sum(1 for v in grid.data if v == 0)
        # A floor of a building seen over several metres of driving: many wall cells, far more free cells.
        self.assertGreater(occupied, 300)
        self.assertGreater(free, 3 * occupied)
        self.assertTrue(self.metadata)
        self.assertEqual(self.metadata[-1].width, grid.info.width)
        pose = self.poses[-1]
        self.assertEqual(pose.header.frame_id, 'map')
        # The robot drove about 8 m of odometry path inside one floor: it stays within the map.
        x, y = pose.pose.pose.position.x, pose.pose.pose.position.y
        self.assertLess(abs(x), 30.0)
        self.assertLess(abs(y), 30.0)
        self.assertGreater(len(self.map_to_odom), 20)
        t = self.tf_buffer.lookup_transform('map', 'odom', rospy.Time(0), rospy.Duration(5.0))
        self.assertEqual(t.child_frame_id, 'odom')

    def test_2_save_map(self):
        self.assertTrue(wait_for(lambda: len(self.maps) > 0, 60.0))
        rospy.wait_for_service('slam/save_map', 10.0)
        prefix = os.path.join(tempfile.mkdtemp(), 'saved')
        rospy.ServiceProxy('slam/save_map', SaveMap)(String(data=prefix))
        self.assertTrue(os.path.getsize(prefix + '.pgm') > 100)
        with open(prefix + '.yaml') as f:
            text = f.read()
        self.assertIn('image: saved.pgm', text)
        self.assertIn('resolution: 0.05\n', text)
        with open(prefix + '.pgm', 'rb') as f:
            self.assertEqual(f.read(2), b'P5')

    def test_3_reset(self):
        rospy.wait_for_service('slam/reset', 10.0)
        before = len(self.maps)
        res = rospy.ServiceProxy('slam/reset', Trigger)()
        self.assertTrue(res.success)
        # Mapping restarts: if the bag is still playing, new maps keep coming.
        if self.player.poll() is None:
            self.assertTrue(wait_for(lambda: len(self.maps) > before, 30.0) or self.player.poll() is not None)


if __name__ == '__main__':
    rostest.rosrun('iana_slam_cpp', 'slam_bag', SlamBagTest)
