"""Extended Rational Explorer (thesis 3.8.4) as a ROS-free decision core.

Each update(grid, pose, now) returns what the driving layer should do next:
  GOAL     drive to decision.goal (through move_base); keep driving while the goal stays the same
  RANDOM   drive randomly for random_duration s (the robot stands on unknown/occupied cells, or every
           reachable frontier is blacklisted); afterwards the blacklist is forgotten, since the robot
           now stands elsewhere and the map has changed
  COMPLETE no reachable frontier is left: the map is closed
  STUCK    frontiers remain but none could be reached, even after max_random_fallbacks random drives
The caller reports goal results with goal_failed()/goal_reached(); no progress toward the goal for
progress_timeout s blacklists it as well (explore_lite's rule).
"""
import math
import random

import numpy as np
from dataclasses import dataclass, field

from iana_driver.frontiers import (blocked_by_costmap, detect_frontiers, keep_window_goals_clear,
                                   mark_glass_approaches, mark_window_frontiers, solid_unknown)
from iana_driver.grid import dilate
from iana_driver.rooms import mark_room_frontiers
from iana_driver.selection import Blacklist, SelectionConfig, is_current, select_frontier

GOAL, RANDOM, COMPLETE, STUCK, WAIT = "goal", "random", "complete", "stuck", "wait"


