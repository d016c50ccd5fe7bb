#!/usr/bin/env python3
"""Navigation benchmark in iana_sim (needs test/integration/sim_navigation.launch running).

Sends random goals one after another (each goal's start is where the previous one ended) and prints per goal
and in total: success, bumper contacts, final position/yaw error (map frame and simulator ground truth), path
length travelled / shortest collision-free path on the ground-truth map (robot radius 0.18 m), time to goal.
A fraction of the goals is unreachable (free space outside the robot's connected region); for those it
reports whether and how fast they were aborted. A measurement, not a test.
"""
import argparse
import dataclasses
import heapq
import json
import math
import random
import threading

import actionlib
import cv2
import numpy as np
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, Twist
from iana_msgs.msg import BumperEvent
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid

try:  # the simulator's people move as a pure function of sim time: contacts with them are found geometrically
    from iana_sim.people import PersonTrack
    from iana_sim.world_loader import load_world
    from iana_sim.world_state import WorldState
except ImportError:
    PersonTrack = load_world = WorldState = None

ROBOT_RADIUS = 0.18     # [m] Kobuki: the shortest path keeps the robot's centre this far from walls
CONTACT_GAP = 0.01      # [m] robot-person gap counted as a contact
GOAL_CLEARANCE = 0.35   # [m] random goals keep this from obstacles: a reachable pose for the whole robot


