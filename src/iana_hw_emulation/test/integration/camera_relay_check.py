#!/usr/bin/env python3
"""camera_relay: frames stamped in the simulator's time (seconds since its start) come out stamped in this
machine's clock, each image with its own camera_info under one stamp, data untouched."""
import threading
import unittest

import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image


class CameraRelayCheck(unittest.TestCase):
    def test_frames_restamped_in_wall_time_and_paired(self):
        rospy.init_node('camera_relay_check')
        got = {'image': [], 'info': []}
        lock = threading.Lock()

        def keep(kind):
            def cb(m):
                with lock:
                    got[kind].append(m)
            return cb
        isub = rospy.Subscriber('wide_camera/image_raw', Image, keep('image'))
        csub = rospy.Subscriber('wide_camera/camera_info', CameraInfo, keep('info'))
        ipub = rospy.Publisher('hil_sim/wide_camera/image_raw', Image, queue_size=10)
        cpub = rospy.Publisher('hil_sim/wide_camera/camera_info', CameraInfo, queue_size=10)
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        # both directions: the relay's outputs must reach this check too, or the first relayed frame is lost
        links = (ipub, cpub, isub, csub)
        while any(x.get_num_connections() == 0 for x in links) and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        sent = []
        for k in range(5):
            stamp = rospy.Time(12.0 + 0.1 * k)                     # simulator time
            img = Image(height=1, width=2, encoding='bgr8', step=6, data=bytes([k] * 6))
            img.header.stamp, img.header.frame_id = stamp, 'wide_camera_optical_frame'
            info = CameraInfo(width=2, height=1)
            info.header.stamp, info.header.frame_id = stamp, 'wide_camera_optical_frame'
            t0 = rospy.Time.now()
            if k % 2:      # either topic may come first
                cpub.publish(info)
                ipub.publish(img)
            else:
                ipub.publish(img)
                cpub.publish(info)
            sent.append(t0)
            rospy.sleep(0.2)
        end = rospy.Time.now() + rospy.Duration(5.0)
        while rospy.Time.now() < end:
            with lock:
                if len(got['image']) >= 5 and len(got['info']) >= 5:
                    break
            rospy.sleep(0.1)
        with lock:
            images, infos = list(got['image']), list(got['info'])
        self.assertEqual(len(images), 5)
        self.assertEqual(len(infos), 5)
        for k, (img, info, t0) in enumerate(zip(images, infos, sent)):
            self.assertEqual(img.header.stamp, info.header.stamp)
            self.assertGreaterEqual(img.header.stamp, t0)
            self.assertLess((img.header.stamp - t0).to_sec(), 2.0)
            self.assertEqual(bytes(img.data), bytes([k] * 6))
            self.assertEqual(img.header.frame_id, 'wide_camera_optical_frame')


if __name__ == '__main__':
    rostest.rosrun('iana_hw_emulation', 'camera_relay', CameraRelayCheck)
