"""Publishes joint_states from the simulated firmware's servo pulses (hardware-in-the-loop runs)."""
import math
import threading

import rospy
from sensor_msgs.msg import JointState

from iana_camera_pan_tilt.pulse_follower import PulseFollower, follow
from iana_camera_pan_tilt.servo_mapping import AxisMapping


class PulseFollowerNode:
    def __init__(self):
        self._path = rospy.get_param('~pulse_log')
        self._follower = PulseFollower(AxisMapping(-math.pi / 2, math.pi / 2, int(rospy.get_param('~pan_direction', 1))),
                                       AxisMapping(-math.pi / 2, math.pi / 2, int(rospy.get_param('~tilt_direction', 1))))
        self._pub = rospy.Publisher('joint_states', JointState, queue_size=10)
        threading.Thread(target=self._run, name='pulse_log', daemon=True).start()

    def _run(self):
        for line in follow(self._path, rospy.is_shutdown):
            if not self._follower.feed(line):
                continue
            js = JointState()
            js.header.stamp = rospy.Time.now()
            js.name = ['pan_joint', 'tilt_joint']
            js.position = [self._follower.angles['pan'], self._follower.angles['tilt']]
            self._pub.publish(js)
        if self._follower.bad_lines:
            rospy.logwarn('%d unreadable lines in %s' % (self._follower.bad_lines, self._path))


def main():
    rospy.init_node('servo_pulse_follower')
    PulseFollowerNode()
    rospy.spin()
