#!/usr/bin/env python3
"""Exploration benchmark recorder: sends iana/navigation/explore to a running stack (simulator, SLAM,
move_base, iana_navigation) and measures against the simulator's ground truth, in simulated time:
coverage of the reachable free area, true path length, contacts (true body vs true obstacles, and bumper
presses), the longest stay inside a 0.3 m disc ("stuck"), and the CPU time of the stack's nodes.

Writes <out>.json (curve and figures) and <out>_map.png (final SLAM map against the ground truth), and
prints 'CURVE t_s coverage_% path_m' lines and one 'RESULT' line.
Private parameters: strategy (frontier|random|cost|nearest), time_allowance [s], sample_period [s sim],
out (path prefix), robot_radius [m] (the simulator's body, for contacts), world (label only).
"""
import json
import os
import sys
import threading
import time

import actionlib
import numpy as np
import rosgraph
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid

import iana_msgs.msg as msg
from iana_driver.exploration_metrics import ContactCounter, CoverageMeter, PathLength, StuckMeter, first_time_reaching
from iana_driver.exploration_plots import map_picture
from iana_driver.grid import Grid


def to_grid(m):
    i = m.info
    return Grid.from_flat(m.data, i.width, i.height, i.resolution, i.origin.position.x, i.origin.position.y)


def stack_cpu_seconds():
    """utime + stime [s] of every process on this ROS master (ROS_MASTER_URI in its environment)."""
    master = os.environ.get("ROS_MASTER_URI", "").rstrip("/").encode()
    tick = os.sysconf("SC_CLK_TCK")
    total, me = 0.0, os.getpid()
    for pid in filter(str.isdigit, os.listdir("/proc")):
        if int(pid) == me:
            continue
        try:
            with open("/proc/%s/environ" % pid, "rb") as f:
                env = b"\0" + f.read()
            # roslaunch hands its nodes the master URI with a trailing slash
            if not any(b"\0ROS_MASTER_URI=" + master + tail in env for tail in (b"\0", b"/\0")):
                continue
            with open("/proc/%s/stat" % pid) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            total += (int(fields[11]) + int(fields[12])) / tick
        except (OSError, IndexError, ValueError):
            continue
    return total


class Recorder:
    def __init__(self, robot_radius):
        self.lock = threading.Lock()
        self.robot_radius = robot_radius
        self.meter = self.contacts = None
        self.map = None
        self.path = PathLength()
        self.stuck = StuckMeter()
        self.trajectory = []
        self.tracking = False
        self.bumper_presses = 0
        self.stamp = None        # s, simulated time of the latest ground-truth pose (the simulator's own clock)
        rospy.Subscriber("sim/ground_truth/map", OccupancyGrid, self.on_truth, queue_size=1, buff_size=2 ** 24)
        rospy.Subscriber("map", OccupancyGrid, self.on_map, queue_size=1, buff_size=2 ** 24)
        rospy.Subscriber("sim/ground_truth/pose", PoseStamped, self.on_pose, queue_size=20)
        rospy.Subscriber("mobile_base/events/bumper", msg.BumperEvent, self.on_bumper, queue_size=20)

    def on_truth(self, m):
        truth = to_grid(m)
        meter = CoverageMeter(truth, (0.0, 0.0))     # the simulator's map origin is the start pose
        with self.lock:
            self.meter, self.contacts = meter, ContactCounter(truth, self.robot_radius)

    def on_map(self, m):
        with self.lock:
            self.map = to_grid(m)

    def on_pose(self, p):
        t, x, y = p.header.stamp.to_sec(), p.pose.position.x, p.pose.position.y
        with self.lock:
            self.stamp = t
            if not self.tracking or self.contacts is None:
                return
            self.path.add(x, y)
            self.contacts.add(t, x, y)
            self.stuck.add(t, x, y)
            if not self.trajectory or t - self.trajectory[-1][0] >= 0.5:
                self.trajectory.append((t, x, y))

    def on_bumper(self, e):
        if e.state == msg.BumperEvent.PRESSED and self.tracking:
            self.bumper_presses += 1

    def coverage(self):
        with self.lock:
            meter, explored = self.meter, self.map
        return meter.coverage(explored) if meter is not None else 0.0

    def coverage_wall_tolerant(self):
        with self.lock:
            meter, explored = self.meter, self.map
        return meter.coverage_wall_tolerant(explored) if meter is not None else 0.0


