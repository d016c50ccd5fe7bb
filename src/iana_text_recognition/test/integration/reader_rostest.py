#!/usr/bin/env python3
"""rostest node: feeds a malformed image, then a real sign photo, and checks texts_in_image."""

import sys
import unittest

import cv2
import rospy
import rostest
from cv_bridge import CvBridge
from sensor_msgs.msg import Image

from iana_msgs.msg import TextInImage, TextsInImage


class ReaderNodeTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node('reader_rostest')
        self.received = []
        self.publisher = rospy.Publisher('zoom_camera/image_raw', Image, queue_size=1, latch=True)
        rospy.Subscriber('texts_in_image', TextsInImage, self.received.append)

    def wait_for(self, predicate, timeout_sec):
        deadline = rospy.Time.now() + rospy.Duration(timeout_sec)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            if predicate():
                return True
            rospy.sleep(0.2)
        return predicate()

    def test_reads_room_number_and_name_line(self):
        bad = Image(height=10, width=10, encoding='32FC1', step=40, data=b'\0' * 400)
        bad.header.frame_id = 'zoom_camera_optical_frame'
        short = Image(height=100, width=100, encoding='bgr8', step=300, data=b'\0' * 10)  # truncated data
        photo = cv2.imread(rospy.get_param('~image'))
        self.assertIsNotNone(photo, 'fixture missing')
        good = CvBridge().cv2_to_imgmsg(photo, encoding='bgr8')
        good.header.frame_id = 'zoom_camera_optical_frame'
        self.assertTrue(self.wait_for(lambda: self.publisher.get_num_connections() > 0, 30.0), 'node not subscribed')
        for message in (bad, short):
            self.publisher.publish(message)
            rospy.sleep(1.0)
        room, line = rospy.get_param('~room_number'), rospy.get_param('~name_line')

        def read_sign():
            for out in self.received:
                texts = [(t.kind, t.text) for t in out.texts]
                if (TextInImage.KIND_ROOM_NUMBER, room) in texts and (TextInImage.KIND_NAME_LINE, line) in texts:
                    return out
            return None

        # Republish until read: the node keeps only the newest frame, and the first pass loads the models.
        for _ in range(60):
            good.header.stamp = rospy.Time.now()
            self.publisher.publish(good)
            if self.wait_for(lambda: read_sign() is not None, 2.0):
                break
        out = read_sign()
        self.assertIsNotNone(out, 'sign not read; got %s' % [[t.text for t in o.texts] for o in self.received])
        self.assertEqual(out.header.frame_id, 'zoom_camera_optical_frame')
        self.assertEqual((out.image_width, out.image_height), (photo.shape[1], photo.shape[0]))
        for text in out.texts:
            self.assertTrue(0 <= text.x_min < text.x_max <= photo.shape[1])
            self.assertTrue(0 <= text.y_min < text.y_max <= photo.shape[0])
            self.assertTrue(0.0 <= text.confidence <= 1.0)
        number = [t for t in out.texts if t.text == room][0]
        names = [t for t in out.texts if t.text == line][0]
        self.assertLess(number.y_max, names.y_max, 'room number should sit above the name lines')


if __name__ == '__main__':
    rostest.rosrun('iana_text_recognition', 'reader_rostest', ReaderNodeTest, sys.argv)
