"""Where the robot should stand to read door signs it has not read yet (thesis 7.4), from the map (ROS-free).

FHNW door signs hang beside the door, on the corridor side. So candidates come from door gaps in the
occupancy grid: two collinear wall runs with a free gap of door width between them. For each door the
robot is sent in front of both jambs (the sign may be on either side), `reading_distance` from the wall on
the corridor side (the side with the longer free run along the wall), facing the wall: from there the zoom
camera (45 deg wide) sees the wall from the jamb to a metre past it. The map is first turned so that its
dominant wall direction is axis-aligned (SLAM's map frame is wherever the robot started), then wall runs
are found row by row and column by column.
"""

import math
from dataclasses import dataclass
from typing import Iterable, List, Optional, Sequence, Tuple

import cv2
import numpy as np

from .door_sign_geometry import GridMap

UNKNOWN, FREE, OCCUPIED = 0, 1, 2


@dataclass(frozen=True)
class ViewpointConfig:
    occupied_threshold: int = 65     # percent; walls (same as the mapper)
    free_threshold: int = 25         # percent; known free below (map_server's 0.25)
    min_wall_length: float = 0.3     # m; shorter occupied runs are furniture legs or noise, not a door's wall
    max_wall_thickness: float = 0.45  # m; thicker blocks are furniture or unexplored clutter
    door_min_width: float = 0.7      # m; narrower gaps are not doors (DIN 18101: 0.76 m and more)
    door_max_width: float = 1.3      # m; wider gaps are corridor junctions
    min_free_gap_share: float = 0.5  # share of the gap's cells known free: an unknown gap is an unseen wall
    sign_offset: float = 0.35        # m from the jamb to the sign centre along the wall (FHNW: beside the door)
    reading_distance: float = 1.5    # m wall to base_footprint; the zoom camera (20 deg up) sees a 1.40 m sign from 1.1 m, OCR reads 1-2 m
    min_reading_distance: float = 1.2  # m; tried when the preferred distance is blocked
    max_reading_distance: float = 2.0  # m
    robot_radius: float = 0.25       # m; Kobuki 0.18 m + margin: the viewpoint must be this far from walls
    corridor_probe: float = 8.0      # m; free run measured along the wall on each side to find the corridor
    both_sides: bool = False         # true: also the room side of each door (signs on both faces)
    done_radius: float = 0.5         # m; viewpoints this close to a visited one, or aiming this close to a read sign, are dropped
    max_visits: int = 3              # visits of a viewpoint whose sign is not settled (1 = never again; the controller reads one at most 3 times)
    retry_after_sec: float = 10.0    # s after a visit before such a viewpoint is offered again (the list must change for the controller)
    # A door is walked through: on neither side may something stand across the gap within this depth of the wall
    # face (occupied cells in half of its width or more). Furniture against a wall hides the wall behind it, and the
    # hidden piece looked like a door gap: full-stack run 7 made 3 detours (~120 s) to a cabinet in front of a
    # room's partition. 0 = no check.
    door_front_depth: float = 0.8    # m in front of the wall face (a cabinet 0.5 m deep, 0.2 m off the wall)


@dataclass(frozen=True)
class Viewpoint:
    x: float         # m, map frame: where base_footprint should stand
    y: float
    yaw: float       # rad, facing the wall
    target_x: float  # m: the wall point the camera should look at (expected sign centre)
    target_y: float
    door_x: float    # m: centre of the door gap on the wall face
    door_y: float


def classify(grid: GridMap, config: ViewpointConfig) -> np.ndarray:
    data = grid.data.astype(np.int16)
    classes = np.zeros(data.shape, np.uint8)
    classes[(data >= 0) & (data < config.free_threshold)] = FREE
    classes[data >= config.occupied_threshold] = OCCUPIED
    return classes


def dominant_angle(occupied: np.ndarray, min_length_px: int) -> Optional[float]:
    """Wall direction [rad] in pixel coordinates modulo 90 deg, from Hough segments weighted by length."""
    image = occupied.astype(np.uint8) * 255
    segments = cv2.HoughLinesP(image, 1, math.pi / 360, max(4, min_length_px), minLineLength=max(4, min_length_px),
                               maxLineGap=2)
    if segments is None:
        return None
    c = s = 0.0
    for x1, y1, x2, y2 in segments[:, 0, :]:
        length = math.hypot(x2 - x1, y2 - y1)
        angle = math.atan2(y2 - y1, x2 - x1)
        c += length * math.cos(4 * angle)
        s += length * math.sin(4 * angle)
    if math.hypot(c, s) < 1e-9:
        return None
    return math.atan2(s, c) / 4.0