def wait_for_master(timeout=60.0):
    """roslaunch starts the master in the background: rospy.init_node fails if it is not up yet."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            rosgraph.Master("/explore_benchmark").getPid()
            return
        except OSError:
            time.sleep(0.5)
    sys.exit("no ROS master at %s" % os.environ.get("ROS_MASTER_URI"))


def main():
    wait_for_master()
    rospy.init_node("explore_benchmark")
    strategy = rospy.get_param("~strategy", "frontier")
    allowance = float(rospy.get_param("~time_allowance", 180.0))
    sample_period = float(rospy.get_param("~sample_period", 5.0))
    out = rospy.get_param("~out", "/tmp/explore_benchmark")
    world = rospy.get_param("~world", "")
    rec = Recorder(float(rospy.get_param("~robot_radius", 0.18)))
    client = actionlib.SimpleActionClient("iana/navigation/explore", msg.ExploreAction)
    if not client.wait_for_server(rospy.Duration(120.0)):
        rospy.logfatal("iana/navigation/explore not available")
        sys.exit(1)
    while rec.meter is None and not rospy.is_shutdown():
        rospy.sleep(0.5)
    rospy.sleep(3.0)                         # SLAM's first map (published every 2 s)
    cpu0, wall0 = stack_cpu_seconds(), time.monotonic()
    feedback = {"distance": 0.0}
    rec.tracking = True
    client.send_goal(msg.ExploreGoal(time_allowance=rospy.Duration(allowance), strategy=strategy),
                     feedback_cb=lambda fb: feedback.__setitem__("distance", fb.distance_traveled))
    # Time axis: the simulator's stamps, not this process's rospy clock, which lags when a loaded CPU starves
    # its /clock subscriber (seen at load 47: 638 s here against 1200 s in the explorer).
    start = rospy.Time.now()
    with rec.lock:
        t0 = rec.stamp if rec.stamp is not None else start.to_sec()

    def sim_elapsed():
        with rec.lock:
            return (rec.stamp if rec.stamp is not None else rospy.Time.now().to_sec()) - t0
    curve, tolerant_curve = [], []
    while not rospy.is_shutdown():
        t = sim_elapsed()
        c = rec.coverage()
        curve.append((round(t, 2), round(100 * c, 2), round(rec.path.length, 2)))
        tolerant_curve.append((round(t, 2), round(100 * rec.coverage_wall_tolerant(), 2), round(rec.path.length, 2)))
        print("CURVE %.1f %.1f %.1f" % curve[-1])
        sys.stdout.flush()
        if client.wait_for_result(rospy.Duration(sample_period)):
            break
        if sim_elapsed() > allowance + 60.0:
            client.cancel_goal()          # the explorer overran its own time limit: record that, and stop
            client.wait_for_result(rospy.Duration(10.0))
            break
    t_end = sim_elapsed()
    rec.tracking = False
    rospy.sleep(2.5)                         # SLAM publishes the map every 2 s: take the final one
    final = rec.coverage()
    curve.append((round(t_end, 2), round(100 * final, 2), round(rec.path.length, 2)))
    final_tolerant = rec.coverage_wall_tolerant()
    tolerant_curve.append((round(t_end, 2), round(100 * final_tolerant, 2), round(rec.path.length, 2)))
    cpu, wall = stack_cpu_seconds() - cpu0, time.monotonic() - wall0
    state, res = client.get_state(), client.get_result()
    with rec.lock:
        meter, explored = rec.meter, rec.map
        trajectory = [(x, y) for _, x, y in rec.trajectory]
        figures = {
            "world": world, "strategy": strategy, "time_allowance": allowance, "state": state,
            "error_code": res.error_code if res else None, "text": client.get_goal_status_text(),
            "t_end": t_end, "coverage": 100 * final, "reachable_area_m2": meter.area,
            "t_90": first_time_reaching(curve, 90.0), "t_95": first_time_reaching(curve, 95.0),
            # second figure beside the strict one: wall-side cells mapped occupied count (CoverageMeter)
            "coverage_wall_tolerant": 100 * final_tolerant,
            "t_95_wall_tolerant": first_time_reaching(tolerant_curve, 95.0), "curve_wall_tolerant": tolerant_curve,
            "path_m": rec.path.length, "distance_feedback_m": feedback["distance"],
            "contacts": rec.contacts.count, "contact_events": rec.contacts.events,
            "min_gap_m": rec.contacts.min_gap, "bumper_presses": rec.bumper_presses,
            "longest_stuck_s": rec.stuck.longest, "longest_stuck_at": rec.stuck.longest_at,
            "cpu_s": cpu, "wall_s": wall, "load_avg": os.getloadavg(), "curve": curve,
        }
    map_picture(out + "_map.png", meter, explored, trajectory)
    if explored is not None:           # the final SLAM map itself, for looking at frontiers offline
        np.savez_compressed(out + "_slam_map.npz", data=explored.data.astype(np.int8), resolution=explored.resolution,
                            origin=(explored.origin_x, explored.origin_y), trajectory=np.array(rec.trajectory))
    tmp = out + ".json.tmp"
    with open(tmp, "w") as f:
        json.dump(figures, f, indent=1)
    os.replace(tmp, out + ".json")
    print("RESULT world=%s strategy=%s state=%d code=%s t=%.1f coverage=%.1f t95=%s wall_tolerant=%.1f t95_tol=%s "
          "path=%.1f contacts=%d bumper=%d stuck=%.1f cpu=%.0f wall=%.0f text=%r" % (
              world, strategy, state, figures["error_code"], t_end, figures["coverage"], figures["t_95"],
              figures["coverage_wall_tolerant"], figures["t_95_wall_tolerant"],
              figures["path_m"], figures["contacts"], figures["bumper_presses"], figures["longest_stuck_s"],
              cpu, wall, figures["text"]))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
