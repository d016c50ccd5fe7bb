"""ROS wrapper of the Kobuki emulator: the pty device, its ground truth and fault injection."""
import math

import rospy
from geometry_msgs.msg import PoseStamped
from std_msgs.msg import String

from iana_kobuki.emulator import KobukiEmulator


class EmulatorNode:
    def __init__(self):
        self.emu = KobukiEmulator(rospy.get_param('~device_link', '/tmp/iana_kobuki'),
                                  seed=rospy.get_param('~seed', 0),
                                  gyro_noise_deg=rospy.get_param('~gyro_noise', 0.05))
        self.frame = rospy.get_param('~frame_id', 'odom')
        self.pose_pub = rospy.Publisher('kobuki_emulator/ground_truth/pose', PoseStamped, queue_size=10)
        rospy.Subscriber('kobuki_emulator/fault', String, self.on_fault, queue_size=10)
        self.emu.start()
        rospy.on_shutdown(self.emu.stop)
        rospy.Timer(rospy.Duration(0.05), self.publish)

    def on_fault(self, msg):
        """'checksum N' | 'drop N' | 'disconnect SECONDS' | 'bumper BITS' | 'cliff BITS' | 'wheel_drop BITS'"""
        try:
            kind, value = msg.data.split()
            if kind == 'checksum':
                self.emu.corrupt_checksums(int(value))
            elif kind == 'drop':
                self.emu.drop_bytes(int(value))
            elif kind == 'disconnect':
                self.emu.disconnect(float(value))
            elif kind in ('bumper', 'cliff', 'wheel_drop'):
                setattr(self.emu, kind, int(value, 0) & 0xFF)
            else:
                raise ValueError('unknown fault')
        except ValueError as e:
            rospy.logerr("bad fault '%s' (%s); expected e.g. 'checksum 3', 'drop 10', 'disconnect 2.0'", msg.data, e)
            return
        rospy.loginfo('injecting fault: %s', msg.data)

    def publish(self, _event):
        pose = self.emu.pose
        m = PoseStamped()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = self.frame
        m.pose.position.x, m.pose.position.y = pose.x, pose.y
        m.pose.orientation.z, m.pose.orientation.w = math.sin(pose.yaw / 2.0), math.cos(pose.yaw / 2.0)
        self.pose_pub.publish(m)


def main():
    rospy.init_node('kobuki_emulator')
    EmulatorNode()
    rospy.spin()