class _Aligned:
    """The class image turned by -angle; converts aligned pixel coordinates back to grid pixels."""

    def __init__(self, classes: np.ndarray, angle: float):
        h, w = classes.shape
        c, s = math.cos(-angle), math.sin(-angle)
        rotation = np.array([[c, -s], [s, c]])
        corners = rotation @ np.array([[0, w - 1, 0, w - 1], [0, 0, h - 1, h - 1]], np.float64)
        offset = -corners.min(axis=1)
        size = np.ceil(corners.max(axis=1) + offset).astype(int) + 1
        self.matrix = np.hstack([rotation, offset[:, None]])
        self.inverse = np.linalg.inv(np.vstack([self.matrix, [0, 0, 1]]))[:2]
        self.image = cv2.warpAffine(classes, self.matrix, (int(size[0]), int(size[1])), flags=cv2.INTER_NEAREST,
                                    borderMode=cv2.BORDER_CONSTANT, borderValue=UNKNOWN)
        self.angle = angle

    def to_grid_pixel(self, x: float, y: float) -> Tuple[float, float]:
        col, row = self.inverse @ np.array([x, y, 1.0])
        return float(col), float(row)


@dataclass(frozen=True)
class _Run:
    x0: int
    x1: int
    y0: int
    y1: int


def _wall_runs(image: np.ndarray, config: ViewpointConfig, resolution: float) -> List[_Run]:
    """Horizontal wall runs (along x) of an aligned class image."""
    length = 2 * max(1, int(round(config.min_wall_length / resolution / 2.0))) + 1  # odd: an even kernel shifts the runs by a cell
    occupied = (image == OCCUPIED).astype(np.uint8)
    # A wall that was slanted in the grid is a staircase after turning: one row up and down joins its steps,
    # a 3-cell closing its one-cell holes; door gaps are ten cells and more, so they stay open.
    occupied = cv2.dilate(occupied, np.ones((3, 1), np.uint8))
    occupied = cv2.morphologyEx(occupied, cv2.MORPH_CLOSE, np.ones((1, 3), np.uint8))
    walls = cv2.morphologyEx(occupied, cv2.MORPH_OPEN, np.ones((1, length), np.uint8))
    count, _, stats, _ = cv2.connectedComponentsWithStats(walls, connectivity=8)
    runs = []
    max_thickness = max(1, int(round(config.max_wall_thickness / resolution)))
    for i in range(1, count):
        x, y, w, h = stats[i, :4]
        if h <= max_thickness + 2:
            runs.append(_Run(int(x), int(x + w - 1), int(y) + 1, int(y + h - 2)))  # rows without the dilation
    return runs


def _free_run(image: np.ndarray, row: int, col: int, direction: int, limit: int) -> int:
    n = 0
    h, w = image.shape
    if not 0 <= row < h:
        return 0
    col += direction
    while 0 <= col < w and n < limit and image[row, col] == FREE:
        n += 1
        col += direction
    return n


def _door_gaps(image: np.ndarray, runs: Sequence[_Run], config: ViewpointConfig, resolution: float):
    """(left run, right run) pairs with a door-wide, mostly free gap between them on a shared row band."""
    lo, hi = config.door_min_width / resolution, config.door_max_width / resolution
    gaps = []
    for a in runs:
        best = None
        for b in runs:
            if b is a or b.y1 < a.y0 or b.y0 > a.y1 or b.x0 <= a.x1:
                continue
            if best is None or b.x0 < best.x0:
                best = b
        if best is None:
            continue
        width = best.x0 - a.x1 - 1
        if not lo <= width <= hi:
            continue
        gap = image[max(a.y0, best.y0):min(a.y1, best.y1) + 1, a.x1 + 1:best.x0]
        if gap.size == 0 or np.count_nonzero(gap == OCCUPIED) > 0.1 * gap.size:
            continue  # a (half-)closed door or clutter
        if np.count_nonzero(gap == FREE) < config.min_free_gap_share * gap.size:
            continue
        gaps.append((a, best))
    return gaps


def _front_blocked(image: np.ndarray, a: _Run, b: _Run, side: int, face: float, config: ViewpointConfig,
                   resolution: float) -> bool:
    """Something stands across the gap between runs a and b: on `side`, within door_front_depth of the wall face,
    at least half of the gap's columns hold an occupied cell (a person in a door blocks less than half of it)."""
    depth = int(round(config.door_front_depth / resolution))
    if depth <= 0:
        return False
    start = int(math.floor(face + 0.5)) if side > 0 else int(math.floor(face - 0.5)) - depth + 1
    strip = image[max(0, start):max(0, start + depth), a.x1 + 1:b.x0]
    if strip.size == 0:
        return False
    blocked = np.count_nonzero((strip == OCCUPIED).any(axis=0))
    return blocked >= 0.5 * strip.shape[1]


