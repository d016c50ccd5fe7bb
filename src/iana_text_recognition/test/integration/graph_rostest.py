#!/usr/bin/env python3
"""rostest node: door-sign labels anchored to SLAM's graph nodes follow the node nearest their reading."""

import math
import sys
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Pose
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import CameraInfo

from iana_msgs.msg import MapLabels, PoseGraphNodes, TextInImage, TextsInImage
from viewpoints_rostest import corridor_with_door, transform


def graph(stamps, poses):
    message = PoseGraphNodes()
    message.header.frame_id = 'map'
    message.header.stamp = stamps[-1]
    message.ids = list(range(len(stamps)))
    message.stamps = list(stamps)
    for x, y, yaw in poses:
        p = Pose()
        p.position.x, p.position.y = x, y
        p.orientation.z, p.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        message.poses.append(p)
    return message


class GraphNodesTest(unittest.TestCase):
    def wait(self, condition, seconds):
        deadline = rospy.Time.now() + rospy.Duration(seconds)
        while not condition() and rospy.Time.now() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.1)
        return condition()

    def test_labels_follow_their_node(self):
        rospy.init_node('graph_rostest')
        labels = []
        rospy.Subscriber('map_labels', MapLabels, labels.append)
        map_pub = rospy.Publisher('map', OccupancyGrid, queue_size=1, latch=True)
        info_pub = rospy.Publisher('zoom_camera/camera_info', CameraInfo, queue_size=1, latch=True)
        text_pub = rospy.Publisher('texts_in_image', TextsInImage, queue_size=5)
        graph_pub = rospy.Publisher('slam/graph_nodes', PoseGraphNodes, queue_size=1, latch=True)
        static = tf2_ros.StaticTransformBroadcaster()
        # Camera 2 m from the y = 4 m wall at x = 5.35 m, looking at +y (as in viewpoints_rostest).
        static.sendTransform(transform('map', 'zoom_camera_optical_frame', 5.35, 2.0, -math.sqrt(0.5),
                                       math.sqrt(0.5), 0.55))
        map_pub.publish(corridor_with_door())
        info = CameraInfo(width=1280, height=960)
        info.K = [500.0, 0, 640.0, 0, 500.0, 480.0, 0, 0, 1]
        info_pub.publish(info)
        # Nodes along the corridor up to the robot at x = 5.35: the newest was taken just before the reading.
        now = rospy.Time.now()
        stamps = [now - rospy.Duration(20 - 5 * i) for i in range(5)]
        poses = [(1.35 + i, 2.0, 0.0) for i in range(5)]
        while graph_pub.get_num_connections() == 0 or text_pub.get_num_connections() == 0:
            rospy.sleep(0.1)
        graph_pub.publish(graph(stamps, poses))
        rospy.sleep(1.0)
        texts = TextsInImage(image_width=1280, image_height=960)
        texts.header.frame_id = 'zoom_camera_optical_frame'
        texts.texts = [TextInImage(text='5.2C', kind=TextInImage.KIND_ROOM_NUMBER, x_min=600, y_min=220, x_max=680,
                                   y_max=250, confidence=0.95)]
        for _ in range(3):
            texts.header.stamp = rospy.Time.now()
            text_pub.publish(texts)
            rospy.sleep(0.5)
        self.assertTrue(self.wait(lambda: labels and labels[-1].labels, 10.0), 'no label')
        before = labels[-1].labels[0]
        self.assertAlmostEqual(before.pose.position.x, 5.35, delta=0.1)
        self.assertAlmostEqual(before.pose.position.y, 4.0, delta=0.1)

        # A malformed graph (more ids than poses) is logged and ignored; an old node moving moves nothing.
        bad = graph(stamps, poses)
        bad.ids.append(99)
        graph_pub.publish(bad)
        graph_pub.publish(graph(stamps, [(0.0, 0.0, 0.0)] + poses[1:]))
        rospy.sleep(2.0)
        self.assertAlmostEqual(labels[-1].labels[0].pose.position.x, before.pose.position.x, places=6)

        # An optimisation moves the newest node 0.2 m along -x and turns it by 5 deg: the sign, 2 m ahead
        # of it, moves with it (rigidly about the node), and so does its approach pose.
        yaw = math.radians(5.0)
        moved = poses[:4] + [(poses[4][0] - 0.2, 2.0, yaw)]
        graph_pub.publish(graph(stamps, moved))
        ex = moved[4][0] + math.cos(yaw) * (before.pose.position.x - 5.35) - math.sin(yaw) * (before.pose.position.y - 2.0)
        ey = 2.0 + math.sin(yaw) * (before.pose.position.x - 5.35) + math.cos(yaw) * (before.pose.position.y - 2.0)
        self.assertTrue(self.wait(lambda: abs(labels[-1].labels[0].pose.position.x - ex) < 0.01, 10.0),
                        'label at %.3f, expected %.3f' % (labels[-1].labels[0].pose.position.x, ex))
        after = labels[-1].labels[0]
        self.assertAlmostEqual(after.pose.position.y, ey, delta=0.01)
        distance = math.hypot(before.approach_pose.position.x - before.pose.position.x,
                              before.approach_pose.position.y - before.pose.position.y)
        self.assertAlmostEqual(math.hypot(after.approach_pose.position.x - after.pose.position.x,
                                          after.approach_pose.position.y - after.pose.position.y), distance, delta=0.01)


if __name__ == '__main__':
    rostest.rosrun('iana_text_recognition', 'graph_rostest', GraphNodesTest, sys.argv)
