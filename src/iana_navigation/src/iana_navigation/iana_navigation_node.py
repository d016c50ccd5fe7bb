"""iana_navigation_node: actions iana/navigation/{explore, explore_random, go_to} in front of the frontier
explorer, the random explorer and move_base, with one driver at a time (thesis 3.6)."""
import math

import actionlib
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

import iana_msgs.msg as msg
from iana_navigation.arbiter import DriverArbiter
from iana_navigation.downstream import run_goal
from iana_navigation.params import checked_duration
from iana_navigation.results import goto_error_code, pose_is_valid


class _RosClock:
    """rospy's (simulated) time for run_goal."""
    now = staticmethod(rospy.get_time)
    sleep = staticmethod(rospy.sleep)
    is_shutdown = staticmethod(rospy.is_shutdown)


class NavigationNode:
    def __init__(self):
        self.server_timeout = self._duration("server_timeout", 5.0)
        self.handover_timeout = self._duration("handover_timeout", 10.0)
        self.poll_period = self._duration("poll_period", 0.05)
        self.result_timeout = self._duration("result_timeout", 2.0, allow_zero=True)
        self.arbiter = DriverArbiter()
        self.base_frame = rospy.get_param("~base_frame", "base_footprint")
        self.tf = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        self.move_base = actionlib.SimpleActionClient(rospy.get_param("~move_base_action", "move_base"),
                                                      MoveBaseAction)
        self.frontier = actionlib.SimpleActionClient(
            rospy.get_param("~frontier_action", "iana/driver/explore_frontier"), msg.ExploreAction)
        self.random = actionlib.SimpleActionClient(
            rospy.get_param("~random_action", "iana/driver/explore_random"), msg.ExploreRandomAction)
        self.servers = {
            "explore": actionlib.SimpleActionServer("iana/navigation/explore", msg.ExploreAction,
                                                    execute_cb=self.explore, auto_start=False),
            "explore_random": actionlib.SimpleActionServer("iana/navigation/explore_random",
                                                           msg.ExploreRandomAction,
                                                           execute_cb=self.explore_random, auto_start=False),
            "go_to": actionlib.SimpleActionServer("iana/navigation/go_to", msg.GoToAction,
                                                  execute_cb=self.go_to, auto_start=False),
        }
        for s in self.servers.values():
            s.start()

    @staticmethod
    def _duration(name, default, allow_zero=False):
        value, error = checked_duration(name, rospy.get_param("~" + name, default), default, allow_zero)
        if error:
            rospy.logerr(error)
        return value

    def _forward(self, name, client, goal, feedback):
        """Run goal on client while holding the base. Returns (state, result, text) or ('unavailable', ...)
        / ('preempted', ...) / ('busy', ...)."""
        server = self.servers[name]
        lease = self.arbiter.acquire(name, self.handover_timeout, abandoned=server.is_preempt_requested)
        if not lease.granted:
            if lease.superseded or server.is_preempt_requested():
                return "preempted", None, lease.refusal
            return "busy", None, lease.refusal
        try:
            if server.is_preempt_requested():
                return "preempted", None, "cancelled before it drove"
            if not client.wait_for_server(rospy.Duration(self.server_timeout)):
                return "unavailable", None, "action server %s not running" % client.action_client.ns
            rospy.loginfo("iana_navigation: %s drives", name)

            def stop_reason():
                if server.is_preempt_requested():
                    return "cancelled"
                return "preempted by another navigation goal" if lease.stop_requested else None
            return run_goal(client, goal, feedback, stop_reason, _RosClock(), self.poll_period,
                            self.handover_timeout, self.result_timeout)
        finally:
            self.arbiter.release(lease)

    # --- explore --------------------------------------------------------------------------------------------------
    def explore(self, goal):
        server, R = self.servers["explore"], msg.ExploreResult
        strategy = goal.strategy.strip()
        if not math.isfinite(goal.time_allowance.to_sec()) or goal.time_allowance.to_sec() < 0:
            server.set_aborted(R(error_code=R.INVALID_GOAL, error_message="time_allowance must be >= 0"))
            return
        if strategy == "random":
            state, res, text = self._forward("explore", self.random,
                                             msg.ExploreRandomGoal(time_allowance=goal.time_allowance),
                                             lambda fb: server.publish_feedback(
                                                 msg.ExploreFeedback(distance_traveled=fb.distance_traveled)))
            codes = {msg.ExploreRandomResult.TIMEOUT: R.TIMEOUT, msg.ExploreRandomResult.STUCK: R.STUCK,
                     msg.ExploreRandomResult.INVALID_GOAL: R.INVALID_GOAL, msg.ExploreRandomResult.NONE: R.NONE,
                     msg.ExploreRandomResult.PREEMPTED: R.PREEMPTED}
            out = R(error_message=text)
            if res is not None:
                out.error_code, out.distance_traveled = codes.get(res.error_code, R.STUCK), res.distance_traveled
        else:
            state, res, text = self._forward("explore", self.frontier, goal, server.publish_feedback)
            out = res if res is not None else R()
            out.error_message = out.error_message or text
        self._finish(server, state, out, text, R.PREEMPTED, R.STUCK)

    def explore_random(self, goal):
        server, R = self.servers["explore_random"], msg.ExploreRandomResult
        state, res, text = self._forward("explore_random", self.random, goal, server.publish_feedback)
        out = res if res is not None else R(error_message=text)
        self._finish(server, state, out, text, R.PREEMPTED, R.STUCK)

    def go_to(self, goal):
        server, R = self.servers["go_to"], msg.GoToResult
        p = goal.target_pose.pose
        if not pose_is_valid(p.position.x, p.position.y, p.orientation.x, p.orientation.y, p.orientation.z,
                             p.orientation.w) or not goal.target_pose.header.frame_id.strip():
            text = "invalid target pose (NaN/inf, non-unit quaternion or empty frame)"
            server.set_aborted(R(error_code=R.INVALID_GOAL, error_message=text), text)
            return
        mb_goal = MoveBaseGoal(target_pose=goal.target_pose)
        last_pose = [None]

        def feedback(fb):
            last_pose[0] = fb.base_position
            server.publish_feedback(msg.GoToFeedback(current_pose=fb.base_position))
        state, res, text = self._forward("go_to", self.move_base, mb_goal, feedback)
        out = R(error_message=text or "")
        out.final_pose = self._robot_pose(goal.target_pose.header.frame_id, last_pose[0])
        if isinstance(state, int):
            out.error_code, ok = goto_error_code(state, text)
            (server.set_succeeded if ok else server.set_aborted)(out, text)
            return
        if state == "unavailable":
            out.error_code = R.NAVIGATION_UNAVAILABLE
        self._finish(server, state, out, text, R.PREEMPTED, R.BLOCKED)

    def _robot_pose(self, frame, fallback):
        """The robot's pose in frame now (TF), else move_base's last feedback, else an empty pose."""
        try:
            t = self.tf.lookup_transform(frame.lstrip("/"), self.base_frame, rospy.Time(0), rospy.Duration(0.5))
            p = PoseStamped()
            p.header = t.header
            p.pose.position.x, p.pose.position.y, p.pose.position.z = (
                t.transform.translation.x, t.transform.translation.y, t.transform.translation.z)
            p.pose.orientation = t.transform.rotation
            return p
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException) as e:
            if fallback is not None:
                return fallback
            rospy.logwarn("iana_navigation: no final pose (%s -> %s): %s", frame, self.base_frame, e)
            return PoseStamped()

    def _finish(self, server, state, out, text, preempted_code, failed_code):
        """Report the downstream outcome: succeeded only if the driver succeeded."""
        if state == "preempted":
            out.error_code = preempted_code
            out.error_message = text
            server.set_preempted(out, text)
        elif state == GoalStatus.SUCCEEDED:
            server.set_succeeded(out, out.error_message or text)
        else:
            if state in ("busy", "unavailable") or not out.error_code:
                out.error_code = out.error_code or failed_code
                out.error_message = text
            server.set_aborted(out, out.error_message or text)


def main():
    rospy.init_node("iana_navigation")
    NavigationNode()
    rospy.spin()