def _viewpoints_in(image: np.ndarray, clearance: np.ndarray, config: ViewpointConfig, resolution: float):
    """Viewpoints in aligned pixel coordinates (x, y, facing_x, facing_y, target x, y, door x, y)."""
    out = []
    probe = int(round(config.corridor_probe / resolution))
    distances = [config.reading_distance]
    step = resolution
    k = 1
    while True:
        added = False
        for d in (config.reading_distance - k * step, config.reading_distance + k * step):
            if config.min_reading_distance - 1e-9 <= d <= config.max_reading_distance + 1e-9:
                distances.append(d)
                added = True
        if not added:
            break
        k += 1
    for a, b in _door_gaps(image, _wall_runs(image, config, resolution), config, resolution):
        door_x = (a.x1 + b.x0) / 2.0
        sides = []
        for side in (+1, -1):
            face = (max(a.y1, b.y1) + 0.5) if side > 0 else (min(a.y0, b.y0) - 0.5)
            row = int(round(face + side * config.reading_distance / resolution))
            run = _free_run(image, row, int(round(door_x)), +1, probe) + _free_run(image, row, int(round(door_x)), -1, probe)
            sides.append((run, side, face))
        if any(_front_blocked(image, a, b, side, face, config, resolution) for _, side, face in sides):
            continue  # furniture hides a piece of wall: no door
        sides.sort(reverse=True)
        if not config.both_sides:
            sides = sides[:1]
        for _, side, face in sides:
            for target_x in (a.x1 + 0.5 - config.sign_offset / resolution, b.x0 - 0.5 + config.sign_offset / resolution):
                for d in distances:
                    x, y = target_x, face + side * d / resolution
                    col, row = int(round(x)), int(round(y))
                    if not (0 <= row < image.shape[0] and 0 <= col < image.shape[1]):
                        continue
                    if image[row, col] == FREE and clearance[row, col] * resolution >= config.robot_radius:
                        out.append((x, y, 0.0, -float(side), target_x, face, door_x, face))
                        break
    return out


def find_viewpoints(grid: GridMap, config: ViewpointConfig = ViewpointConfig()) -> List[Viewpoint]:
    """Every door's viewpoints in the map frame, before dropping the visited and read ones."""
    classes = classify(grid, config)
    min_length = int(round(config.min_wall_length / grid.resolution))
    angle = dominant_angle(classes == OCCUPIED, min_length)
    if angle is None:
        return []
    aligned = _Aligned(classes, angle)
    result = []
    for transpose in (False, True):
        image = aligned.image.T.copy() if transpose else aligned.image
        clearance = cv2.distanceTransform((image != OCCUPIED).astype(np.uint8), cv2.DIST_L2, 5)
        for x, y, fx, fy, tx, ty, dx, dy in _viewpoints_in(image, clearance, config, grid.resolution):
            if transpose:
                x, y, fx, fy, tx, ty, dx, dy = y, x, fy, fx, ty, tx, dy, dx
            result.append(_to_map(grid, aligned, x, y, fx, fy, tx, ty, dx, dy))
    result.sort(key=lambda v: (round(v.x, 2), round(v.y, 2)))
    return result


def _to_map(grid: GridMap, aligned: _Aligned, x, y, fx, fy, tx, ty, dx, dy) -> Viewpoint:
    def world(px, py):
        col, row = aligned.to_grid_pixel(px, py)
        return grid.to_world(col, row)
    vx, vy = world(x, y)
    ax, ay = world(x + fx, y + fy)
    target = world(tx, ty)
    door = world(dx, dy)
    return Viewpoint(vx, vy, math.atan2(ay - vy, ax - vx), target[0], target[1], door[0], door[1])


def _other_face(v: Viewpoint, facing: Tuple[float, float], p: Sequence[float], reach: float, behind: float) -> bool:
    """The visited pose p stands on the far side of v's wall (seen from v), at v's door."""
    dx, dy = p[0] - v.target_x, p[1] - v.target_y
    depth = dx * facing[0] + dy * facing[1]  # > 0: beyond the wall face v looks at
    along = abs((p[0] - v.door_x) * -facing[1] + (p[1] - v.door_y) * facing[0])
    return 0.05 < depth <= behind and along < reach


