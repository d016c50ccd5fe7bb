"""ROS wrapper of ArduinoController: iana/camera/set_pan_tilt in, iana/camera/pan_tilt and joint_states out."""
import math
import threading

import rospy
from iana_msgs.msg import PanTilt
from sensor_msgs.msg import JointState

from iana_camera_pan_tilt.controller import ArduinoController, ControllerConfig
from iana_camera_pan_tilt.servo_mapping import AxisMapping


def load_config():
    d = ControllerConfig()
    return ControllerConfig(
        serial_port=rospy.get_param('~serial_port', d.serial_port),
        serial_baudrate=int(rospy.get_param('~serial_baudrate', d.serial_baudrate)),
        init_timeout_sec=float(rospy.get_param('~init_timeout_sec', d.init_timeout_sec)),
        write_timeout_sec=float(rospy.get_param('~write_timeout_sec', d.write_timeout_sec)),
        read_timeout_sec=float(rospy.get_param('~read_timeout_sec', d.read_timeout_sec)),
        retries=int(rospy.get_param('~retries', d.retries)),
        pan=AxisMapping(float(rospy.get_param('~pan_min', -math.pi / 2)), float(rospy.get_param('~pan_max', math.pi / 2)),
                        int(rospy.get_param('~pan_direction', 1))),
        tilt=AxisMapping(float(rospy.get_param('~tilt_min', -math.pi / 2)),
                         float(rospy.get_param('~tilt_max', math.pi / 2)), int(rospy.get_param('~tilt_direction', 1))),
        slew_rate=float(rospy.get_param('~slew_rate', d.slew_rate)),
        firmware_watchdog_ms=int(rospy.get_param('~firmware_watchdog_ms', d.firmware_watchdog_ms)),
        report_period_ms=int(rospy.get_param('~report_period_ms', d.report_period_ms)),
        keepalive_period_sec=float(rospy.get_param('~keepalive_period_sec', d.keepalive_period_sec)),
        reconnect_period_sec=float(rospy.get_param('~reconnect_period_sec', d.reconnect_period_sec)),
        initial_pan=float(rospy.get_param('~initial_pan', d.initial_pan)),
        initial_tilt=float(rospy.get_param('~initial_tilt', d.initial_tilt)),
    )


class ArduinoControllerNode:
    def __init__(self):
        self._cfg = load_config()
        self._state_pub = rospy.Publisher('iana/camera/pan_tilt', PanTilt, queue_size=10)
        # Off when servo_pulse_follower derives the joint states from the simulated servo pulses.
        self._joint_pub = (rospy.Publisher('joint_states', JointState, queue_size=10)
                           if rospy.get_param('~publish_joint_states', True) else None)
        self._ctrl = ArduinoController(self._cfg, self._publish_state, self._log)
        rospy.Subscriber('iana/camera/set_pan_tilt', PanTilt, self._on_command, queue_size=1)
        self._thread = threading.Thread(target=self._serial_loop, name='pan_tilt_serial', daemon=True)
        self._thread.start()

    @staticmethod
    def _log(level, msg):
        {'debug': rospy.logdebug, 'info': rospy.loginfo, 'warn': lambda m: rospy.logwarn_throttle(5.0, m),
         'error': lambda m: rospy.logerr_throttle(5.0, m)}[level](msg)

    def _on_command(self, msg):
        try:
            notes = self._ctrl.command(msg.pan, msg.tilt)
        except ValueError as e:
            rospy.logerr_throttle(2.0, 'ignoring pan/tilt command (%.3f, %.3f): %s' % (msg.pan, msg.tilt, e))
            return
        for note in notes:
            rospy.logwarn_throttle(2.0, 'pan/tilt command out of limits: ' + note)

    def _publish_state(self, head):
        now = rospy.Time.now()
        msg = PanTilt()
        msg.header.stamp = now
        msg.pan, msg.tilt = head.pan, head.tilt
        if head.watchdog:
            rospy.logwarn_throttle(5.0, 'pan/tilt firmware watchdog: it heard nothing from this node and holds position')
        self._state_pub.publish(msg)
        if self._joint_pub is None:
            return
        js = JointState()
        js.header.stamp = now
        js.name = ['pan_joint', 'tilt_joint']
        js.position = [head.pan, head.tilt]
        self._joint_pub.publish(js)

    def _serial_loop(self):
        while not rospy.is_shutdown():
            self._ctrl.spin_once()
        self._ctrl.close()


def main():
    rospy.init_node('arduino_controller')
    ArduinoControllerNode()
    rospy.spin()
