#!/usr/bin/env python3
"""Rostest node: plays the TurtleBot 4 bag and checks slam/graph_nodes against slam/pose and the map."""
import math
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseWithCovarianceStamped
from std_srvs.srv import Trigger

from bag_fixture import bag_path, play, stop, wait_for
from iana_msgs.msg import PoseGraphNodes

KEYFRAME_DISTANCE = 0.2  # m, config/slam.yaml


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class SlamGraphNodesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('slam_graph_nodes_check')
        cls.graphs, cls.poses = [], []
        rospy.Subscriber('slam/graph_nodes', PoseGraphNodes, cls.graphs.append)
        rospy.Subscriber('slam/pose', PoseWithCovarianceStamped, cls.poses.append)
        cls.player = play(bag_path())

    @classmethod
    def tearDownClass(cls):
        stop(cls.player)

    def test_1_nodes_follow_the_trajectory(self):
        self.assertTrue(wait_for(lambda: len(self.poses) > 150, 150.0), 'too few slam/pose: %d' % len(self.poses))
        self.assertTrue(wait_for(lambda: self.graphs and len(self.graphs[-1].ids) >= 10, 30.0),
                        'no graph with 10 nodes: %s' % [len(g.ids) for g in self.graphs])
        graph = self.graphs[-1]
        self.assertEqual(graph.header.frame_id, 'map')
        n = len(graph.ids)
        self.assertEqual(len(graph.poses), n)
        self.assertEqual(len(graph.stamps), n)
        self.assertEqual(list(graph.ids), list(range(n)))
        stamps = [s.to_sec() for s in graph.stamps]
        self.assertEqual(stamps, sorted(stamps))
        self.assertLessEqual(stamps[-1], graph.header.stamp.to_sec() + 1e-6)
        # A node is a scan the robot made after travelling a keyframe distance: neighbours are close, never
        # metres apart, and the nodes do not all sit at the origin.
        for a, b in zip(graph.poses, graph.poses[1:]):
            step = math.hypot(b.position.x - a.position.x, b.position.y - a.position.y)
            self.assertLess(step, 5 * KEYFRAME_DISTANCE)
            self.assertAlmostEqual(math.hypot(b.orientation.z, b.orientation.w), 1.0, places=6)
        spread = max(math.hypot(p.position.x, p.position.y) for p in graph.poses)
        self.assertGreater(spread, 1.0)
        # Each node is slam/pose of the scan that became it (until an optimisation moves it).
        by_stamp = {p.header.stamp.to_sec(): p.pose.pose for p in self.poses}
        matched = 0
        for stamp, node in zip(stamps[-10:], graph.poses[-10:]):
            pose = by_stamp.get(stamp)
            if pose is None:
                continue
            matched += 1
            self.assertLess(math.hypot(pose.position.x - node.position.x, pose.position.y - node.position.y), 0.3)
            self.assertLess(abs(math.remainder(yaw_of(pose.orientation) - yaw_of(node.orientation), 2 * math.pi)),
                            0.1)
        self.assertGreater(matched, 5)

    def test_2_latched_for_a_late_subscriber(self):
        late = []
        sub = rospy.Subscriber('slam/graph_nodes', PoseGraphNodes, late.append)
        self.assertTrue(wait_for(lambda: late, 10.0), 'slam/graph_nodes is not latched')
        sub.unregister()
        self.assertGreater(len(late[0].ids), 0)

    def test_3_reset_empties_the_graph(self):
        rospy.wait_for_service('slam/reset', 10.0)
        before = len(self.graphs)
        self.assertTrue(rospy.ServiceProxy('slam/reset', Trigger)().success)
        self.assertTrue(wait_for(lambda: any(len(g.ids) == 0 for g in self.graphs[before:]), 10.0),
                        'no empty graph after the reset')
        # Mapping goes on with new ids from 0 while the bag still plays.
        if self.player.poll() is None:
            wait_for(lambda: len(self.graphs[-1].ids) > 0 or self.player.poll() is not None, 30.0)
            if self.graphs[-1].ids:
                self.assertEqual(self.graphs[-1].ids[0], 0)


if __name__ == '__main__':
    rostest.rosrun('iana_slam_cpp', 'slam_graph_nodes', SlamGraphNodesTest)
