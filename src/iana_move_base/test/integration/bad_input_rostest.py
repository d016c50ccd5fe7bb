#!/usr/bin/env python3
"""move_base without a simulator: waits for a map and says so, rejects bad goals with reasons, serves
make_plan / clear_costmaps, publishes costmaps and a plan, stops the robot when the lidar goes silent, and
keeps what a bumper felt in its costmaps although the lidar sees nothing there."""
import math
import threading
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from iana_msgs.msg import BumperEvent
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from nav_msgs.srv import GetPlan
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Empty


def goal(x, y, frame='map', qw=1.0):
    g = MoveBaseGoal()
    g.target_pose.header.frame_id = frame
    g.target_pose.pose.position.x = x
    g.target_pose.pose.position.y = y
    g.target_pose.pose.orientation.w = qw
    return g


def transform(parent, child, x=0.0, yaw=0.0):
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id = parent
    t.child_frame_id = child
    t.transform.translation.x = x
    t.transform.rotation.z = math.sin(yaw / 2)
    t.transform.rotation.w = math.cos(yaw / 2)
    return t


class BadInput(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.cmds = []
        self.global_costmap = None
        self.plan = None
        self.scanning = False
        rospy.Subscriber('mobile_base/commands/velocity', Twist, self.on_cmd)
        rospy.Subscriber('move_base/global_costmap/costmap', OccupancyGrid, self.on_costmap)
        rospy.Subscriber('move_base/global_plan', Path, self.on_plan)
        self.map_pub = rospy.Publisher('map', OccupancyGrid, queue_size=1, latch=True)
        self.scan_pub = rospy.Publisher('scan', LaserScan, queue_size=1)
        self.tf = tf2_ros.StaticTransformBroadcaster()
        # odom -> base_footprint is static here: the robot stands at the origin, yawed 0.
        self.tf.sendTransform([transform('map', 'odom'), transform('odom', 'base_footprint'),
                               transform('base_footprint', 'laser', yaw=math.pi)])
        self.timer = rospy.Timer(rospy.Duration(1.0 / 7.0), self.publish_scan)
        self.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        self.assertTrue(self.client.wait_for_server(rospy.Duration(30.0)))

    def on_cmd(self, msg):
        with self.lock:
            self.cmds.append((rospy.Time.now(), msg.linear.x, msg.angular.z))

    def on_costmap(self, msg):
        self.global_costmap = msg

    def on_plan(self, msg):
        self.plan = msg

    def publish_scan(self, _):
        if not self.scanning:
            return
        s = LaserScan()
        s.header.stamp = rospy.Time.now()
        s.header.frame_id = 'laser'
        s.angle_min = -math.pi
        s.angle_increment = math.radians(1.0)
        s.angle_max = s.angle_min + 359 * s.angle_increment
        s.range_min, s.range_max = 0.15, 6.0
        s.ranges = [float('inf')] * 360
        self.scan_pub.publish(s)

    def publish_map(self):
        m = OccupancyGrid()
        m.header.frame_id = 'map'
        m.info.resolution = 0.05
        m.info.width = m.info.height = 200  # 10 m x 10 m from (-5, -5)
        m.info.origin.position.x = m.info.origin.position.y = -5.0
        m.info.origin.orientation.w = 1.0
        data = [0] * (200 * 200)
        for i in range(200):  # border walls
            for j in (0, 199):
                data[j * 200 + i] = data[i * 200 + j] = 100
        for y in range(80, 120):  # a 2 m x 2 m block centred on (3, 0)
            for x in range(150, 190):
                data[y * 200 + x] = 100
        m.data = data
        self.map_pub.publish(m)

    def result_of(self, g, timeout=10.0):
        self.client.send_goal(g)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout)))
        return self.client.get_state(), self.client.get_goal_status_text()

    def test_bad_input_sequence(self):
        # 1. No map yet: the goal waits (ACTIVE), then is aborted with the reason.
        self.client.send_goal(goal(1.0, 0.0))
        rospy.sleep(1.5)
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(15.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn('no map', self.client.get_goal_status_text())

        self.publish_map()
        self.scanning = True
        rospy.sleep(1.0)
        # 2. Malformed and impossible goals: aborted at once with a reason.
        for g, reason in [(goal(float('nan'), 0.0), 'not finite'),
                          (goal(1.0, 0.0, qw=0.0), 'unit quaternion'),
                          (goal(1.0, 0.0, frame=''), 'empty frame_id'),
                          (goal(1.0, 0.0, frame='nowhere'), 'cannot transform'),
                          (goal(20.0, 0.0), 'outside the map'),
                          (goal(3.0, 0.0), 'in an obstacle')]:
            state, text = self.result_of(g)
            self.assertEqual(state, GoalStatus.ABORTED, reason)
            self.assertIn(reason, text)

        # 3. Services.
        rospy.wait_for_service('move_base/make_plan', 5.0)
        make_plan = rospy.ServiceProxy('move_base/make_plan', GetPlan)
        start, target = PoseStamped(), PoseStamped()
        target.header.frame_id = 'map'
        target.pose.position.x = 4.0
        target.pose.position.y = 2.0
        target.pose.orientation.w = 1.0
        plan = make_plan(start, target, 0.0).plan
        self.assertGreater(len(plan.poses), 10)
        self.assertAlmostEqual(plan.poses[-1].pose.position.x, 4.0, places=3)
        target.pose.position.x = 3.0
        target.pose.position.y = 0.0
        self.assertEqual(len(make_plan(start, target, 0.0).plan.poses), 0)  # in the block
        self.assertGreater(len(make_plan(start, target, 1.2).plan.poses), 0)  # tolerance reaches free space
        rospy.wait_for_service('move_base/clear_costmaps', 5.0)
        rospy.ServiceProxy('move_base/clear_costmaps', Empty)()

        # 4. A valid goal: a plan is published and the robot is driven.
        self.client.send_goal(goal(-3.0, 2.0))
        deadline = rospy.Time.now() + rospy.Duration(10.0)
        while rospy.Time.now() < deadline:
            with self.lock:
                if any(abs(v) > 1e-3 or abs(w) > 1e-3 for _, v, w in self.cmds):
                    break
            rospy.sleep(0.1)
        with self.lock:
            self.assertTrue(any(abs(v) > 1e-3 or abs(w) > 1e-3 for _, v, w in self.cmds), 'robot never commanded')
        self.assertIsNotNone(self.plan)
        self.assertGreater(len(self.plan.poses), 10)
        # The global costmap is published at 0.5 Hz: wait for one instead of asserting at once.
        self.assertTrue(self.wait_for_costmap(lambda m: True), 'no global costmap published')
        self.assertEqual(self.global_costmap.info.width, 200)
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE)

        # 5. The lidar stops: zero velocity within a second, abort after scan_abort_timeout.
        self.scanning = False
        stopped_at = rospy.Time.now()
        rospy.sleep(1.2)
        with self.lock:
            late = [(v, w) for t, v, w in self.cmds if t > stopped_at + rospy.Duration(0.8)]
        self.assertTrue(late, 'no command after the lidar stopped')
        self.assertTrue(all(v == 0.0 and w == 0.0 for v, w in late), late)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn('no laser scan', self.client.get_goal_status_text())

        # 6. Cancel is reported as PREEMPTED.
        self.scanning = True
        rospy.sleep(0.5)
        self.client.send_goal(goal(-3.0, -2.0))
        rospy.sleep(1.0)
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(5.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)

    def wait_for_costmap(self, predicate, timeout=8.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < deadline:
            m = self.global_costmap
            if m is not None and predicate(m):
                return True
            rospy.sleep(0.2)
        return False

    def test_bumper_contact_stays_in_the_costmap_until_cleared(self):
        # Runs after test_bad_input_sequence (alphabetical): the map is latched, move_base is idle.
        self.scanning = True
        bumper_pub = rospy.Publisher('mobile_base/events/bumper', BumperEvent, queue_size=5)
        deadline = rospy.Time.now() + rospy.Duration(10.0)
        while bumper_pub.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        self.assertGreater(bumper_pub.get_num_connections(), 0, 'move_base does not subscribe the bumper')
        # Robot at the origin facing +x; the centre bumper's mark lies 0.21 m ahead: a lethal cell among
        # (103..105, 99..100) of the 200 x 200 map from (-5, -5) (y = 0 is a cell border). Every scan beam is
        # +inf (glass): its ray-traced clearing passes there.
        def lethal_ahead(m):
            return any(m.data[y * 200 + x] == 100 for x in (103, 104, 105) for y in (99, 100))
        self.assertTrue(self.wait_for_costmap(lambda m: not lethal_ahead(m)), 'cell ahead lethal before the bump')
        # Standing robot (no odometry, no forward command): a press is something moving into it, not marked.
        bumper_pub.publish(BumperEvent(bumper=BumperEvent.CENTER, state=BumperEvent.PRESSED))
        # 4.5 s: more than two periods of the 0.5 Hz global costmap.
        self.assertFalse(self.wait_for_costmap(lethal_ahead, 4.5), 'a press on the standing robot was marked')
        # Driving forward (odometry 0.2 m/s) into glass: marked.
        odom_pub = rospy.Publisher('odom', Odometry, queue_size=5)
        deadline = rospy.Time.now() + rospy.Duration(10.0)
        while odom_pub.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        driving = Odometry()
        driving.header.frame_id = 'odom'
        driving.child_frame_id = 'base_footprint'
        driving.pose.pose.orientation.w = 1.0
        driving.twist.twist.linear.x = 0.2
        odom_pub.publish(driving)
        rospy.sleep(0.5)
        bumper_pub.publish(BumperEvent(bumper=7, state=BumperEvent.PRESSED))  # no such bumper: logged, ignored
        bumper_pub.publish(BumperEvent(bumper=BumperEvent.CENTER, state=BumperEvent.PRESSED))
        bumper_pub.publish(BumperEvent(bumper=BumperEvent.CENTER, state=BumperEvent.RELEASED))
        self.assertTrue(self.wait_for_costmap(lethal_ahead), 'the bumper contact never reached the costmap')
        rospy.sleep(2.5)  # more scans through the contact's cell
        self.assertTrue(self.wait_for_costmap(lethal_ahead, 1.0), 'a beam without echo cleared the contact')
        rospy.wait_for_service('move_base/clear_costmaps', 5.0)
        rospy.ServiceProxy('move_base/clear_costmaps', Empty)()
        self.assertTrue(self.wait_for_costmap(lambda m: not lethal_ahead(m)), 'clear_costmaps kept the contact')


if __name__ == '__main__':
    rospy.init_node('bad_input_rostest')
    rostest.rosrun('iana_move_base', 'move_base_bad_input', BadInput)
