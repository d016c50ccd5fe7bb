"""Choosing one frontier: cost, hysteresis and blacklist.

cost = distance_weight * path_distance [m]
       - gain_weight * size [m of frontier, a proxy for the unknown area seen on arrival]
       + heading_weight * |heading change to the goal| [rad]
       + window_penalty if the frontier looks out of the building (frontiers.mark_window_frontiers)
       + window_approach_penalty * the straight line's length near the glass [m] (window frontiers only,
         frontiers.mark_glass_approaches): the next window goal is not the one along the glass
       + start_weight * straight distance from the frontier's goal to the start [m]
       - room_bonus if the frontier's goal lies in the robot's room (rooms.py: no door between them) and it is
         no window frontier (the strips between desks and the glass stay last: with the bonus one imvs_office
         run spent 90 s and two bumper presses at the south glass of the room it was in)
Lowest wins. The current goal's cost is lowered by hysteresis_bonus while its frontier exists, so the
explorer does not flip between two nearly equal frontiers as the map grows (the thesis' oscillation in
corridors, 7.3/8.2). "nearest" takes the smallest path distance (thesis "closest"); "random" draws a
frontier with probability proportional to its size (like the thesis picking a random frontier point).
"""
import math
from dataclasses import dataclass, field

STRATEGIES = ("cost", "nearest", "random")


@dataclass
class SelectionConfig:
    strategy: str = "cost"
    distance_weight: float = 1.0    # 1/m
    gain_weight: float = 0.5        # 1/m
    heading_weight: float = 0.3     # 1/rad
    hysteresis_bonus: float = 1.0   # cost units kept by the current goal
    same_goal_radius: float = 0.5   # m: a frontier goal this close to the current one is "the same"
    window_penalty: float = 10.0    # cost units added to a window frontier: rooms within 10 m come first
    start_weight: float = 0.0       # 1/m of the goal's distance from the start: areas near it are finished first
    room_bonus: float = 0.0         # cost units taken off a frontier in the robot's room: a room is finished first
    window_approach_penalty: float = 0.0  # 1/m of a window goal's straight approach near the glass

    def validate(self):
        if self.strategy not in STRATEGIES:
            raise ValueError("strategy must be one of %s, not %r" % (", ".join(STRATEGIES), self.strategy))
        for k in ("distance_weight", "gain_weight", "heading_weight", "hysteresis_bonus", "same_goal_radius",
                  "window_penalty", "start_weight", "room_bonus", "window_approach_penalty"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                raise ValueError("%s must be finite and >= 0" % k)


def heading_change(robot_pose, goal):
    """|angle| (rad) between the robot's heading and the bearing to goal; robot_pose = (x, y, yaw)."""
    x, y, yaw = robot_pose
    bearing = math.atan2(goal[1] - y, goal[0] - x)
    return abs(math.atan2(math.sin(bearing - yaw), math.cos(bearing - yaw)))


def frontier_cost(cfg, frontier, robot_pose, start=None):
    """start: (x, y) where the exploration began, or None (no start term)."""
    c = (cfg.distance_weight * frontier.path_distance - cfg.gain_weight * frontier.size
         + cfg.heading_weight * heading_change(robot_pose, frontier.goal)
         + (cfg.window_penalty if getattr(frontier, "window", False) else 0.0)
         + cfg.window_approach_penalty * getattr(frontier, "glass_approach", 0.0)
         - (cfg.room_bonus if getattr(frontier, "in_room", False) and not getattr(frontier, "window", False)
            else 0.0))
    if start is not None:
        # The greedy choice followed imvs_office's corridor away from the start and left the rooms beside it
        # for the end (4 of 7 runs of 900 s never entered one to three of them: 74-87 %); a rise in cost with
        # the distance from the start finishes the rooms passed first.
        c += cfg.start_weight * _dist(frontier.goal, start)
    return c


def _dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


@dataclass
class Blacklist:
    """Goals that failed or made no progress; a frontier whose goal lies within radius is skipped."""
    radius: float = 0.5             # m
    points: list = field(default_factory=list)

    def add(self, xy):
        self.points.append((float(xy[0]), float(xy[1])))

    def contains(self, xy):
        return any(_dist(p, xy) < self.radius for p in self.points)

    def count_near(self, xy):
        return sum(1 for p in self.points if _dist(p, xy) < self.radius)

    def clear(self):
        self.points.clear()


def is_current(cfg, frontier, current_goal, current_centroid=None):
    """The frontier is the one the robot drives to: its goal within same_goal_radius of the current goal, or
    its centroid within 2 * same_goal_radius of the current one (a frontier shrinking as the robot looks into
    a room moves its goal by more than a metre; without this the explorer flipped between two rooms every
    few seconds in imvs_office)."""
    if current_goal is None:
        return False
    if _dist(frontier.goal, current_goal) < cfg.same_goal_radius:
        return True
    centroid = getattr(frontier, "centroid", None)
    return current_centroid is not None and centroid is not None and \
        _dist(centroid, current_centroid) < 2.0 * cfg.same_goal_radius


def select_frontier(cfg, frontiers, robot_pose, current_goal=None, blacklist=None, rng=None, current_centroid=None,
                    start=None):
    """The frontier to drive to, or None when every one is blacklisted (or there is none)."""
    candidates = [f for f in frontiers if blacklist is None or not blacklist.contains(f.goal)]
    if not candidates:
        return None
    if cfg.strategy == "nearest":
        return min(candidates, key=lambda f: f.path_distance)
    if cfg.strategy == "random":
        total = sum(f.size for f in candidates)
        pick = (rng.random() if rng else 0.5) * total
        for f in candidates:
            pick -= f.size
            if pick <= 0:
                return f
        return candidates[-1]

    def cost(f):
        c = frontier_cost(cfg, f, robot_pose, start)
        if is_current(cfg, f, current_goal, current_centroid):
            c -= cfg.hysteresis_bonus
        return c
    return min(candidates, key=cost)
