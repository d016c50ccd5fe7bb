"""ROS wrapper of the RPLidar emulator: the pty device, fault injection, optionally following a pose."""
import math

import rospy
from geometry_msgs.msg import PoseStamped
from std_msgs.msg import String

from iana_rplidar.emulator import RplidarEmulator


class EmulatorNode:
    def __init__(self):
        pose = rospy.get_param('~pose', [])
        self.emu = RplidarEmulator(rospy.get_param('~device_link', '/tmp/iana_rplidar'),
                                   world=rospy.get_param('~world', 'test_room'),
                                   pose=tuple(pose) if len(pose) == 3 else None,
                                   rate_hz=rospy.get_param('~rate', 5.5), seed=rospy.get_param('~seed', 0),
                                   noise_fraction=rospy.get_param('~noise_fraction', 0.005),
                                   range_max=rospy.get_param('~range_max', 12.0),
                                   dead_angle_center=rospy.get_param('~dead_angle_center', math.pi),
                                   dead_angle_width=rospy.get_param('~dead_angle_width', 0.0),
                                   dropout_probability=rospy.get_param('~dropout_probability', 0.0))
        rospy.Subscriber('rplidar_emulator/fault', String, self.on_fault, queue_size=10)
        follow = rospy.get_param('~follow_pose_topic', '')
        if follow:
            # e.g. the Kobuki emulator's ground truth, relative to its start = the world's start pose
            rospy.Subscriber(follow, PoseStamped, self.on_pose, queue_size=1)
        self.emu.start()
        rospy.on_shutdown(self.emu.stop)

    def on_pose(self, msg):
        q = msg.pose.orientation
        yaw = 2.0 * math.atan2(q.z, q.w)
        if not all(math.isfinite(v) for v in (msg.pose.position.x, msg.pose.position.y, yaw)):
            rospy.logerr_throttle(5.0, 'non-finite pose on the followed topic: ignored')
            return
        self.emu.set_pose_from_start(msg.pose.position.x, msg.pose.position.y, yaw)

    def on_fault(self, msg):
        """'garbage N' | 'stall 1|0' | 'protection_stop 0' | 'disconnect SECONDS'"""
        try:
            kind, value = msg.data.split()
            if kind == 'garbage':
                self.emu.inject_garbage(int(value))
            elif kind == 'stall':
                self.emu.stall(bool(int(value)))
            elif kind == 'protection_stop':
                self.emu.protection_stop()
            elif kind == 'disconnect':
                self.emu.disconnect(float(value))
            else:
                raise ValueError('unknown fault')
        except ValueError as e:
            rospy.logerr("bad fault '%s' (%s); expected e.g. 'garbage 30', 'stall 1', 'disconnect 2.0'", msg.data, e)
            return
        rospy.loginfo('injecting fault: %s', msg.data)


def main():
    rospy.init_node('rplidar_emulator')
    EmulatorNode()
    rospy.spin()
