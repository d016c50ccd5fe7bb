#!/usr/bin/env python3
"""rostest node: a virtual camera on the simulated head; the tracker must centre a fixed face,
hold, return home when it is gone, and stay still while disabled."""
import math
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from iana_msgs.msg import FaceBoundingBox, FaceBoundingBoxes, PanTilt
from sensor_msgs.msg import CameraInfo
from std_srvs.srv import SetBool

from iana_camera_pan_tilt.tracker import apply, quaternion_to_matrix, transpose

FX, W, H = 600.0, 1280, 720
FACE_SIZE_PX = 60


class VirtualCamera:
    """Projects a 3D face point (head base frame) through the head's current TF at 10 Hz."""

    def __init__(self):
        self.face = None  # (x, y, z) in pan_tilt_base, or None for "nobody there"
        self.last_pixel = None
        self.lock = threading.Lock()
        self.tf = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.tf)
        self.info_pub = rospy.Publisher('wide_camera/camera_info', CameraInfo, queue_size=1)
        self.face_pub = rospy.Publisher('iana/faces_detected', FaceBoundingBoxes, queue_size=1)
        rospy.Timer(rospy.Duration(0.1), self.tick)

    def tick(self, _):
        info = CameraInfo(width=W, height=H)
        info.header.frame_id = 'wide_camera_optical_frame'
        info.K = [FX, 0, W / 2.0, 0, FX, H / 2.0, 0, 0, 1]
        self.info_pub.publish(info)
        with self.lock:
            face = self.face
        if face is None:
            return
        try:
            tf = self.tf.lookup_transform('pan_tilt_base', 'wide_camera_optical_frame', rospy.Time(0))
        except tf2_ros.TransformException:
            return
        q, t = tf.transform.rotation, tf.transform.translation
        r = quaternion_to_matrix(q.x, q.y, q.z, q.w)
        x, y, z = apply(transpose(r), (face[0] - t.x, face[1] - t.y, face[2] - t.z))
        if z <= 0:
            return
        u, v = FX * x / z + W / 2.0, FX * y / z + H / 2.0
        with self.lock:
            self.last_pixel = (u, v)
        msg = FaceBoundingBoxes(image_width=W, image_height=H)
        msg.header.stamp = tf.header.stamp   # the image "was taken" with the head where TF says
        msg.header.frame_id = 'wide_camera_optical_frame'
        if 0 <= u < W and 0 <= v < H:
            half = FACE_SIZE_PX // 2
            msg.faces = [FaceBoundingBox(x_min=int(u) - half, y_min=int(v) - half, x_max=int(u) + half,
                                         y_max=int(v) + half, confidence=0.9, person_id=1)]
        self.face_pub.publish(msg)


class TrackingInTheLoop(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.state = None
        cls.commands = []
        cls.lock = threading.Lock()
        rospy.Subscriber('iana/camera/pan_tilt', PanTilt, cls.on_state)
        rospy.Subscriber('iana/camera/set_pan_tilt', PanTilt, cls.on_command)
        cls.camera = VirtualCamera()

    @classmethod
    def on_state(cls, msg):
        with cls.lock:
            cls.state = msg

    @classmethod
    def on_command(cls, msg):
        with cls.lock:
            cls.commands.append(msg)

    def wait_for(self, predicate, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                if predicate():
                    return True
            time.sleep(0.05)
        return False

    def near(self, pan, tilt, tol):
        return lambda: self.state is not None and abs(self.state.pan - pan) < tol and abs(self.state.tilt - tilt) < tol

    def test_tracking(self):
        self.assertTrue(self.wait_for(self.near(0.0, 0.0, 0.01), 30.0), 'head never reported home')
        # A face 2 m away, 25° to the left and 10° below the head's horizon.
        pan_f, tilt_f = math.radians(25.0), math.radians(10.0)
        face = (2.0 * math.cos(tilt_f) * math.cos(pan_f), 2.0 * math.cos(tilt_f) * math.sin(pan_f),
                -2.0 * math.sin(tilt_f))
        with self.camera.lock:
            self.camera.face = face
        centred = lambda: (self.camera.last_pixel is not None and abs(self.camera.last_pixel[0] - W / 2) < FX * math.tan(math.radians(3.0))
                           and abs(self.camera.last_pixel[1] - H / 2) < FX * math.tan(math.radians(3.0)))
        self.assertTrue(self.wait_for(centred, 15.0), 'face not centred: pixel %s, head %s'
                        % (self.camera.last_pixel, self.state))
        # The firmware's own report (10 Hz) may trail the pulses that moved TF by up to 0.1 s.
        self.assertTrue(self.wait_for(lambda: abs(self.state.pan - pan_f) < math.radians(3.0), 3.0),
                        'reported pan %.3f, face at %.3f' % (self.state.pan, pan_f))

        # Gone: after hold_position_time (2 s here) the head goes home.
        with self.camera.lock:
            self.camera.face = None
        time.sleep(1.0)
        self.assertAlmostEqual(self.state.pan, pan_f, delta=math.radians(3.0))   # still holding
        self.assertTrue(self.wait_for(self.near(0.0, 0.0, 0.01), 10.0), 'did not return home: %s' % self.state)

        # Disabled: a face appears but the tracker commands nothing.
        rospy.wait_for_service('face_tracker/enable', 5.0)
        self.assertTrue(rospy.ServiceProxy('face_tracker/enable', SetBool)(False).success)
        with self.lock:
            n = len(self.commands)
        with self.camera.lock:
            self.camera.face = face
        time.sleep(2.0)
        with self.lock:
            self.assertEqual(len(self.commands), n)
            self.assertAlmostEqual(self.state.pan, 0.0, delta=0.01)
        self.assertTrue(rospy.ServiceProxy('face_tracker/enable', SetBool)(True).success)
        self.assertTrue(self.wait_for(centred, 15.0), 're-enabled tracker did not centre the face')


if __name__ == '__main__':
    rospy.init_node('tracking_in_the_loop_check')
    rostest.rosrun('iana_camera_pan_tilt', 'tracking_in_the_loop', TrackingInTheLoop)