@dataclass
class FrontierExplorerConfig:
    occupied_threshold: int = 50      # %: cells at or above are obstacles (thesis t)
    robot_radius: float = 0.22        # m: Kobuki 0.18 + margin for the 5 cm grid
    min_frontier_size: float = 0.3    # m
    snap_radius: float = 0.3          # m: how far the BFS start may move off the robot's own cell
    progress_timeout: float = 30.0    # s without getting progress_distance closer to the goal
    progress_distance: float = 0.2    # m
    blacklist_radius: float = 0.5     # m
    random_duration: float = 15.0     # s of random driving per fallback
    off_map_duration: float = 5.0     # s of random driving when the robot stands on unknown/occupied cells
    max_random_fallbacks: int = 3     # consecutive fallbacks with frontiers left before STUCK
    complete_confirmations: int = 3   # consecutive updates without a frontier before COMPLETE (WAIT before)
    max_goal_failures: int = 2        # a goal area that failed this often is given up for the whole run
    max_goal_cost: int = 99           # move_base costmap value (0..100) from which a cell is no goal (99 inscribed)
    goal_search: float = 0.8          # m: how far from its frontier a goal may move to leave a blocked cell
    goal_unknown_clearance: float = 0.3  # m from the nearest unknown cell to a goal: the body stays on known cells
    window_unknown_clearance: float = 0.6  # m, the same for window frontiers' goals (the unknown there is glass)
    goal_clearance: float = 0.35      # m from the nearest occupied cell to a goal (robot_radius only for the BFS)
    stuck_timeout: float = 30.0       # s the robot may stay within stuck_radius while driving to goals
    stuck_radius: float = 0.3         # m
    max_escapes: int = 20             # random escape drives in a row without reaching a goal before STUCK
    seen_range: float = 3.0           # m: unknown cells seen_views past poses saw over free cells this close
    seen_views: int = 6               # are no frontier (glass, drops)
    seen_delay: float = 4.0           # s a pose or reached goal must be old before it counts (SLAM map every 2 s)
    trail_spacing: float = 0.25       # m between the remembered poses
    goal_reached_radius: float = 0.4  # m: this close to a frontier goal counts as reached (no fine positioning)
    bump_escape_duration: float = 4.0  # s of random driving (it backs off first) after a bump on the way to a goal
    look_around_growth: float = 0.5   # m^2 the map must grow by when a goal chosen beside the robot is reached
    look_around_duration: float = 4.0  # s of random driving when it did not (SLAM adds no scans of a standing robot)
    last_look: bool = True            # before COMPLETE, frontiers hidden as seen-through get one visit each,
                                      # then visited frontiers that are no window one probe each (below)
    probe_reached_radius: float = 0.15  # m: a probe goal counts as reached this close (then a look-around)
    window_margin: float = 1.2        # m from the occupied cells' bounding box: a frontier there may be a window
    window_radius: float = 1.5        # m around its centroid in which the unknown inside that box is counted
    window_room_area: float = 3.0     # m^2: less unknown than this there, and it is a window (selection penalty)
    door_clearance: float = 0.65      # m: gaps narrower than twice this are doors between rooms (selection.room_bonus)
    glass_approach_distance: float = 0.9  # m from the unknown within which a window goal's approach runs along the glass
    resume_memory: float = 600.0      # s: an exploration preempted less long ago resumes with its memory (0: never)
    selection: SelectionConfig = field(default_factory=SelectionConfig)

    def validate(self):
        self.selection.validate()
        for k in ("robot_radius", "min_frontier_size", "snap_radius", "progress_timeout",
                  "progress_distance", "blacklist_radius", "random_duration", "off_map_duration", "goal_search", "stuck_timeout",
                  "stuck_radius", "seen_range", "seen_delay", "trail_spacing", "goal_reached_radius",
                  "goal_unknown_clearance", "window_unknown_clearance", "goal_clearance", "bump_escape_duration", "look_around_growth", "look_around_duration",
                  "probe_reached_radius",
                  "window_margin", "window_radius", "window_room_area", "door_clearance", "resume_memory",
                  "glass_approach_distance"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                raise ValueError("%s must be finite and >= 0" % k)
        if not 0 < self.occupied_threshold <= 100:
            raise ValueError("occupied_threshold must be in (0, 100]")
        if self.max_random_fallbacks < 0:
            raise ValueError("max_random_fallbacks must be >= 0")
        if self.max_goal_failures < 1:
            raise ValueError("max_goal_failures must be >= 1")
        if self.seen_views < 1:
            raise ValueError("seen_views must be >= 1")
        if self.max_escapes < 0:
            raise ValueError("max_escapes must be >= 0")
        if not 0 < self.max_goal_cost <= 101:
            raise ValueError("max_goal_cost must be in (0, 101] (101: never blocked)")


class _Union:
    def __init__(self, *lists):
        self.lists = lists

    def contains(self, xy):
        return any(b.contains(xy) for b in self.lists)


@dataclass
class Decision:
    kind: str
    goal: tuple = None              # (x, y) m for GOAL
    reason: str = ""
    frontiers: list = field(default_factory=list)
    duration: float = None          # s of random driving for RANDOM; None: the config's random_duration


class FrontierExplorer:
    def __init__(self, config, rng=None):
        config.validate()
        self.cfg = config
        self.rng = rng or random.Random()
        self.blacklist = Blacklist(config.blacklist_radius)   # failed goals, forgotten after a random drive
        self.visited = Blacklist(config.blacklist_radius)     # reached goals whose frontier stayed (glass)
        self.pending_visits = []        # (t, (x, y), known cells when chosen or None) reached goals, visited later
        self.looked_around = Blacklist(config.blacklist_radius)  # goals reached beside the robot, then driven off
        self._known = 0                 # known cells of the last update's map
        self._goal_known = 0            # known cells when the current goal was chosen
        self._now = 0.0                 # s, time of the last update (goal_reached has no clock)
        self.failures = Blacklist(config.blacklist_radius)    # every failed goal of the run, never forgotten
        self.given_up = Blacklist(config.blacklist_radius)    # areas failed max_goal_failures times
        self.goal = None
        self.goal_centroid = None       # (x, y) m of the current goal's frontier
        self._goal_start_distance = 0.0  # m from the robot to the goal when it was chosen
        self._best_distance = None      # m, closest the robot came to the current goal
        self._progress_time = None
        self.fallbacks = 0              # consecutive random fallbacks while frontiers remain
        self.goals_sent = 0
        self.goals_failed = 0
        self.frontiers = []
        self._empty_updates = 0
        self._stay = None               # (t, x, y) where the robot's current stay within stuck_radius began
        self.escapes = 0                # consecutive escape drives (stuck watchdog)
        self.trail = []                 # (t, x, y) poses every trail_spacing m: viewpoints for seen_through_cells
        self.goals_reached = 0
        self.start = None               # (x, y) of the first update's pose, for the selection's start term
        self.bumps = 0                  # bumper presses on the way to goals
        self._bump_escape = False       # the next update backs off (RANDOM for bump_escape_duration)
        self._escaping_bump = False     # the running random drive is such a back-off (or a look-around)
        self._look_around = False       # the next update drives off: a goal beside the robot showed nothing new
        self.probed = Blacklist(config.blacklist_radius)  # centroids of visited frontiers already probed
        self._probe_goal = None         # (x, y) of the running probe
        self.probes = 0
        self.paused_at = None           # s, when the exploration was preempted (pause), None while it runs

    def pause(self, now):
        """The exploration was preempted (the controller reads a door sign, say) and may resume later."""
        self.paused_at = now

    def resumable(self, now):
        """True while a paused exploration may continue with what it learnt (resume()).

        In the full stack the controller interrupts the exploration for every door sign (run 7: 25 times in
        2500 s); each restart forgot the visited frontiers (glass), the given-up areas and the trail of viewpoints,
        so the same window frontiers were visited again and again and the exploration never finished."""
        return self.paused_at is not None and 0 <= now - self.paused_at <= self.cfg.resume_memory

    def resume(self, now):
        """Continue after pause(): the memory of the map (visited, failed and given-up areas, probes, the trail)
        stays; what belonged to the interrupted drive (goal, progress and stuck timers, fallbacks, the blacklist,
        which random drives forget as well) starts afresh, since the robot was driven elsewhere meanwhile."""
        self.paused_at = None
        self.goal = self.goal_centroid = self._probe_goal = None
        self._best_distance, self._progress_time, self._stay = None, None, None
        self.fallbacks = self.escapes = self._empty_updates = 0
        self._bump_escape = self._escaping_bump = self._look_around = False
        self.blacklist.clear()
        self._now = now

    def _stuck(self, pose, now):
        """True once the robot has stayed within stuck_radius for stuck_timeout s (then the stay restarts)."""
        if self._stay is None or math.hypot(pose[0] - self._stay[1], pose[1] - self._stay[2]) > self.cfg.stuck_radius:
            self._stay = (now, pose[0], pose[1])
            return False
        if now - self._stay[0] < self.cfg.stuck_timeout:
            return False
        self._stay = (now, pose[0], pose[1])
        return True

    def goal_failed(self, reason=""):
        if self.goal is not None:
            self.blacklist.add(self.goal)
            self.failures.add(self.goal)
            self.goals_failed += 1
            # The thesis' fallback forgets the blacklist after each random drive; the same unreachable nook
            # (behind a chair, a gap move_base cannot pass) then cost a 30 s try after every drive (seen:
            # 140 s stuck in the test room). An area that failed repeatedly is given up.
            if self.failures.count_near(self.goal) >= self.cfg.max_goal_failures:
                self.given_up.add(self.goal)
        self.goal = None
        self._probe_goal = None

    def goal_reached(self):
        # Yamauchi's rule: a reached frontier that is still a frontier (behind glass, out of range) is not
        # visited again, or the explorer would shuttle to it for ever (thesis 3.8.3.3).
        # The visit counts only once the map can hold what the lidar saw from the goal (seen_delay: two SLAM map
        # updates): move_base reports a goal chosen next to the robot reached within a second, before SLAM
        # published the view from there, and the frontier was dropped as if it stayed behind glass.
        if self.goal is not None and self.goal == self._probe_goal:
            # at the door: drive off from here (the random explorer goes straight ahead first, into the doorway)
            self._probe_goal = None
            self._look_around = True
            self.goals_reached += 1
            self.goal = None
            return
        if self.goal is not None:
            # A goal chosen beside the robot proves nothing by being reached: it is judged by the map's growth.
            beside = self._goal_start_distance <= 2.0 * self.cfg.goal_reached_radius
            self.pending_visits.append((self._now, self.goal, self._goal_known if beside else None))
            self.goals_reached += 1
        self.goal = None
        self.fallbacks = 0
        self.escapes = 0

    def bumped(self):
        """A bumper was pressed while move_base drove to the current goal.

        move_base neither sees glass nor reacts to the bumper: at imvs_office's window front it kept pushing
        into the glass with the bumper pressed until the stuck watchdog fired, 30 s later, again and again
        (250 s lost in one run). The goal counts as failed (twice in one area: given up) and the robot backs off."""
        self.bumps += 1
        self.goal_failed("bumper pressed")
        self._bump_escape = True

    def random_done(self):
        """The random drive of a RANDOM decision is over."""
        if self._escaping_bump:
            # a back-off or look-around of a few seconds: the robot stands where it was, the blacklist still holds
            self._escaping_bump = False
            return
        self.blacklist.clear()

    def _check_progress(self, pose, now):
        d = math.hypot(pose[0] - self.goal[0], pose[1] - self.goal[1])
        if self._best_distance is None or d < self._best_distance - self.cfg.progress_distance:
            self._best_distance, self._progress_time = d, now
            return True
        return now - self._progress_time < self.cfg.progress_timeout

    def _promote_visits(self, now, resolution):
        """Reached goals seen_delay s old become visited; the younger ones, as a Blacklist.

        A goal chosen beside the robot and reached without the map growing by look_around_growth is not visited
        but answered by a look-around drive, once per place: from a standing start SLAM's map is a small disc,
        move_base reports such a goal reached at once, and its frontier made visited was lab_ipa's only one
        ("complete" at 8.4 % after 11 s)."""
        pending = Blacklist(self.cfg.blacklist_radius)
        keep = []
        for t, xy, known_then in self.pending_visits:
            if now - t < self.cfg.seen_delay:
                keep.append((t, xy, known_then))
                pending.add(xy)
            elif known_then is not None and (self._known - known_then) * resolution ** 2 < \
                    self.cfg.look_around_growth and not self.looked_around.contains(xy):
                self.looked_around.add(xy)
                self._look_around = True
            else:
                self.visited.add(xy)
        self.pending_visits = keep
        return pending

    def _hidden_frontiers(self, grid, pose, detect):
        """The frontiers the seen-through rule dropped (detection without it), minus given-up areas."""
        blocked, fallback = detect
        found, reach = detect_frontiers(grid, pose[:2], self.cfg.occupied_threshold, self.cfg.robot_radius,
                                        self.cfg.min_frontier_size, self.cfg.snap_radius, blocked,
                                        self.cfg.goal_search, None, 0.0, self.cfg.seen_views, fallback)
        found = [f for f in found if not self.given_up.contains(f.goal)]
        if self.cfg.selection.window_penalty > 0:
            mark_window_frontiers(grid, found, self.cfg.occupied_threshold, self.cfg.window_margin,
                                  self.cfg.window_radius, self.cfg.window_room_area)
            found = self._window_goals_clear(grid, found, reach, blocked)
        self._mark_room(grid, found, pose)
        return found

    def _mark_room(self, grid, frontiers, pose):
        if self.cfg.selection.room_bonus > 0 and frontiers:
            mark_room_frontiers(grid, frontiers, pose[:2], self.cfg.occupied_threshold, self.cfg.door_clearance)
        if self.cfg.selection.window_approach_penalty > 0 and frontiers:
            mark_glass_approaches(grid, frontiers, pose[:2], self.cfg.glass_approach_distance)

    def _window_goals_clear(self, grid, frontiers, reach, blocked):
        if self.cfg.window_unknown_clearance <= self.cfg.goal_unknown_clearance:
            return frontiers
        return keep_window_goals_clear(grid, frontiers, reach, blocked, self.cfg.window_unknown_clearance,
                                       self.cfg.goal_search)

    def _probe(self, grid, pose, now, costmap_blocked):
        """GOAL to the doorway of a visited frontier that is no window, or None when none is left.

        A door into a room deeper than the lidar's range looks like glass even from the goal in front of it: the
        beams through the door give no return, SLAM leaves them out, the frontier stays and is visited (houseexpo_4fe5:
        "complete" at 56.9 % with the west door's 1.80 m frontier visited from a goal 0.4 m before the door). A probe
        goes to the cell next to the frontier nearest its centroid (only move_base's costmap limits it, not the goal
        clearances) and drives off from there through the random explorer, which first goes straight on: into the
        room. Window frontiers (glass at the building's edge) are not probed: the robot would touch the glass."""
        if self._probe_goal is None:
            found, _ = detect_frontiers(grid, pose[:2], self.cfg.occupied_threshold, self.cfg.robot_radius,
                                        self.cfg.min_frontier_size, self.cfg.snap_radius, costmap_blocked,
                                        self.cfg.goal_search, None, 0.0, self.cfg.seen_views, None)
            mark_window_frontiers(grid, found, self.cfg.occupied_threshold, self.cfg.window_margin,
                                  self.cfg.window_radius, self.cfg.window_room_area)
            left = [f for f in found if self.visited.contains(f.centroid) or self.visited.contains(f.goal)]
            left = [f for f in left if not f.window and not self.probed.contains(f.centroid)
                    and not self.given_up.contains(f.goal)]
            if not left:
                return None
            f = min(left, key=lambda f: f.path_distance)
            self.probed.add(f.centroid)
            self._probe_goal = self.goal = f.goal
            self.goal_centroid = f.centroid
            self.goals_sent += 1
            self.probes += 1
            self._goal_start_distance = math.hypot(pose[0] - f.goal[0], pose[1] - f.goal[1])
            self._best_distance, self._progress_time = None, now
            self._check_progress(pose, now)
            self._empty_updates = 0
        return Decision(GOAL, goal=self._probe_goal, frontiers=self.frontiers,
                        reason="probe of a visited frontier that is no window (a door into a deep room?)")

    def _closing_note(self, grid, pose):
        """What the closed map still has (for the log): clusters without any goal cell (move_base's costmap,
        the goal clearances) and frontiers that were visited."""
        unfiltered, _ = detect_frontiers(grid, pose[:2], self.cfg.occupied_threshold, self.cfg.robot_radius,
                                         self.cfg.min_frontier_size, self.cfg.snap_radius, None,
                                         self.cfg.goal_search, None, 0.0, self.cfg.seen_views, None)
        visited = [f for f in unfiltered if self.visited.contains(f.goal)]
        return "; %d frontier clusters without a seen-through filter or goal rule, %d of them at visited goals%s" % (
            len(unfiltered), len(visited), "".join(" [(%.2f, %.2f) %.2f m%s]" % (
                f.centroid[0], f.centroid[1], f.size, " visited" if self.visited.contains(f.goal) else "")
                for f in unfiltered[:8]))

    def update(self, grid, pose, now, costmap=None):
        """pose = (x, y, yaw) in the grid's frame (m, rad); now in s; costmap: move_base's global costmap as a
        Grid (0..100) or None, used to keep goals out of its inscribed zone."""
        self._now = now
        if self.start is None:
            self.start = (pose[0], pose[1])
        if not self.trail or math.hypot(pose[0] - self.trail[-1][1], pose[1] - self.trail[-1][2]) \
                >= self.cfg.trail_spacing:
            self.trail.append((now, pose[0], pose[1]))
        viewpoints = [(x, y) for t, x, y in self.trail if t <= now - self.cfg.seen_delay]
        self._known = int(grid.data.size - np.count_nonzero(grid.unknown_mask()))
        blocked = blocked_by_costmap(grid, costmap, self.cfg.max_goal_cost) if costmap is not None else None
        fallback = blocked if blocked is not None else np.zeros(grid.data.shape, dtype=bool)
        if self.cfg.goal_unknown_clearance > 0:
            # A goal on the last free cell before the unknown put the robot's body into it; behind glass that is
            # the window itself, which neither the map nor the costmap holds (seen: the robot pushed against
            # the imvs_office window front behind a desk for 200 s).
            # Only unknown cells inside unknown areas count: the specks between diverging lidar beams a few
            # metres out would block every goal there (seen: "complete" after 10 s at the imvs_office start).
            near_unknown = dilate(solid_unknown(grid.unknown_mask()), self.cfg.goal_unknown_clearance / grid.resolution + 1.0)
            blocked = near_unknown if blocked is None else blocked | near_unknown
        if self.cfg.goal_clearance > self.cfg.robot_radius:
            # Goals in gaps the robot barely fits (the 0.6 m strip between a desk and the window) made move_base
            # oscillate there and bump for minutes; a goal beside the gap sees into it as well.
            near_wall = dilate(grid.occupied_mask(self.cfg.occupied_threshold), self.cfg.goal_clearance / grid.resolution)
            blocked = near_wall if blocked is None else blocked | near_wall
        frontiers, reach = detect_frontiers(grid, pose[:2], self.cfg.occupied_threshold,
                                            self.cfg.robot_radius, self.cfg.min_frontier_size,
                                            self.cfg.snap_radius, blocked, self.cfg.goal_search,
                                            viewpoints, self.cfg.seen_range, self.cfg.seen_views, fallback)
        frontiers = [f for f in frontiers if not self.given_up.contains(f.goal)]
        if self.cfg.selection.window_penalty > 0:
            # Goals at the window front behind desks took 130-276 s of imvs_office's 900 s and left rooms unseen
            # (the last 10 frontiers of a 94.3 % run were all there); those strips are now left for last.
            mark_window_frontiers(grid, frontiers, self.cfg.occupied_threshold, self.cfg.window_margin,
                                  self.cfg.window_radius, self.cfg.window_room_area)
            # their goals 0.3 m from the unknown were 0.3 m from the unseen glass: 6 contacts in 3 imvs_office runs
            frontiers = self._window_goals_clear(grid, frontiers, reach, blocked)
        self._mark_room(grid, frontiers, pose)
        self.frontiers = frontiers
        if self._bump_escape:
            self._bump_escape, self._escaping_bump = False, True
            self.goal = None
            return Decision(RANDOM, reason="bumper pressed on the way to a goal: backing off",
                            frontiers=frontiers, duration=self.cfg.bump_escape_duration)
        if reach.start is None:
            self.goal = None
            # A metre gets it back onto the map; the random explorer's two contacts in lab_ipa and houseexpo_4fe5
            # (fdfa01e) came 11-13 s into such drives when they lasted random_duration.
            return Decision(RANDOM, reason="the robot stands on unknown or occupied cells",
                            duration=self.cfg.off_map_duration)
        if self._stuck(pose, now):
            # The robot stood still through several goals (seen: 230 s in an imvs_office doorway, each new goal
            # failing after progress_timeout): the thesis' random driving gets it out before more goals are
            # spent. The goal is not blacklisted: it did not fail, the robot could not move at all.
            self.goal = None
            if self.escapes >= self.cfg.max_escapes:
                return Decision(STUCK, reason="the robot did not move %.1f m in %d escape drives"
                                % (self.cfg.stuck_radius, self.escapes), frontiers=frontiers)
            self.escapes += 1
            return Decision(RANDOM, reason="the robot stayed within %.1f m for %.0f s" % (
                self.cfg.stuck_radius, self.cfg.stuck_timeout), frontiers=frontiers)
        if self.goal is not None and self.goal == self._probe_goal:
            if math.hypot(pose[0] - self.goal[0], pose[1] - self.goal[1]) < self.cfg.probe_reached_radius:
                self.goal_reached()
        elif self.goal is not None and self._goal_start_distance > 2.0 * self.cfg.goal_reached_radius and \
                math.hypot(pose[0] - self.goal[0], pose[1] - self.goal[1]) < self.cfg.goal_reached_radius:
            # move_base would still position the robot to 5 cm and turn it; from here the lidar sees the same.
            # Not for a goal that was this close when chosen: from a standing start SLAM's map is a 1 m disc
            # until the robot moves or turns (it adds scans per 0.2 m / 5 deg), and "reaching" such goals at
            # once marked every frontier visited ("complete" after 5 s in the test room).
            self.goal_reached()
        if self.goal is not None and not self._check_progress(pose, now):
            self.goal_failed("no progress")
        detect = (blocked, fallback)
        pending = self._promote_visits(now, grid.resolution)
        if self._look_around:
            self._look_around, self._escaping_bump = False, True
            self.goal = None
            return Decision(RANDOM, reason="a goal beside the robot was reached and the map did not grow: looking "
                            "around", frontiers=frontiers, duration=self.cfg.look_around_duration)
        skip = _Union(self.blacklist, self.visited, pending)
        why = ""
        chosen = select_frontier(self.cfg.selection, frontiers, pose, self.goal, skip, self.rng,
                                 self.goal_centroid, self.start)
        if chosen is None and self.cfg.last_look and not [f for f in frontiers if not self.visited.contains(f.goal)]:
            # The seen-through rule cannot tell glass from a door into a room deeper than the lidar's 6 m: both
            # give no return, and SLAM leaves such beams out. houseexpo_4fe5 ended "complete" at 57 % with the
            # middle room's west door cut to below min_frontier_size by it (1.85 m without the rule, 0.30 m with
            # it, offline on the final map). Before the map counts as closed each such frontier gets one visit:
            # from a door the rooms behind it come into range; at glass the goal is reached (or bumped) and the
            # frontier stays, visited like any other.
            hidden = self._hidden_frontiers(grid, pose, detect)
            chosen = select_frontier(self.cfg.selection, hidden, pose, self.goal, skip, self.rng,
                                     self.goal_centroid, self.start)
            if chosen is not None or [f for f in hidden if pending.contains(f.goal)]:
                frontiers = self.frontiers = hidden
                why = "last look at a frontier the seen-through rule hid"
            elif not self._look_around:
                probe = self._probe(grid, pose, now, fallback)
                if probe is not None:
                    return probe
        if chosen is not None:
            self._probe_goal = None
        if chosen is None:
            self.goal = None
            left = [f for f in frontiers if not self.visited.contains(f.goal)]
            if [f for f in left if pending.contains(f.goal)]:
                # A just reached goal's frontier: the next map decides whether it is gone or stays (glass).
                self._empty_updates = 0
                return Decision(WAIT, reason="waiting for the map to show the view from the reached goal",
                                frontiers=frontiers)
            if not left:
                # One empty search can be a map in mid-update (seen: "complete" at 65 % after 10 s).
                self._empty_updates += 1
                if self._empty_updates < self.cfg.complete_confirmations:
                    return Decision(WAIT, reason="no frontier; confirming", frontiers=frontiers)
                given_up = len(self.given_up.points)
                return Decision(COMPLETE, reason="no reachable frontier left" + (
                    " (%d goal areas given up after %d failures each)" % (given_up, self.cfg.max_goal_failures)
                    if given_up else "") + self._closing_note(grid, pose), frontiers=frontiers)
            if self.fallbacks >= self.cfg.max_random_fallbacks:
                return Decision(STUCK, reason="%d frontiers left, none reachable after %d random drives"
                                % (len(frontiers), self.fallbacks), frontiers=frontiers)
            self.fallbacks += 1
            return Decision(RANDOM, reason="all %d reachable frontiers are blacklisted" % len(frontiers),
                            frontiers=frontiers)
        self._empty_updates = 0
        if self.goal is None or math.hypot(chosen.goal[0] - self.goal[0], chosen.goal[1] - self.goal[1]) \
                >= self.cfg.selection.same_goal_radius:
            if not is_current(self.cfg.selection, chosen, self.goal, self.goal_centroid):
                self.goals_sent += 1
                self._best_distance, self._progress_time = None, now
                self._goal_start_distance = math.hypot(pose[0] - chosen.goal[0], pose[1] - chosen.goal[1])
                self._goal_known = self._known
            else:
                self._best_distance = None      # the same frontier moved its goal: measure progress to the new one
            self.goal = chosen.goal
            self._check_progress(pose, now)
        self.goal_centroid = chosen.centroid
        return Decision(GOAL, goal=self.goal, frontiers=frontiers, reason=why)
