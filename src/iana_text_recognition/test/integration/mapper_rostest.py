#!/usr/bin/env python3
"""rostest node: feeds a corridor map, camera info, a static camera pose and readings; checks map_labels."""

import json
import math
import os
import sys
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import CameraInfo

from iana_msgs.msg import DoorSign, MapLabel, MapLabels, TextInImage, TextsInImage

RESOLUTION = 0.05


def corridor_map():
    """12 m x 6 m grid, origin (-1, -1); walls along y = 0 and y = 4 m."""
    grid = OccupancyGrid()
    grid.header.frame_id = 'map'
    grid.info.resolution = RESOLUTION
    grid.info.width, grid.info.height = 240, 120
    grid.info.origin.position.x = grid.info.origin.position.y = -1.0
    grid.info.origin.orientation.w = 1.0
    data = [0] * (240 * 120)
    for row in (20, 100):  # y = 0 m and y = 4 m
        for col in range(240):
            data[row * 240 + col] = 100
    grid.data = data
    return grid


class MapperNodeTest(unittest.TestCase):
    def test_sign_becomes_a_label(self):
        rospy.init_node('mapper_rostest')
        labels = []
        signs = []
        rospy.Subscriber('map_labels', MapLabels, labels.append)
        rospy.Subscriber('door_signs', DoorSign, signs.append)
        map_pub = rospy.Publisher('map', OccupancyGrid, queue_size=1, latch=True)
        info_pub = rospy.Publisher('zoom_camera/camera_info', CameraInfo, queue_size=1, latch=True)
        text_pub = rospy.Publisher('texts_in_image', TextsInImage, queue_size=5)
        broadcaster = tf2_ros.StaticTransformBroadcaster()
        camera = TransformStamped()
        camera.header.frame_id, camera.child_frame_id = 'map', 'zoom_camera_optical_frame'
        camera.header.stamp = rospy.Time.now()
        camera.transform.translation.x, camera.transform.translation.y, camera.transform.translation.z = 3.0, 2.0, 0.55
        # Optical z along map +y, x along map +x, y down: a -90 deg rotation about x.
        camera.transform.rotation.x, camera.transform.rotation.w = -math.sqrt(0.5), math.sqrt(0.5)
        broadcaster.sendTransform(camera)
        map_pub.publish(corridor_map())
        info = CameraInfo(width=1280, height=960)
        info.K = [500.0, 0, 640.0, 0, 500.0, 480.0, 0, 0, 1]
        info_pub.publish(info)
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        while text_pub.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        rospy.sleep(1.0)  # map and camera_info latched into the mapper
        # Sign centre 0.95 m above the camera, 2 m away: v = 480 - 500 * 0.95 / 2 = 242.5 px.
        texts = TextsInImage(image_width=1280, image_height=960)
        texts.header.frame_id = 'zoom_camera_optical_frame'
        texts.texts = [TextInImage(text='5.2C', kind=TextInImage.KIND_ROOM_NUMBER, x_min=600, y_min=220, x_max=680,
                                   y_max=250, confidence=0.95),
                       TextInImage(text='Institut für 4D-Technologien', kind=TextInImage.KIND_NAME_LINE, x_min=590,
                                   y_min=236, x_max=690, y_max=250, confidence=0.9),
                       TextInImage(text='noise', kind=TextInImage.KIND_NAME_LINE, x_min=0, y_min=0, x_max=5,
                                   y_max=5, confidence=0.1)]
        for _ in range(3):
            texts.header.stamp = rospy.Time.now()
            text_pub.publish(texts)
            rospy.sleep(0.5)
        deadline = rospy.Time.now() + rospy.Duration(15.0)
        while not (labels and len(labels[-1].labels) == 2) and rospy.Time.now() < deadline:
            rospy.sleep(0.2)
        self.assertTrue(labels, 'no map_labels')
        last = labels[-1]
        self.assertEqual(last.header.frame_id, 'map')
        self.assertEqual(sorted((l.kind, l.text) for l in last.labels),
                         [(MapLabel.KIND_ROOM_NUMBER, '5.2C'), (MapLabel.KIND_NAME_LINE, 'Institut für 4D-Technologien')])
        room = [l for l in last.labels if l.text == '5.2C'][0]
        self.assertAlmostEqual(room.pose.position.x, 3.0, delta=0.1)
        self.assertAlmostEqual(room.pose.position.y, 4.0, delta=0.1)
        self.assertAlmostEqual(room.pose.position.z, 1.5, delta=0.15)
        self.assertAlmostEqual(room.approach_pose.position.y, 3.0, delta=0.1)
        approach_yaw = 2 * math.atan2(room.approach_pose.orientation.z, room.approach_pose.orientation.w)
        self.assertAlmostEqual(math.sin(approach_yaw), 1.0, delta=0.05)  # facing the wall (+y)
        self.assertTrue(signs and signs[-1].room_number == '5.2C' and signs[-1].sightings >= 2)
        with open(rospy.get_param('~labels_path'), encoding='utf-8') as stream:
            stored = json.load(stream)
        self.assertEqual(stored['version'], 1)
        self.assertEqual(len(stored['signs']), 1)


if __name__ == '__main__':
    rostest.rosrun('iana_text_recognition', 'mapper_rostest', MapperNodeTest, sys.argv)
