"""ROS wrapper of the Kobuki driver: serial link (pyserial), odometry, events, velocity commands."""
import math
import threading
import time

import rospy
import serial
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from iana_msgs.msg import BumperEvent, CliffEvent, SensorState, WheelDropEvent
from nav_msgs.msg import Odometry
from sensor_msgs.msg import BatteryState, JointState
from std_msgs.msg import Bool, Empty

from iana_kobuki import protocol as p
from iana_kobuki.odometry import KobukiOdometry
from iana_kobuki.smoother import CommandWatchdog, SmootherConfig, VelocitySmoother

# (bit in CoreSensors, iana_msgs constant) in the order kobuki_driver's event manager reports them
BUMPERS = ((0x01, BumperEvent.RIGHT), (0x02, BumperEvent.CENTER), (0x04, BumperEvent.LEFT))
CLIFFS = ((0x01, CliffEvent.RIGHT), (0x02, CliffEvent.CENTER), (0x04, CliffEvent.LEFT))
WHEELS = ((0x01, WheelDropEvent.RIGHT), (0x02, WheelDropEvent.LEFT))


class KobukiNode:
    def __init__(self):
        g = lambda n, d: rospy.get_param('~' + n, d)   # noqa: E731
        self.port = g('device_port', '/dev/kobuki')
        self.odom_frame = g('odom_frame', 'odom')
        self.base_frame = g('base_frame', 'base_footprint')
        self.publish_tf = g('publish_tf', True)
        self.reconnect_period = g('reconnect_period', 1.0)
        self.feedback_timeout = g('feedback_timeout', 0.5)
        self.watchdog = CommandWatchdog(g('cmd_vel_timeout', 0.6))
        self.smoother = VelocitySmoother(SmootherConfig(
            max_linear=g('max_linear_velocity', 0.7), max_angular=g('max_angular_velocity', math.pi),
            accel_linear=g('linear_acceleration', 0.5), decel_linear=g('linear_deceleration', 0.6),
            accel_angular=g('angular_acceleration', 3.5), decel_angular=g('angular_deceleration', 4.2),
            limit_acceleration=g('acceleration_limiter', False)))
        self.odometry = KobukiOdometry(g('use_imu_heading', True))
        self.pose_var = g('pose_variance', [0.1, 0.1, 0.05])
        self.motor_enabled = True
        self.lock = threading.Lock()
        self.link = None
        self.finder = p.PacketFinder()
        self.last_feedback = None
        self.last_step = None
        self.versions_known = False
        self.previous = None   # last CoreSensors, for change events
        self.packets = 0
        self.reported_errors = (0, 0)

        self.odom_pub = rospy.Publisher('odom', Odometry, queue_size=10)
        self.joint_pub = rospy.Publisher('joint_states', JointState, queue_size=10)
        self.bumper_pub = rospy.Publisher('mobile_base/events/bumper', BumperEvent, queue_size=10)
        self.cliff_pub = rospy.Publisher('mobile_base/events/cliff', CliffEvent, queue_size=10)
        self.wheel_pub = rospy.Publisher('mobile_base/events/wheel_drop', WheelDropEvent, queue_size=10)
        self.battery_pub = rospy.Publisher('mobile_base/sensors/battery', BatteryState, queue_size=2)
        self.core_pub = rospy.Publisher('mobile_base/sensors/core', SensorState, queue_size=10)
        self.tf = tf2_ros.TransformBroadcaster()
        rospy.Subscriber('mobile_base/commands/velocity', Twist, self.on_velocity, queue_size=5)
        rospy.Subscriber('mobile_base/commands/motor_power', Bool, self.on_motor_power, queue_size=2)
        rospy.Subscriber('mobile_base/commands/reset_odometry', Empty, self.on_reset, queue_size=2)

    # ------------------------------------------------------------ callbacks
    def on_velocity(self, msg):
        with self.lock:
            ok = self.watchdog.set(msg.linear.x, msg.angular.z, time.monotonic())
        if not ok:
            rospy.logerr_throttle(5.0, 'non-finite velocity command (%s, %s): stopping' % (msg.linear.x, msg.angular.z))

    def on_motor_power(self, msg):
        with self.lock:
            self.motor_enabled = bool(msg.data)
            if not self.motor_enabled:
                self.smoother.reset()
        rospy.loginfo('motors %s', 'enabled' if msg.data else 'disabled')

    def on_reset(self, _msg):
        with self.lock:
            self.odometry.reset()

    # ------------------------------------------------------------ link
    def connect(self):
        try:
            self.link = serial.Serial(self.port, 115200, bytesize=8, parity='N', stopbits=1, timeout=0.05)
        except (serial.SerialException, OSError) as e:
            rospy.logwarn_throttle(10.0, 'cannot open %s: %s (retrying every %.1f s)' % (self.port, e, self.reconnect_period))
            self.link = None
            return False
        self.finder = p.PacketFinder()
        self.last_feedback = time.monotonic()
        self.versions_known = False
        self.smoother.reset()
        rospy.loginfo('Kobuki connected on %s', self.port)
        return True

    def disconnect(self, reason):
        rospy.logerr('Kobuki link %s lost: %s; reconnecting', self.port, reason)
        try:
            # if only the feedback died, the base may still hear us: leave it stopped
            self.link.write(p.frame(p.base_control(0, 0)))
            self.link.close()
        except Exception:   # noqa: BLE001 — the port is already gone; closing is best effort
            pass
        self.link = None
        with self.lock:
            self.odometry.rebaseline()   # counters may restart after a power cycle

    def spin(self):
        while not rospy.is_shutdown():
            if self.link is None and not self.connect():
                time.sleep(self.reconnect_period)
                continue
            try:
                data = self.link.read(max(1, self.link.in_waiting))
            except (serial.SerialException, OSError) as e:
                self.disconnect(e)
                continue
            now = time.monotonic()
            for payload in self.finder.feed(data):
                self.last_feedback = now
                self.handle(p.decode_feedback(payload), now)
            if self.link is not None and now - self.last_feedback > self.feedback_timeout:
                self.disconnect('no valid feedback for %.1f s' % (now - self.last_feedback))
            self.report_errors()

    def report_errors(self):
        st = self.finder.stats
        errors = (st.checksum_errors, st.skipped_bytes)
        if errors != self.reported_errors:
            rospy.logwarn_throttle(5.0, 'Kobuki link: %d checksum errors, %d bytes skipped, %d packets'
                                   % (st.checksum_errors, st.skipped_bytes, st.packets))
            self.reported_errors = errors

    def send(self, payload):
        if self.link is None:
            return
        try:
            self.link.write(p.frame(payload))
        except (serial.SerialException, OSError) as e:
            self.disconnect(e)

    # ------------------------------------------------------------ feedback
    def handle(self, fb, now):
        if fb.malformed or fb.unknown_ids:
            rospy.logwarn_throttle(10.0, 'Kobuki feedback: %d malformed sub-payloads, unknown ids %s'
                                   % (fb.malformed, fb.unknown_ids))
        if fb.firmware_version is not None:
            if fb.firmware_version.major != 1:
                rospy.logerr_throttle(10.0, 'Kobuki firmware %s: only 1.x is supported' % fb.firmware_version)
            rospy.loginfo_once('Kobuki firmware %s' % fb.firmware_version)
        if fb.hardware_version is not None:
            rospy.loginfo_once('Kobuki hardware %s' % fb.hardware_version)
        if fb.udid is not None:
            self.versions_known = True
        if fb.core is None:
            return
        self.packets += 1
        stamp = rospy.Time.now()
        with self.lock:
            s = self.odometry.update(fb.core, fb.inertial)
            target = self.watchdog.command(now) if self.motor_enabled else (0.0, 0.0)
            dt = 0.02 if self.last_step is None else now - self.last_step
            self.last_step = now
            v, w = self.smoother.step(target[0], target[1], dt)
        # kobuki_driver paces its commands by the feedback: one BaseControl per valid packet
        out = p.base_control(*p.velocity_to_base_control(v, w))
        if not self.versions_known:
            out += p.request_extra()
        self.send(out)
        self.publish_odom(s, stamp)
        self.publish_events(fb.core, fb.cliff)
        if self.core_pub.get_num_connections():   # kobuki_node too publishes it only while subscribed
            self.publish_core(fb, stamp)
        if self.packets % 50 == 1:
            self.publish_battery(fb.core, stamp)

    def publish_odom(self, s, stamp):
        q = (0.0, 0.0, math.sin(s.yaw / 2.0), math.cos(s.yaw / 2.0))
        o = Odometry()
        o.header.stamp = stamp
        o.header.frame_id = self.odom_frame
        o.child_frame_id = self.base_frame
        o.pose.pose.position.x, o.pose.pose.position.y = s.x, s.y
        o.pose.pose.orientation.z, o.pose.pose.orientation.w = q[2], q[3]
        cov = [0.0] * 36
        cov[0], cov[7], cov[35] = self.pose_var
        cov[14] = cov[21] = cov[28] = 1e10   # z, roll, pitch: not measured
        o.pose.covariance = cov
        o.twist.twist.linear.x = s.v
        o.twist.twist.angular.z = s.w
        o.twist.covariance = cov
        self.odom_pub.publish(o)
        js = JointState()
        js.header.stamp = stamp
        js.name = ['wheel_left_joint', 'wheel_right_joint']
        js.position = [s.left_angle, s.right_angle]
        self.joint_pub.publish(js)
        if self.publish_tf:
            t = TransformStamped()
            t.header.stamp = stamp
            t.header.frame_id = self.odom_frame
            t.child_frame_id = self.base_frame
            t.transform.translation.x, t.transform.translation.y = s.x, s.y
            t.transform.rotation.z, t.transform.rotation.w = q[2], q[3]
            self.tf.sendTransform(t)

    def publish_events(self, core, cliff):
        prev = self.previous
        self.previous = core
        bottom = {CliffEvent.RIGHT: 0, CliffEvent.CENTER: 0, CliffEvent.LEFT: 0}
        if cliff is not None:
            bottom = {CliffEvent.RIGHT: cliff.right, CliffEvent.CENTER: cliff.centre, CliffEvent.LEFT: cliff.left}
        for bit, which in BUMPERS:
            if prev is None or (prev.bumper ^ core.bumper) & bit:
                self.bumper_pub.publish(BumperEvent(bumper=which, state=int(bool(core.bumper & bit))))
        for bit, which in CLIFFS:
            if prev is None or (prev.cliff ^ core.cliff) & bit:
                self.cliff_pub.publish(CliffEvent(sensor=which, state=int(bool(core.cliff & bit)), bottom=bottom[which]))
        for bit, which in WHEELS:
            if prev is None or (prev.wheel_drop ^ core.wheel_drop) & bit:
                self.wheel_pub.publish(WheelDropEvent(wheel=which, state=int(bool(core.wheel_drop & bit))))

    def publish_core(self, fb, stamp):
        c = fb.core
        m = SensorState(time_stamp=c.time_stamp, bumper=c.bumper, wheel_drop=c.wheel_drop, cliff=c.cliff,
                        left_encoder=c.left_encoder, right_encoder=c.right_encoder, left_pwm=c.left_pwm,
                        right_pwm=c.right_pwm, buttons=c.buttons, charger=c.charger, battery=c.battery,
                        over_current=c.over_current)
        m.header.stamp = stamp
        if fb.cliff is not None:
            m.bottom = [fb.cliff.right, fb.cliff.centre, fb.cliff.left]
        if fb.current is not None:
            m.current = [fb.current.left, fb.current.right]
        self.core_pub.publish(m)

    def publish_battery(self, core, stamp):
        b = BatteryState()
        b.header.stamp = stamp
        b.voltage = core.battery * 0.1
        b.present = True
        b.power_supply_technology = BatteryState.POWER_SUPPLY_TECHNOLOGY_LION
        charging = core.charger & 0x0F
        b.power_supply_status = (BatteryState.POWER_SUPPLY_STATUS_CHARGING if charging == 6
                                 else BatteryState.POWER_SUPPLY_STATUS_FULL if charging == 2
                                 else BatteryState.POWER_SUPPLY_STATUS_DISCHARGING)
        # kobuki_driver battery.cpp: 16.5 V full, 13.2 V dangerous
        b.percentage = max(0.0, min(1.0, (b.voltage - 13.2) / (16.5 - 13.2)))
        b.current = b.charge = b.capacity = b.design_capacity = float('nan')
        self.battery_pub.publish(b)


def main():
    rospy.init_node('kobuki_node')
    node = KobukiNode()
    node.spin()