def pending(viewpoints: Iterable[Viewpoint], visited: Sequence[Tuple[float, ...]],
            signs: Sequence[Tuple[float, float, float, bool]],
            config: ViewpointConfig = ViewpointConfig(), now: float = 0.0,
            unfinished: Sequence[Tuple[float, float, float]] = ()) -> List[Viewpoint]:
    """The viewpoints still worth driving to.

    visited: (x, y) or (x, y, time [s]) of each visit report. signs: (x, y, yaw out of the wall, complete)
    of the confirmed signs; complete = room number and name lines read. unfinished: (x, y, yaw) of the signs
    seen but not settled (fewer sightings than needed, no name lines, or lines not yet read alike from enough
    good views: door_sign_fusion.DoorSignMap.is_settled).
    Dropped: viewpoints within `done_radius` of a visited pose, unless an unfinished sign hangs where the
    viewpoint aims (within `done_radius` of its target, facing it), the viewpoint had fewer than `max_visits`
    visits and the last is `retry_after_sec` old: a sign read once or partly (a misreading, a frame or two in
    the dwell time, a line cut off) is then read again from there. And, for each complete sign facing the
    viewpoint, those aiming within `done_radius` of it or at its door (a door face carries one sign), except
    the viewpoint aiming at that very sign while it is unfinished: its lines are read in front of it, not from
    the next jamb. An incomplete sign (say, the room number read at a slant from the neighbouring viewpoint)
    drops nothing, so the viewpoint in front of it is still visited and the name lines are read there.
    Unless config.both_sides: viewpoints of a door whose other face had a visit (a visited pose behind the wall,
    within a door's reach along it). The corridor side is the side with the longer free run along the wall;
    once a room is explored that is sometimes the room, and the robot then went into it to look at a face
    without a sign (full-stack run 6: 5 room-side detours of ~20 s after the corridor side's visits, one of
    which saw a far plate through the door and read it as `5.2I`). Last, a jamb viewpoint waits while the other
    jamb of its door face, where an unfinished sign was seen, is pending (`_sign_jamb_first`)."""
    viewpoints = list(viewpoints)
    reach = config.door_max_width / 2.0 + config.sign_offset + config.done_radius
    behind = config.max_wall_thickness + config.max_reading_distance + config.done_radius
    kept = []
    for v in viewpoints:
        facing = (math.cos(v.yaw), math.sin(v.yaw))
        if not config.both_sides and any(_other_face(v, facing, p, reach, behind) for p in visited):
            continue

        def faces(yaw):
            return math.cos(yaw) * facing[0] + math.sin(yaw) * facing[1] < 0.0

        def at_target(x, y):
            return math.hypot(v.target_x - x, v.target_y - y) < config.done_radius

        aimed = any(faces(yaw) and at_target(x, y) for x, y, yaw in unfinished)
        visits = [p for p in visited if math.hypot(v.x - p[0], v.y - p[1]) < config.done_radius]
        if visits:
            last = max(p[2] if len(p) > 2 else float('-inf') for p in visits)
            if not aimed or len(visits) >= config.max_visits or now - last < config.retry_after_sec:
                continue
        read = False
        for x, y, yaw, complete in signs:
            if not complete or not faces(yaw):
                continue  # incomplete, or facing away: it hangs on the other face of the wall
            if at_target(x, y):
                if aimed:
                    continue  # this viewpoint's own sign, not settled yet
                read = True
                break
            if math.hypot(v.door_x - x, v.door_y - y) < reach:
                read = True
                break
        if not read:
            kept.append(v)
    return _sign_jamb_first(list(viewpoints), kept, visited, unfinished, config)


def _sign_jamb_first(viewpoints: List[Viewpoint], kept: List[Viewpoint], visited: Sequence[Tuple[float, ...]],
                     unfinished: Sequence[Tuple[float, float, float]], config: ViewpointConfig) -> List[Viewpoint]:
    """Of a door face's two jamb viewpoints, the one without a sign seen at its aim waits while the one with it can
    still come (kept now, or back for a retry: fewer than max_visits visits). The zoom camera often catches a
    plate once on the way (full-stack run 7: in 5 of its 10 detours to a jamb without a sign it had read the other
    jamb's sign within the 40 s before); once that sign is read complete the waiting viewpoint is dropped for good
    (`pending`), and once its own viewpoint has had its visits the other one comes back."""
    def facing(v, yaw):
        return math.cos(yaw) * math.cos(v.yaw) + math.sin(yaw) * math.sin(v.yaw) < 0.0

    def has_sign(v):
        return any(facing(v, yaw) and math.hypot(v.target_x - x, v.target_y - y) < config.done_radius
                   for x, y, yaw in unfinished)

    def can_come(v):
        if any(v is k for k in kept):
            return True
        visits = sum(1 for p in visited if math.hypot(v.x - p[0], v.y - p[1]) < config.done_radius)
        return visits < config.max_visits

    with_sign = [w for w in viewpoints if has_sign(w) and can_come(w)]
    out = []
    for v in kept:
        if not has_sign(v) and any(w is not v and math.cos(w.yaw - v.yaw) > 0.9
                                   and math.hypot(w.door_x - v.door_x, w.door_y - v.door_y) < config.done_radius
                                   for w in with_sign):
            continue
        out.append(v)
    return out
