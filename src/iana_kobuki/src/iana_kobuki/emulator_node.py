"""ROS wrapper of the Kobuki emulator: the pty device, its ground truth and fault injection; with
~external_physics the simulator moves the base (hardware in the loop: walls, contacts, bumpers)."""
import math

import rospy
from geometry_msgs.msg import PoseStamped, Twist
from iana_msgs.msg import BumperEvent
from std_msgs.msg import String

# CoreSensors bumper bits (kobuki_driver's layout) of the simulator's bumper events
BUMPER_BITS = {BumperEvent.RIGHT: 0x01, BumperEvent.CENTER: 0x02, BumperEvent.LEFT: 0x04}

from iana_sim.odometry import OdometryConfig

from iana_kobuki.emulator import KobukiEmulator


class EmulatorNode:
    def __init__(self):
        self.emu = KobukiEmulator(rospy.get_param('~device_link', '/tmp/iana_kobuki'),
                                  seed=rospy.get_param('~seed', 0),
                                  gyro_noise_deg=rospy.get_param('~gyro_noise', 0.05),
                                  odometry_noise=OdometryConfig(
                                      wheel_slip_std=rospy.get_param('~wheel_slip_std', 0.0),
                                      gyro_drift_per_revolution=rospy.get_param('~gyro_drift_per_revolution', 0.0),
                                      gyro_noise_density=rospy.get_param('~gyro_noise_density', 0.0)))
        self.frame = rospy.get_param('~frame_id', 'odom')
        self.pose_pub = rospy.Publisher('kobuki_emulator/ground_truth/pose', PoseStamped, queue_size=10)
        rospy.Subscriber('kobuki_emulator/fault', String, self.on_fault, queue_size=10)
        if rospy.get_param('~external_physics', False):
            # remapped by the launch file onto the simulator's namespace
            self.cmd_pub = rospy.Publisher('physics/cmd_vel', Twist, queue_size=2)
            self.last_truth = None
            rospy.Subscriber('physics/ground_truth/pose', PoseStamped, self.on_truth, queue_size=10)
            rospy.Subscriber('physics/events/bumper', BumperEvent, self.on_bumper, queue_size=10)
            rospy.Timer(rospy.Duration(0.02), self.forward_command)   # the base's 50 Hz control loop
        self.emu.start()
        rospy.on_shutdown(self.emu.stop)
        rospy.Timer(rospy.Duration(0.05), self.publish)

    def forward_command(self, _event):
        v, w = self.emu.commanded_velocity()
        t = Twist()
        t.linear.x, t.angular.z = v, w
        try:
            self.cmd_pub.publish(t)
        except rospy.ROSException:   # a timer tick during shutdown
            pass

    def on_truth(self, msg):
        q = msg.pose.orientation
        x, y, yaw = msg.pose.position.x, msg.pose.position.y, 2.0 * math.atan2(q.z, q.w)
        if not all(math.isfinite(v) for v in (x, y, yaw)):
            rospy.logerr_throttle(5.0, 'non-finite ground-truth pose from the simulator: ignored')
            return
        t = msg.header.stamp.to_sec()
        dt = None if self.last_truth is None else t - self.last_truth
        self.last_truth = t
        self.emu.set_true_pose(x, y, yaw, dt if dt and dt > 0 else None)

    def on_bumper(self, msg):
        bit = BUMPER_BITS.get(msg.bumper)
        if bit is None:
            rospy.logerr_throttle(5.0, 'bumper event with unknown bumper %d: ignored' % msg.bumper)
            return
        self.emu.bumper = (self.emu.bumper | bit) if msg.state == BumperEvent.PRESSED else (self.emu.bumper & ~bit)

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
        try:
            self.pose_pub.publish(m)
        except rospy.ROSException:   # a timer tick during shutdown
            pass


def main():
    rospy.init_node('kobuki_emulator')
    EmulatorNode()
    rospy.spin()