class GroundTruth:
    def __init__(self, msg):
        self.res = msg.info.resolution
        self.ox, self.oy = msg.info.origin.position.x, msg.info.origin.position.y
        self.h, self.w = msg.info.height, msg.info.width
        occ = (np.array(msg.data, dtype=np.int16).reshape(self.h, self.w) != 0)
        self.clearance = cv2.distanceTransform((~occ).astype(np.uint8), cv2.DIST_L2, 5) * self.res
        self.traversable = self.clearance > ROBOT_RADIUS
        _, self.labels = cv2.connectedComponents(self.traversable.astype(np.uint8), connectivity=8)

    def forbid_cliffs(self, world, world_start):
        """No goal in a cliff (imvs_office's stairwell): the map shows it free, the lidar cannot see a drop, and
        a robot sent there drops a wheel and stays stuck for every later goal (session 6's first imvs run)."""
        sx, sy, syaw = world_start
        c, s = math.cos(-syaw), math.sin(-syaw)
        for poly in getattr(world, 'cliffs', None) or []:
            pts = []
            for wx, wy in poly:  # world into the ground-truth frame (origin = the robot's start pose)
                x, y = c * (wx - sx) - s * (wy - sy), s * (wx - sx) + c * (wy - sy)
                pts.append([int((x - self.ox) / self.res), int((y - self.oy) / self.res)])
            mask = np.zeros((self.h, self.w), np.uint8)
            cv2.fillPoly(mask, [np.array(pts, np.int32)], 1)
            # Keep the robot's whole body out, as with walls.
            grow = int(math.ceil(ROBOT_RADIUS / self.res))
            mask = cv2.dilate(mask, np.ones((2 * grow + 1, 2 * grow + 1), np.uint8))
            self.clearance[mask > 0] = 0.0
            self.traversable[mask > 0] = False
        _, self.labels = cv2.connectedComponents(self.traversable.astype(np.uint8), connectivity=8)

    def cell(self, x, y):
        return int((y - self.oy) / self.res), int((x - self.ox) / self.res)

    def region_of(self, x, y):
        """Connected region of the traversable cell nearest to (x, y): a robot touching a wall sits on a cell
        closer than ROBOT_RADIUS to it, which belongs to no region."""
        r0, c0 = self.cell(x, y)
        for k in range(0, 10):
            win = self.labels[max(0, r0 - k):r0 + k + 1, max(0, c0 - k):c0 + k + 1]
            found = win[win > 0]
            if len(found):
                return int(np.bincount(found).argmax())
        return 0

    def world(self, r, c):
        return self.ox + (c + 0.5) * self.res, self.oy + (r + 0.5) * self.res

    def line_free(self, a, b):
        n = int(max(abs(b[0] - a[0]), abs(b[1] - a[1])) * 2) + 1
        for t in np.linspace(0.0, 1.0, n):
            if not self.traversable[int(round(a[0] + t * (b[0] - a[0]))), int(round(a[1] + t * (b[1] - a[1])))]:
                return False
        return True

    def shortest_length(self, start, goal):
        """8-connected Dijkstra on the traversable cells, then string pulling: about the any-angle optimum [m]."""
        s, g = self.cell(*start), self.cell(*goal)
        dist = {s: 0.0}
        parent = {s: None}
        heap = [(0.0, s)]
        steps = [(-1, 0, 1.0), (1, 0, 1.0), (0, -1, 1.0), (0, 1, 1.0),
                 (-1, -1, math.sqrt(2)), (-1, 1, math.sqrt(2)), (1, -1, math.sqrt(2)), (1, 1, math.sqrt(2))]
        while heap:
            d, u = heapq.heappop(heap)
            if u == g:
                break
            if d > dist[u]:
                continue
            for dr, dc, l in steps:
                v = (u[0] + dr, u[1] + dc)
                if not (0 <= v[0] < self.h and 0 <= v[1] < self.w) or not self.traversable[v]:
                    continue
                if dr and dc and not (self.traversable[u[0] + dr, u[1]] and self.traversable[u[0], u[1] + dc]):
                    continue
                nd = d + l
                if nd < dist.get(v, float('inf')):
                    dist[v] = nd
                    parent[v] = u
                    heapq.heappush(heap, (nd, v))
        if g not in parent:
            return None
        path = []
        u = g
        while u is not None:
            path.append(u)
            u = parent[u]
        path.reverse()
        corners = [path[0]]
        i = 0
        while i < len(path) - 1:
            j = len(path) - 1
            while j > i + 1 and not self.line_free(path[i], path[j]):
                j = (i + 1 + j) // 2 if j - i > 64 else j - 1
            corners.append(path[j])
            i = j
        length = sum(math.hypot(a[0] - b[0], a[1] - b[1]) for a, b in zip(corners, corners[1:])) * self.res
        # The robot starts/ends anywhere inside the end cells, not at their centres.
        return max(length, math.hypot(goal[0] - start[0], goal[1] - start[1]))


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def angle_diff(a, b):
    return abs(math.atan2(math.sin(a - b), math.cos(a - b)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--goals', type=int, default=20)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--unreachable-fraction', type=float, default=0.1)
    ap.add_argument('--min-distance', type=float, default=1.5, help='[m] between consecutive goals')
    ap.add_argument('--timeout', type=float, default=150.0, help='[s] sim time per goal')
    ap.add_argument('--label', default='')
    ap.add_argument('--out', default='')
    ap.add_argument('--world', default='', help='iana_sim world (name or file): contacts with its people are '
                    'counted from their true poses, in every direction (the bumpers cover only the front)')
    args = ap.parse_args(rospy.myargv()[1:])
    rospy.init_node('benchmark_navigation')
    rng = random.Random(args.seed)

    lock = threading.Lock()
    # Contacts are split by what the robot was doing: "driving" (a non-zero command within the last 0.3 s,
    # the robot's fault) or "stopped" (a walking person ran into the standing robot; the simulator's people do
    # not avoid it).
    state = {'pose': None, 'travelled': 0.0, 'bumps': 0, 'bumps_stopped': 0, 'last_motion_cmd': rospy.Time(0),
             'last_cmd': [0.0, 0.0]}

    tracks = []
    world_start = (0.0, 0.0, 0.0)
    statics = None         # the world without its people: true gaps to walls, jambs and furniture
    world = None
    if args.world and load_world is not None:
        world = load_world(args.world)
        tracks = [PersonTrack(spec) for spec in world.people]
        world_start = tuple(world.start)
        statics = WorldState(dataclasses.replace(world, people=[]))
    wall_contacts = []     # one entry per wall/furniture contact episode, in any direction (bumpers: front only)
    wall_touching = [False]
    contacts = []          # one entry per person contact episode, with what the robot and the person did
    touching = set()

    bump_log = []
    truth = None

    def person_gaps(p, stamp):
        gaps = []
        for track in tracks:
            wx, wy, _, _ = track.pose(stamp.to_sec())
            sx, sy, syaw = world_start
            c, sn = math.cos(-syaw), math.sin(-syaw)
            x, y = c * (wx - sx) - sn * (wy - sy), sn * (wx - sx) + c * (wy - sy)
            gaps.append(math.hypot(x - p.position.x, y - p.position.y) - track.spec.radius - ROBOT_RADIUS)
        return gaps

    def check_people(p, stamp):
        t = stamp.to_sec()
        for i, track in enumerate(tracks):
            wx, wy, wyaw, walking = track.pose(t)
            # World coordinates into the ground-truth frame (the robot's start pose is its origin).
            sx, sy, syaw = world_start
            c, sn = math.cos(-syaw), math.sin(-syaw)
            x, y, yaw = c * (wx - sx) - sn * (wy - sy), sn * (wx - sx) + c * (wy - sy), wyaw - syaw
            gap = math.hypot(x - p.position.x, y - p.position.y) - track.spec.radius - ROBOT_RADIUS
            # The simulator stops a robot driving into someone just before overlap, so a touch is a gap under
            # one centimetre (the 10 Hz truth pose samples it), not necessarily a negative one.
            if gap < CONTACT_GAP and i not in touching:
                touching.add(i)
                ryaw = yaw_of(p.orientation)
                bearing = math.atan2(y - p.position.y, x - p.position.x) - ryaw
                contacts.append({'t': round(t, 2), 'person': track.spec.name, 'robot': [round(p.position.x, 2),
                                 round(p.position.y, 2), round(ryaw, 2)], 'person_pose': [round(x, 2), round(y, 2),
                                 round(yaw, 2)], 'person_walking': walking,
                                 'bearing_in_robot': round(math.atan2(math.sin(bearing), math.cos(bearing)), 2),
                                 'cmd_age': round((stamp - state['last_motion_cmd']).to_sec(), 2),
                                 'last_cmd': state['last_cmd']})
                print('CONTACT ' + json.dumps(contacts[-1]), flush=True)
            elif gap > 3 * CONTACT_GAP:
                touching.discard(i)

    def check_walls(p, stamp):
        # Ground-truth frame (origin = the robot's start pose) into world coordinates.
        sx, sy, syaw = world_start
        c, sn = math.cos(syaw), math.sin(syaw)
        x, y = sx + c * p.position.x - sn * p.position.y, sy + sn * p.position.x + c * p.position.y
        gap, bearing = statics.clearance(x, y, ROBOT_RADIUS)
        if gap < CONTACT_GAP and not wall_touching[0]:
            wall_touching[0] = True
            ryaw = yaw_of(p.orientation) + syaw
            rel = None if bearing is None else math.atan2(math.sin(bearing - ryaw), math.cos(bearing - ryaw))
            wall_contacts.append({'t': round(stamp.to_sec(), 2), 'robot': [round(p.position.x, 2),
                                  round(p.position.y, 2), round(yaw_of(p.orientation), 2)], 'gap': round(gap, 3),
                                  'bearing_in_robot': None if rel is None else round(rel, 2),
                                  'cmd_age': round((stamp - state['last_motion_cmd']).to_sec(), 2),
                                  'last_cmd': state['last_cmd']})
            print('WALL_CONTACT ' + json.dumps(wall_contacts[-1]), flush=True)
        elif gap > 3 * CONTACT_GAP:
            wall_touching[0] = False

    def on_pose(msg):
        with lock:
            p = msg.pose
            if tracks:
                check_people(p, msg.header.stamp)
            if statics is not None:
                check_walls(p, msg.header.stamp)
            if state['pose'] is not None:
                state['travelled'] += math.hypot(p.position.x - state['pose'].position.x,
                                                 p.position.y - state['pose'].position.y)
            state['pose'] = p

    def on_bumper(msg):
        if msg.state == BumperEvent.PRESSED:
            with lock:
                if (rospy.Time.now() - state['last_motion_cmd']).to_sec() < 0.3:
                    state['bumps'] += 1
                else:
                    state['bumps_stopped'] += 1
                p = state['pose']
                if p is not None and truth is not None:
                    # What was touched: the nearest person (true pose) or the static world (ground-truth map).
                    r, c = truth.cell(p.position.x, p.position.y)
                    wall = float(truth.clearance[r, c]) if 0 <= r < truth.h and 0 <= c < truth.w else None
                    near = person_gaps(p, rospy.Time.now())
                    bump_log.append({'t': round(rospy.Time.now().to_sec(), 2), 'bumper': msg.bumper,
                                     'robot': [round(p.position.x, 2), round(p.position.y, 2),
                                               round(yaw_of(p.orientation), 2)],
                                     'wall_clearance': round(wall, 3) if wall is not None else None,
                                     'nearest_person_gap': round(min(near), 3) if near else None,
                                     'last_cmd': state['last_cmd']})
                    print('BUMP ' + json.dumps(bump_log[-1]), flush=True)

    def on_cmd(msg):
        with lock:
            state['last_cmd'] = [round(msg.linear.x, 3), round(msg.angular.z, 3)]
        if abs(msg.linear.x) > 1e-3 or abs(msg.angular.z) > 1e-3:
            with lock:
                state['last_motion_cmd'] = rospy.Time.now()

    rospy.Subscriber('sim/ground_truth/pose', PoseStamped, on_pose)
    rospy.Subscriber('mobile_base/events/bumper', BumperEvent, on_bumper)
    rospy.Subscriber('mobile_base/commands/velocity', Twist, on_cmd)
    truth = GroundTruth(rospy.wait_for_message('sim/ground_truth/map', OccupancyGrid, timeout=60.0))
    if world is not None:
        truth.forbid_cliffs(world, world_start)
    tf = tf2_ros.Buffer()
    tf2_ros.TransformListener(tf)
    client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
    if not client.wait_for_server(rospy.Duration(60.0)):
        raise SystemExit('no move_base action server')
    while not rospy.is_shutdown() and state['pose'] is None:
        rospy.sleep(0.1)

    def summarize(final):
        reach = [r for r in results if not r['unreachable']]
        ok = [r for r in reach if r['state'] == GoalStatus.SUCCEEDED]
        unr = [r for r in results if r['unreachable']]

        def stat(key, rows):
            vals = [r[key] for r in rows if r.get(key) is not None]
            return (round(float(np.mean(vals)), 3), round(float(np.max(vals)), 3)) if vals else (None, None)

        summary = {
            'label': args.label, 'goals': len(results), 'reachable': len(reach), 'succeeded': len(ok),
            'success_rate': round(len(ok) / len(reach), 3) if reach else None,
            'bumper_contacts': sum(r['bumps'] for r in results),
            'bumper_contacts_while_stopped': sum(r.get('bumps_while_stopped', 0) for r in results),
            'person_contacts': sum(len(r.get('person_contacts', [])) for r in results),
            'person_contacts_robot_moving': sum(1 for r in results for c in r.get('person_contacts', [])
                                                if c['cmd_age'] < 0.3),
            'wall_contacts': sum(len(r.get('wall_contacts', [])) for r in results),
            'wall_contacts_measured': statics is not None,
            'error_map_mean_max': stat('error_map', ok), 'error_true_mean_max': stat('error_true', ok),
            'yaw_error_map_mean_max': stat('yaw_error_map', ok),
            'path_ratio_mean_max': stat('path_ratio', ok), 'path_ratio_goal_mean_max': stat('path_ratio_goal', ok),
            'time_mean_max': stat('time', ok),
            'unreachable': len(unr), 'unreachable_aborted': sum(1 for r in unr if r['state'] == GoalStatus.ABORTED),
            'unreachable_abort_time_max': max((r['time'] for r in unr), default=None),
            'failures': [(r['goal'], r['state'], r['text']) for r in reach if r['state'] != GoalStatus.SUCCEEDED],
        }
        if final:
            print('SUMMARY ' + json.dumps(summary), flush=True)
        if args.out:
            with open(args.out, 'w') as f:
                json.dump({'summary': summary, 'results': results}, f, indent=1)

    results = []
    for k in range(args.goals):
        with lock:
            start = (state['pose'].position.x, state['pose'].position.y)
        region = truth.region_of(*start)
        unreachable = rng.random() < args.unreachable_fraction
        candidates = np.argwhere((truth.clearance >= GOAL_CLEARANCE) &
                                 ((truth.labels != region) if unreachable else (truth.labels == region)))
        if len(candidates) == 0:
            continue
        for _ in range(200):
            r, c = candidates[rng.randrange(len(candidates))]
            gx, gy = truth.world(r, c)
            if math.hypot(gx - start[0], gy - start[1]) >= args.min_distance:
                break
        gyaw = rng.uniform(-math.pi, math.pi)
        shortest = None if unreachable else truth.shortest_length(start, (gx, gy))
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = 'map'
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x = gx
        goal.target_pose.pose.position.y = gy
        goal.target_pose.pose.orientation.z = math.sin(gyaw / 2)
        goal.target_pose.pose.orientation.w = math.cos(gyaw / 2)
        with lock:
            state['travelled'] = 0.0
            bumps0, stopped0 = state['bumps'], state['bumps_stopped']
            contacts0 = len(contacts)
            walls0 = len(wall_contacts)
            bumps_log0 = len(bump_log)
        t0 = rospy.Time.now()
        client.send_goal(goal)
        finished = client.wait_for_result(rospy.Duration(args.timeout))
        if not finished:
            client.cancel_goal()
            client.wait_for_result(rospy.Duration(5.0))
        elapsed = (rospy.Time.now() - t0).to_sec()
        rospy.sleep(0.3)
        with lock:
            p = state['pose']
            travelled = state['travelled']
            bumps = state['bumps'] - bumps0
            bumps_stopped = state['bumps_stopped'] - stopped0
            goal_contacts = contacts[contacts0:]
            goal_walls = wall_contacts[walls0:]
            goal_bumps = bump_log[bumps_log0:]
        res = {'goal': [round(gx, 3), round(gy, 3), round(gyaw, 3)], 'start': [round(start[0], 3), round(start[1], 3)],
               'unreachable': unreachable, 'state': client.get_state() if finished else -1,
               'text': client.get_goal_status_text(), 'time': round(elapsed, 2), 'bumps': bumps,
               'bumps_while_stopped': bumps_stopped, 'person_contacts': goal_contacts,
               'bump_details': goal_bumps, 'wall_contacts': goal_walls}
        if not unreachable:
            try:
                t = tf.lookup_transform('map', 'base_footprint', rospy.Time(0), rospy.Duration(1.0)).transform
                res['error_map'] = round(math.hypot(t.translation.x - gx, t.translation.y - gy), 4)
                res['yaw_error_map'] = round(angle_diff(yaw_of(t.rotation), gyaw), 4)
            except tf2_ros.TransformException:
                pass
            res['error_true'] = round(math.hypot(p.position.x - gx, p.position.y - gy), 4)
            res['yaw_error_true'] = round(angle_diff(yaw_of(p.orientation), gyaw), 4)
            res['travelled'] = round(travelled, 3)
            res['shortest'] = round(shortest, 3) if shortest else None
            # Odometry drift (identity map -> odom) moves the true end point off the goal, so the ratio uses the
            # shortest path to where the robot truly ended; the goal-based one is kept for reference.
            end = (p.position.x, p.position.y)
            shortest_end = truth.shortest_length(start, end) if truth.traversable[truth.cell(*end)] else None
            res['shortest_to_end'] = round(shortest_end, 3) if shortest_end else None
            succeeded = res['state'] == GoalStatus.SUCCEEDED
            res['path_ratio'] = round(travelled / shortest_end, 3) if shortest_end and succeeded else None
            res['path_ratio_goal'] = round(travelled / shortest, 3) if shortest and succeeded else None
        results.append(res)
        print(json.dumps(res), flush=True)
        summarize(False)  # the file is complete after every goal, should the run be cut short

    summarize(True)


if __name__ == '__main__':
    main()
