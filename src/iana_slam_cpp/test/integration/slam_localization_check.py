#!/usr/bin/env python3
"""Rostest node: localization mode on a saved map; the map must stay as loaded."""
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from iana_msgs.srv import Relocalize
from nav_msgs.msg import OccupancyGrid

from bag_fixture import bag_path, play, stop, wait_for


class SlamLocalizationTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('slam_localization_check')
        cls.maps, cls.poses = [], []
        rospy.Subscriber('map', OccupancyGrid, cls.maps.append)
        rospy.Subscriber('slam/pose', PoseWithCovarianceStamped, cls.poses.append)
        bag = bag_path()
        rospy.wait_for_service('slam/relocalize', 30.0)
        cls.relocalize = rospy.ServiceProxy('slam/relocalize', Relocalize)
        cls.player = play(bag)

    @classmethod
    def tearDownClass(cls):
        stop(cls.player)

    def test_tracks_on_the_loaded_map_without_changing_it(self):
        self.assertTrue(wait_for(lambda: self.maps, 30.0), 'no map')
        loaded = self.maps[0]
        # The fixture: 549 x 319 cells of 5 cm with origin (-13.8, -10.5).
        self.assertEqual((loaded.info.width, loaded.info.height), (549, 319))
        self.assertAlmostEqual(loaded.info.origin.position.x, -13.8, places=5)
        # A wrong frame is refused with a reason.
        bad = PoseStamped()
        bad.header.frame_id = 'odom'
        bad.pose.orientation.w = 1.0
        res = self.relocalize(bad)
        self.assertFalse(res.success)
        self.assertIn('map', res.message)
        # The map frame of the fixture is the bag's first robot pose; guess 0.3 m / 6 deg off it.
        guess = PoseStamped()
        guess.header.frame_id = 'map'
        guess.pose.position.x, guess.pose.position.y = 0.3, -0.2
        guess.pose.orientation.z, guess.pose.orientation.w = 0.0523, 0.9986
        self.assertTrue(self.relocalize(guess).success)
        self.assertTrue(wait_for(lambda: len(self.poses) > 150, 150.0), 'too few poses: %d' % len(self.poses))
        for p in self.poses[-50:]:
            self.assertEqual(p.header.frame_id, 'map')
            x, y = p.pose.pose.position.x, p.pose.pose.position.y
            # Inside the mapped area.
            self.assertTrue(-13.8 < x < -13.8 + 549 * 0.05 and -10.5 < y < -10.5 + 319 * 0.05, (x, y))
            # Tracked by matching: the covariance stays near its perfect-fit floor (2 cm).
            self.assertLess(p.pose.covariance[0], 0.05 ** 2)
        # Localization never republishes a changed map.
        self.assertTrue(all(m.data == loaded.data for m in self.maps))


if __name__ == '__main__':
    rostest.rosrun('iana_slam_cpp', 'slam_localization', SlamLocalizationTest)
