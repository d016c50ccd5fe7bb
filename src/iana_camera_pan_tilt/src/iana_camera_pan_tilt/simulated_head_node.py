"""Software head for simulation without firmware: the arduino_controller topic contract, HeadModel dynamics."""
import math

import rospy
from iana_msgs.msg import PanTilt
from sensor_msgs.msg import JointState

from iana_camera_pan_tilt.head_model import FRAME_SEC, HeadModel
from iana_camera_pan_tilt.servo_mapping import AxisMapping


class SimulatedHeadNode:
    def __init__(self):
        pan = AxisMapping(float(rospy.get_param('~pan_min', -math.pi / 2)), float(rospy.get_param('~pan_max', math.pi / 2)))
        tilt = AxisMapping(float(rospy.get_param('~tilt_min', -math.pi / 2)),
                           float(rospy.get_param('~tilt_max', math.pi / 2)))
        self._model = HeadModel(pan, tilt, float(rospy.get_param('~slew_rate', math.radians(100.0))),
                                (float(rospy.get_param('~initial_pan', 0.0)), float(rospy.get_param('~initial_tilt', 0.0))))
        self._report_every = max(1, int(round(rospy.get_param('~report_period_ms', 100) / 1000.0 / FRAME_SEC)))
        self._frames = 0
        self._last = None
        self._state_pub = rospy.Publisher('iana/camera/pan_tilt', PanTilt, queue_size=10)
        self._joint_pub = rospy.Publisher('joint_states', JointState, queue_size=10)
        rospy.Subscriber('iana/camera/set_pan_tilt', PanTilt, self._on_command, queue_size=1)
        rospy.Timer(rospy.Duration(FRAME_SEC), self._on_frame)

    def _on_command(self, msg):
        # rospy runs this and the timer in different threads; HeadModel's goal is one tuple
        # assignment, which the timer reads atomically.
        try:
            if self._model.set_goal(msg.pan, msg.tilt):
                rospy.logwarn_throttle(2.0, 'pan/tilt command (%.3f, %.3f) clamped to the limits' % (msg.pan, msg.tilt))
        except ValueError as e:
            rospy.logerr_throttle(2.0, 'ignoring pan/tilt command: %s' % e)

    def _on_frame(self, event):
        now = event.current_real
        dt = FRAME_SEC if self._last is None else (now - self._last).to_sec()
        self._last = now
        self._model.advance(dt)
        self._frames += 1
        if self._frames % self._report_every:
            return
        pan, tilt = self._model.current
        msg = PanTilt()
        msg.header.stamp = now
        msg.pan, msg.tilt = pan, tilt
        self._state_pub.publish(msg)
        js = JointState()
        js.header.stamp = now
        js.name = ['pan_joint', 'tilt_joint']
        js.position = [pan, tilt]
        self._joint_pub.publish(js)


def main():
    rospy.init_node('simulated_head')
    SimulatedHeadNode()
    rospy.spin()
