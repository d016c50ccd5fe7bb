"""frontier_explorer_node: the Extended Rational Explorer behind the action `iana/driver/explore_frontier`.

It drives through move_base for frontier goals and through `iana/driver/explore_random` for the random
fallback, one at a time: move_base's goal is cancelled and its end awaited before random driving starts,
and the other way round.
"""
import dataclasses
import math
import threading

import actionlib
import numpy as np
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid
from visualization_msgs.msg import MarkerArray

import iana_msgs.msg as msg
from iana_driver.frontier_explorer import COMPLETE, GOAL, RANDOM, STUCK, WAIT, FrontierExplorer, FrontierExplorerConfig
from iana_driver.grid import Grid
from iana_driver.markers import exploration_markers
from iana_driver.ros_params import load_dataclass
from iana_driver.selection import STRATEGIES, SelectionConfig

TERMINAL = (GoalStatus.SUCCEEDED, GoalStatus.ABORTED, GoalStatus.REJECTED, GoalStatus.PREEMPTED,
            GoalStatus.RECALLED, GoalStatus.LOST)


class Preempted(Exception):
    pass


def _yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class FrontierExplorerNode:
    def __init__(self):
        self.config = load_dataclass(FrontierExplorerConfig, selection=SelectionConfig)
        self.config.validate()
        self.map_frame = rospy.get_param("~map_frame", "map")
        self.base_frame = rospy.get_param("~base_frame", "base_footprint")
        self.update_period = float(rospy.get_param("~update_period", 1.0))
        self.map_timeout = float(rospy.get_param("~map_timeout", 30.0))
        self.server_timeout = float(rospy.get_param("~server_timeout", 10.0))
        self.lock = threading.Lock()
        self.mb_goal_active = False
        self.bump_pending = False       # a bumper was pressed while move_base drove (set by on_bumper)
        self.grid = None
        self.costmap = None
        self.paused = None              # (explorer, strategy) of the last preempted exploration
        self.tf = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        self.markers = rospy.Publisher("iana/exploration/markers", MarkerArray, queue_size=1, latch=True)
        rospy.Subscriber("map", OccupancyGrid, self.on_map, queue_size=1, buff_size=2 ** 24)
        rospy.Subscriber("move_base/global_costmap/costmap", OccupancyGrid, self.on_costmap, queue_size=1,
                         buff_size=2 ** 24)
        rospy.Subscriber("mobile_base/events/bumper", msg.BumperEvent, self.on_bumper, queue_size=10)
        self.move_base = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        self.random = actionlib.SimpleActionClient("iana/driver/explore_random", msg.ExploreRandomAction)
        self.server = actionlib.SimpleActionServer("iana/driver/explore_frontier", msg.ExploreAction,
                                                   execute_cb=self.execute, auto_start=False)
        self.server.start()

    def _to_grid(self, m, what):
        info = m.info
        if info.width * info.height != len(m.data) or not (info.resolution > 0):
            rospy.logerr_throttle(5.0, "frontier_explorer: malformed %s (%dx%d, %d cells, resolution %g)", what,
                                  info.width, info.height, len(m.data), info.resolution)
            return None
        if abs(info.origin.orientation.z) > 1e-3 or m.header.frame_id.lstrip("/") not in ("", self.map_frame):
            rospy.logerr_throttle(5.0, "frontier_explorer: %s must be axis-aligned in '%s'", what, self.map_frame)
            return None
        return Grid.from_flat(m.data, info.width, info.height, info.resolution,
                              info.origin.position.x, info.origin.position.y)

    def on_costmap(self, m):
        grid = self._to_grid(m, "costmap")
        if grid is not None:
            with self.lock:
                self.costmap = grid

    def on_bumper(self, m):
        # only move_base's drives: the random explorer handles its own bumps
        if m.state == msg.BumperEvent.PRESSED and self.mb_goal_active:
            with self.lock:
                self.bump_pending = True

    def _take_bump(self):
        with self.lock:
            bumped, self.bump_pending = self.bump_pending, False
        return bumped

    def on_map(self, m):
        info = m.info
        if info.width * info.height != len(m.data) or not (info.resolution > 0):
            rospy.logerr_throttle(5.0, "frontier_explorer: malformed map (%dx%d, %d cells, resolution %g)",
                                  info.width, info.height, len(m.data), info.resolution)
            return
        if abs(info.origin.orientation.z) > 1e-3 or m.header.frame_id.lstrip("/") not in ("", self.map_frame):
            rospy.logerr_throttle(5.0, "frontier_explorer: map must be axis-aligned in '%s'", self.map_frame)
            return
        grid = Grid.from_flat(m.data, info.width, info.height, info.resolution,
                              info.origin.position.x, info.origin.position.y)
        with self.lock:
            self.grid = grid

    def pose(self):
        try:
            t = self.tf.lookup_transform(self.map_frame, self.base_frame, rospy.Time(0), rospy.Duration(0.5))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException) as e:
            rospy.logwarn_throttle(5.0, "frontier_explorer: no pose %s -> %s: %s", self.map_frame, self.base_frame, e)
            return None
        tr = t.transform
        return (tr.translation.x, tr.translation.y, _yaw(tr.rotation))

    # --- driving helpers (one driver at a time) -----------------------------------------------------------------
    def _check_preempt(self, deadline=None):
        if self.server.is_preempt_requested():
            raise Preempted("cancelled")

    def _wait_done(self, client, timeout=5.0):
        end = rospy.Time.now() + rospy.Duration(timeout)
        while client.get_state() not in TERMINAL and rospy.Time.now() < end and not rospy.is_shutdown():
            rospy.sleep(0.05)

    def _cancel_move_base(self):
        if self.mb_goal_active:
            self.move_base.cancel_goal()
            self._wait_done(self.move_base)
            self.mb_goal_active = False

    def _send_move_base(self, xy, yaw=0.0):
        g = MoveBaseGoal()
        g.target_pose.header.frame_id = self.map_frame
        g.target_pose.header.stamp = rospy.Time.now()
        g.target_pose.pose.position.x, g.target_pose.pose.position.y = xy
        g.target_pose.pose.orientation.z, g.target_pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        self.move_base.send_goal(g)
        self.mb_goal_active = True

    def _drive_random(self, seconds, deadline):
        self._cancel_move_base()
        if not self.random.wait_for_server(rospy.Duration(self.server_timeout)):
            rospy.logerr("frontier_explorer: random explorer not available, waiting instead")
            rospy.sleep(min(seconds, 2.0))
            return
        if deadline is not None:
            seconds = max(0.1, min(seconds, (deadline - rospy.Time.now()).to_sec()))
        self.random.send_goal(msg.ExploreRandomGoal(time_allowance=rospy.Duration(seconds)))
        try:
            while self.random.get_state() not in TERMINAL and not rospy.is_shutdown():
                self._check_preempt(deadline)
                self._track_distance()
                rospy.sleep(0.1)
        finally:
            if self.random.get_state() not in TERMINAL:
                self.random.cancel_goal()
                self._wait_done(self.random)

    def _track_distance(self):
        p = self.pose()
        if p is not None:
            if self.last_pose is not None:
                self.distance += math.hypot(p[0] - self.last_pose[0], p[1] - self.last_pose[1])
            self.last_pose = p
        return p

    def _explored_area(self):
        with self.lock:
            g = self.grid
        if g is None:
            return 0.0
        return float(g.free_mask(self.config.occupied_threshold).sum()) * g.resolution ** 2

    def _finish(self, code, text, explorer, succeeded):
        self._cancel_move_base()
        r = msg.ExploreResult(error_code=code, error_message=text, distance_traveled=self.distance,
                              explored_area=self._explored_area())
        rospy.loginfo("frontier_explorer: %s (goals sent %d, reached %d, failed %d, bumps %d, %.1f m)", text,
                      explorer.goals_sent if explorer else 0, explorer.goals_reached if explorer else 0,
                      explorer.goals_failed if explorer else 0, explorer.bumps if explorer else 0, self.distance)
        (self.server.set_succeeded if succeeded else self.server.set_aborted)(r, text)

    # --- the action --------------------------------------------------------------------------------------------
    def execute(self, goal):
        self.distance, self.last_pose, self.mb_goal_active = 0.0, None, False
        self._take_bump()
        allowance = goal.time_allowance.to_sec()
        strategy = goal.strategy.strip() or "frontier"
        R = msg.ExploreResult
        if not math.isfinite(allowance) or allowance < 0 or strategy not in ("frontier",) + STRATEGIES:
            self._finish(R.INVALID_GOAL, "invalid goal: time_allowance %r, strategy %r (frontier, %s)"
                         % (allowance, goal.strategy, ", ".join(STRATEGIES)), None, False)
            return
        cfg = dataclasses.replace(self.config, selection=dataclasses.replace(self.config.selection))
        if strategy != "frontier":
            cfg.selection.strategy = strategy
        start_time = rospy.Time.now()
        explorer = self._resume_or_new(cfg, strategy, start_time.to_sec())
        deadline = start_time + rospy.Duration(allowance) if allowance > 0 else None
        try:
            if not self.move_base.wait_for_server(rospy.Duration(self.server_timeout)):
                self._finish(R.STUCK, "move_base is not running", explorer, False)
                return
            start_pose = None
            while not rospy.is_shutdown():
                self._check_preempt(deadline)
                with self.lock:
                    grid, costmap = self.grid, self.costmap
                pose = self._track_distance()
                now = rospy.Time.now()
                if grid is None or pose is None:
                    if (now - start_time).to_sec() > self.map_timeout:
                        self._finish(R.NO_MAP, "no map or no pose within %.0f s" % self.map_timeout, explorer, False)
                        return
                    rospy.sleep(0.2)
                    continue
                start_pose = start_pose or pose
                if deadline is not None and now >= deadline:
                    self._finish(R.TIMEOUT, "time allowance used up", explorer, True)
                    return
                decision = explorer.update(grid, pose, now.to_sec(), costmap)
                self.markers.publish(exploration_markers(self.map_frame, now, grid, decision.frontiers,
                                                         decision.goal, explorer.blacklist.points))
                self.server.publish_feedback(msg.ExploreFeedback(
                    frontiers_left=len(decision.frontiers), distance_traveled=self.distance,
                    explored_area=self._explored_area(), current_goal=self._goal_pose(decision.goal)))
                if decision.kind == GOAL:
                    if self._take_bump() and self.mb_goal_active:
                        rospy.logwarn("frontier_explorer: bumper pressed on the way to (%.2f, %.2f); goal failed",
                                      self.sent_goal[0], self.sent_goal[1])
                        self._cancel_move_base()
                        explorer.bumped()
                        continue
                    if not self.mb_goal_active or self.sent_goal != decision.goal:
                        x, y = decision.goal
                        self._send_move_base(decision.goal, math.atan2(y - pose[1], x - pose[0]))
                        self.sent_goal = decision.goal
                        rospy.loginfo("frontier_explorer: goal (%.2f, %.2f), %d frontiers%s", x, y,
                                      len(decision.frontiers), (": " + decision.reason) if decision.reason else "")
                    state = self.move_base.get_state()
                    if state == GoalStatus.SUCCEEDED:
                        self.mb_goal_active = False
                        explorer.goal_reached()
                    elif state in (GoalStatus.ABORTED, GoalStatus.REJECTED, GoalStatus.LOST):
                        self.mb_goal_active = False
                        rospy.logwarn("frontier_explorer: goal (%.2f, %.2f) failed: %s; blacklisted",
                                      decision.goal[0], decision.goal[1], self.move_base.get_goal_status_text())
                        explorer.goal_failed()
                        continue
                    self._sleep_until(now + rospy.Duration(self.update_period), deadline)
                elif decision.kind == RANDOM:
                    seconds = cfg.random_duration if decision.duration is None else decision.duration
                    rospy.loginfo("frontier_explorer: random driving for %.0f s: %s", seconds, decision.reason)
                    self._drive_random(seconds, deadline)
                    self._take_bump()
                    explorer.random_done()
                elif decision.kind == COMPLETE:
                    if goal.return_to_start and start_pose is not None:
                        self._return_to(start_pose, deadline)
                    self._finish(R.NO_FRONTIERS_LEFT, "exploration complete: " + decision.reason, explorer, True)
                    return
                elif decision.kind == WAIT:
                    self._cancel_move_base()
                    self._sleep_until(now + rospy.Duration(self.update_period), deadline)
                elif decision.kind == STUCK:
                    self._finish(R.STUCK, decision.reason, explorer, False)
                    return
        except Preempted:
            self._cancel_move_base()
            explorer.pause(rospy.Time.now().to_sec())
            self.paused = (explorer, strategy)
            r = R(error_code=R.PREEMPTED, error_message="cancelled", distance_traveled=self.distance,
                  explored_area=self._explored_area())
            self.server.set_preempted(r, "cancelled")

    def _resume_or_new(self, cfg, strategy, now):
        paused, self.paused = self.paused, None
        if paused is not None and paused[1] == strategy and paused[0].resumable(now):
            explorer, age = paused[0], now - paused[0].paused_at
            explorer.resume(now)
            rospy.loginfo("frontier_explorer: resuming the exploration preempted %.0f s ago (%d visited, %d given-up "
                          "areas kept)", age, len(explorer.visited.points),
                          len(explorer.given_up.points))
            return explorer
        return FrontierExplorer(cfg)

    def _sleep_until(self, until, deadline):
        while rospy.Time.now() < until and not rospy.is_shutdown():
            self._check_preempt(deadline)
            if self.mb_goal_active and self.move_base.get_state() in TERMINAL:
                return
            with self.lock:
                if self.bump_pending:
                    return
            rospy.sleep(0.05)

    def _return_to(self, pose, deadline):
        self._send_move_base(pose[:2], pose[2])
        while self.move_base.get_state() not in TERMINAL and not rospy.is_shutdown():
            self._check_preempt(deadline)
            if deadline is not None and rospy.Time.now() >= deadline:
                break
            self._track_distance()
            rospy.sleep(0.1)

    def _goal_pose(self, goal):
        p = PoseStamped()
        p.header.frame_id = self.map_frame
        if goal:
            p.pose.position.x, p.pose.position.y = goal
            p.pose.orientation.w = 1.0
        return p


def main():
    rospy.init_node("frontier_explorer")
    try:
        FrontierExplorerNode()
    except ValueError as e:
        rospy.logfatal("frontier_explorer: bad parameters: %s", e)
        raise SystemExit(1)
    rospy.spin()
