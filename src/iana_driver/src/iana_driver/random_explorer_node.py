"""random_explorer_node: the Random Explorer behind the action `iana/driver/explore_random`.

It publishes velocity only while a goal is active, so whoever holds the base (iana_navigation decides)
is never overridden by an idle explorer.
"""
import math
import threading

import actionlib
import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import Float32

import iana_msgs.msg as msg
from iana_driver.random_explorer import HALTED, RandomExplorer, RandomExplorerConfig
from iana_driver.ros_params import load_dataclass


def _yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class RandomExplorerNode:
    def __init__(self):
        self.config = load_dataclass(RandomExplorerConfig)
        self.config.validate()
        self.rate = float(rospy.get_param("~rate", 10.0))
        self.halt_abort_time = float(rospy.get_param("~halt_abort_time", 5.0))
        self.lock = threading.Lock()
        self.explorer = None
        self.yaw = None
        self.last_yaw = None
        self.pub = rospy.Publisher("mobile_base/commands/velocity", Twist, queue_size=1)
        rospy.Subscriber("iana/collision_detector/collision_ahead", Float32, self.on_distance, queue_size=1)
        rospy.Subscriber("mobile_base/events/bumper", msg.BumperEvent, self.on_bumper, queue_size=10)
        rospy.Subscriber("mobile_base/events/cliff", msg.CliffEvent, self.on_cliff, queue_size=10)
        rospy.Subscriber("mobile_base/events/wheel_drop", msg.WheelDropEvent, self.on_drop, queue_size=10)
        rospy.Subscriber("odom", Odometry, self.on_odom, queue_size=1)
        # Sensor state outlives goals: a bumper pressed before the goal arrives still counts.
        self.sensors = RandomExplorer(self.config)
        self.server = actionlib.SimpleActionServer("iana/driver/explore_random", msg.ExploreRandomAction,
                                                   execute_cb=self.execute, auto_start=False)
        self.server.start()

    def on_distance(self, m):
        with self.lock:
            if not self.sensors.set_min_distance(m.data):
                rospy.logwarn_throttle(5.0, "random_explorer: ignoring NaN collision_ahead distance")

    def on_bumper(self, m):
        with self.lock:
            self.sensors.set_bumper(m.bumper, m.state == msg.BumperEvent.PRESSED)

    def on_cliff(self, m):
        with self.lock:
            # The thesis' code compared the sensor id with CLIFF, so cliffs were never seen; state is meant.
            self.sensors.set_cliff(m.sensor, m.state == msg.CliffEvent.CLIFF)

    def on_drop(self, m):
        with self.lock:
            self.sensors.set_wheel_drop(m.wheel, m.state == msg.WheelDropEvent.DROPPED)

    def on_odom(self, m):
        y = _yaw(m.pose.pose.orientation)
        if math.isfinite(y):
            with self.lock:
                self.yaw = y

    def _stop(self):
        self.pub.publish(Twist())

    def execute(self, goal):
        allowance = goal.time_allowance.to_sec()
        result = msg.ExploreRandomResult()
        if not math.isfinite(allowance) or allowance < 0:
            result.error_code, result.error_message = result.INVALID_GOAL, "time_allowance must be >= 0"
            self.server.set_aborted(result, result.error_message)
            return
        with self.lock:
            ex = RandomExplorer(self.config)
            ex.min_distance = self.sensors.min_distance
            ex.bumpers, ex.cliffs, ex.drops = self.sensors.bumpers, self.sensors.cliffs, self.sensors.drops
            self.last_yaw = self.yaw
        start = rospy.Time.now()
        last = start
        halted_since = None
        rate = rospy.Rate(self.rate)
        while not rospy.is_shutdown():
            if self.server.is_preempt_requested():
                self._stop()
                result.error_code, result.distance_traveled = result.PREEMPTED, ex.distance_traveled
                result.error_message = "cancelled"
                self.server.set_preempted(result, "cancelled")
                return
            now = rospy.Time.now()
            if allowance > 0 and (now - start).to_sec() >= allowance:
                break
            dt = (now - last).to_sec()
            last = now
            with self.lock:
                yaw_change = None
                if self.yaw is not None and self.last_yaw is not None:
                    yaw_change = math.atan2(math.sin(self.yaw - self.last_yaw), math.cos(self.yaw - self.last_yaw))
                self.last_yaw = self.yaw
                v, w = ex.step(dt, yaw_change) if dt > 0 else (ex.v, ex.w)
            if ex.state == HALTED:
                halted_since = halted_since or now
                if (now - halted_since).to_sec() > self.halt_abort_time:
                    self._stop()
                    result.error_code, result.error_message = result.STUCK, "a wheel dropped: robot halted"
                    result.distance_traveled = ex.distance_traveled
                    self.server.set_aborted(result, result.error_message)
                    return
            else:
                halted_since = None
            t = Twist()
            t.linear.x, t.angular.z = v, w
            self.pub.publish(t)
            self.server.publish_feedback(msg.ExploreRandomFeedback(distance_traveled=ex.distance_traveled,
                                                                   state=ex.state))
            rate.sleep()
        self._stop()
        result.error_code, result.error_message = result.TIMEOUT, "time allowance used up"
        result.distance_traveled = ex.distance_traveled
        self.server.set_succeeded(result, result.error_message)


def main():
    rospy.init_node("random_explorer")
    try:
        RandomExplorerNode()
    except ValueError as e:
        rospy.logfatal("random_explorer: bad parameters: %s", e)
        raise SystemExit(1)
    rospy.spin()
