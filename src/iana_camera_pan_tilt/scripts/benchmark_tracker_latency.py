#!/usr/bin/env python3
"""Face tracker latency: from a FaceBoundingBoxes message to the first head command it causes, and
to the command reaching the new target (rate limit included). Prints figures; asserts nothing.
Run: nice roslaunch iana_camera_pan_tilt benchmark_tracker_latency.launch
"""
import math
import statistics
import threading
import time

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from iana_msgs.msg import FaceBoundingBox, FaceBoundingBoxes, PanTilt
from sensor_msgs.msg import CameraInfo

FX, W, H = 600.0, 1280, 720


def main():
    rospy.init_node('benchmark_tracker_latency')
    lock = threading.Lock()
    commands = []

    def on_command(msg):
        with lock:
            commands.append((time.monotonic(), msg.pan))

    rospy.Subscriber('iana/camera/set_pan_tilt', PanTilt, on_command)
    # The head held still at 0/0: optical frame of the URDF (rpy -pi/2 0 -pi/2) as a static transform.
    head = TransformStamped()
    head.header.stamp = rospy.Time.now()
    head.header.frame_id = 'pan_tilt_base'
    head.child_frame_id = 'wide_camera_optical_frame'
    head.transform.rotation.x, head.transform.rotation.y = -0.5, 0.5
    head.transform.rotation.z, head.transform.rotation.w = -0.5, 0.5
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    broadcaster.sendTransform(head)
    info_pub = rospy.Publisher('wide_camera/camera_info', CameraInfo, queue_size=1, latch=True)
    face_pub = rospy.Publisher('iana/faces_detected', FaceBoundingBoxes, queue_size=1)
    info = CameraInfo(width=W, height=H)
    info.K = [FX, 0, W / 2.0, 0, FX, H / 2.0, 0, 0, 1]
    info_pub.publish(info)
    deadline = time.monotonic() + 20
    while face_pub.get_num_connections() == 0 and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)
    first, settle = [], []
    n = int(rospy.get_param('~trials', 40))
    for i in range(n):
        angle = math.radians(10.0 if i % 2 else -10.0)   # 20° jumps: far outside the dead band
        u = W / 2.0 - FX * math.tan(angle)
        msg = FaceBoundingBoxes(image_width=W, image_height=H)
        msg.header.stamp = rospy.Time.now()
        msg.header.frame_id = 'wide_camera_optical_frame'
        msg.faces = [FaceBoundingBox(x_min=int(u) - 30, y_min=330, x_max=int(u) + 30, y_max=390, confidence=1.0)]
        with lock:
            del commands[:]
        t0 = time.monotonic()
        face_pub.publish(msg)
        time.sleep(0.8)
        with lock:
            got = list(commands)
        if not got:
            continue
        first.append(got[0][0] - t0)
        done = [t for t, pan in got if abs(pan - angle) < math.radians(0.5)]
        if done:
            settle.append(done[0] - t0)
    ms = lambda v: '%.1f' % (1000.0 * v)
    print('face -> first command: n=%d median %s ms, p95 %s ms, max %s ms' % (
        len(first), ms(statistics.median(first)), ms(sorted(first)[int(0.95 * (len(first) - 1))]), ms(max(first))))
    print('face -> command at the new target (20 deg at max_rate): n=%d median %s ms, max %s ms' % (
        len(settle), ms(statistics.median(settle)), ms(max(settle))))


if __name__ == '__main__':
    main()
