"""Where a read sign hangs: the camera ray through the sign's pixel meets a wall of the 2D map (thesis 7.4:
"the wall is probably already in the map; we only need to find where on it the sign is")."""

import math
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np


@dataclass(frozen=True)
class CameraModel:
    """Pinhole intrinsics [px] from sensor_msgs/CameraInfo K; distortion as in CameraInfo D (plumb_bob)."""

    fx: float
    fy: float
    cx: float
    cy: float
    distortion: Tuple[float, ...] = ()

    def ray(self, u: float, v: float) -> np.ndarray:
        """Unit direction in the optical frame (x right, y down, z forward) through pixel (u, v)."""
        if any(abs(d) > 0 for d in self.distortion):
            import cv2
            k = np.array([[self.fx, 0, self.cx], [0, self.fy, self.cy], [0, 0, 1]], np.float64)
            point = cv2.undistortPoints(np.array([[[u, v]]], np.float64), k, np.array(self.distortion, np.float64))
            x, y = point[0, 0]
        else:
            x, y = (u - self.cx) / self.fx, (v - self.cy) / self.fy
        direction = np.array([x, y, 1.0])
        return direction / np.linalg.norm(direction)


@dataclass(frozen=True)
class GridMap:
    """Occupancy grid as in nav_msgs/OccupancyGrid: data[row, col], -1 unknown, 0..100 occupied percent."""

    data: np.ndarray       # int8 or int16, shape (height, width)
    resolution: float      # m per cell
    origin_x: float        # m, map position of cell (0, 0)'s corner
    origin_y: float
    origin_yaw: float = 0.0  # rad

    def to_cell(self, x: float, y: float) -> Tuple[int, int]:
        c, s = math.cos(-self.origin_yaw), math.sin(-self.origin_yaw)
        dx, dy = x - self.origin_x, y - self.origin_y
        gx, gy = c * dx - s * dy, s * dx + c * dy
        return int(math.floor(gx / self.resolution)), int(math.floor(gy / self.resolution))

    def to_world(self, col: float, row: float) -> Tuple[float, float]:
        gx, gy = (col + 0.5) * self.resolution, (row + 0.5) * self.resolution
        c, s = math.cos(self.origin_yaw), math.sin(self.origin_yaw)
        return self.origin_x + c * gx - s * gy, self.origin_y + s * gx + c * gy

    def value(self, col: int, row: int) -> Optional[int]:
        if 0 <= row < self.data.shape[0] and 0 <= col < self.data.shape[1]:
            return int(self.data[row, col])
        return None


@dataclass(frozen=True)
class GeometryConfig:
    occupied_threshold: int = 65       # percent; cells at or above are walls (map_server's default 0.65)
    max_range: float = 5.0             # m along the floor; a zoom camera cannot read a sign farther away
    step_ratio: float = 0.25           # ray-march step as a share of the cell size (no wall skipped)
    wall_fit_radius: float = 0.35      # m; occupied cells within it give the wall's direction
    min_wall_cells: int = 4            # fewer cells: no reliable wall direction
    min_sign_height: float = 0.5       # m above the floor; outside [min, max] the ray hit the wrong thing
    max_sign_height: float = 2.5
    approach_distance: float = 1.0     # m in front of the sign (zoom-camera reading distance)
    min_approach_distance: float = 0.5  # m; closer would put the robot against the wall
    robot_radius: float = 0.2          # m; the approach position must be this far from any wall cell
    # The rays through the text's left and right edges must meet the same wall within this floor distance of the
    # centre ray's hit. A sign on a far wall seen through a door gap is cut by the jamb: its centre ray then meets
    # the near wall (the map's jamb is a cell or two wide), its other edge the far wall (full-stack run 6: 5.2H10's
    # cut plate read `5.2I` from inside room 5.2A and placed on 5.2A's wall, outvoting 5.2A's own reading).
    max_edge_depth_step: float = 0.4   # m; a whole plate at 60 deg off its normal spans ~0.15 m in depth
    # A sign hangs on a wall: the hit must lie on a straight run of wall at least this long (along the fitted wall,
    # within wall_band of it; unknown cells continue a run, a stretch of seen non-wall longer than max_wall_gap ends
    # it). A ray that meets furniture instead (the plate above it) is not placed: full-stack run 7 put a `5.2H12`
    # sign in mid-corridor on the printer's 0.8 m front face (imvs_office; the plate at 1.40 m above the 1.0 m box).
    # Door signs hang beside the door, 0.35 m from the jamb, on walls of metres; 0 = no check.
    min_wall_span: float = 1.2         # m
    wall_band: float = 0.1             # m either side of the fitted wall line (SLAM walls are 1-3 cells thick)
    max_wall_gap: float = 0.2          # m of seen non-wall a run bridges (a missing cell or two); doors are >= 0.7 m


@dataclass(frozen=True)
class SignPlacement:
    x: float
    y: float
    z: float
    yaw: float           # rad, direction out of the wall (DoorSign.pose x axis)
    approach_x: float
    approach_y: float
    approach_yaw: float  # rad, facing the sign
    distance: float      # m, camera to sign along the floor


def view_angle(placement: SignPlacement, camera_x: float, camera_y: float) -> float:
    """rad between the sign's outward normal and the floor direction from the sign to the camera (0: head-on)."""
    toward = math.atan2(camera_y - placement.y, camera_x - placement.x)
    return abs(_wrap(toward - placement.yaw))


def cast_to_wall(grid: GridMap, origin_xy: Tuple[float, float], direction_xy: Tuple[float, float],
                 config: GeometryConfig) -> Optional[Tuple[float, float, float]]:
    """Marches along a floor ray; returns (x, y, distance) of the first wall cell's near face, or None."""
    norm = math.hypot(*direction_xy)
    if norm < 1e-9:
        return None
    dx, dy = direction_xy[0] / norm, direction_xy[1] / norm
    step = grid.resolution * config.step_ratio
    t = 0.0
    while t <= config.max_range:
        x, y = origin_xy[0] + dx * t, origin_xy[1] + dy * t
        col, row = grid.to_cell(x, y)
        value = grid.value(col, row)
        if value is None:
            return None
        if value >= config.occupied_threshold:
            if t == 0.0:
                return None  # the camera stands in a wall cell: pose or map is wrong, no place to trust
            back = max(0.0, t - step / 2.0)
            return origin_xy[0] + dx * back, origin_xy[1] + dy * back, back
        t += step
    return None


def wall_normal(grid: GridMap, x: float, y: float, towards: Tuple[float, float],
                config: GeometryConfig) -> Optional[float]:
    """Yaw [rad] of the wall's normal at (x, y), pointing to the side of `towards` (the camera)."""
    col0, row0 = grid.to_cell(x, y)
    reach = int(math.ceil(config.wall_fit_radius / grid.resolution))
    points = []
    for row in range(row0 - reach, row0 + reach + 1):
        for col in range(col0 - reach, col0 + reach + 1):
            value = grid.value(col, row)
            if value is not None and value >= config.occupied_threshold:
                wx, wy = grid.to_world(col, row)
                if math.hypot(wx - x, wy - y) <= config.wall_fit_radius:
                    points.append((wx, wy))
    if len(points) < config.min_wall_cells:
        return None
    pts = np.array(points)
    centred = pts - pts.mean(axis=0)
    _, _, vt = np.linalg.svd(centred, full_matrices=False)
    along = vt[0]
    normal = np.array([-along[1], along[0]])
    if np.dot(normal, np.array(towards) - np.array([x, y])) < 0:
        normal = -normal
    return math.atan2(normal[1], normal[0])


def wall_span(grid: GridMap, x: float, y: float, yaw: float, config: GeometryConfig) -> float:
    """Length [m] of the straight wall run through the hit (x, y) whose outward normal is `yaw`, counted up to
    config.min_wall_span on each side: it goes on while a wall cell is within config.wall_band of the wall line
    or the line is not seen (unknown), and ends after more than config.max_wall_gap of the line seen non-wall
    (free or below the occupied threshold: a door, the corridor beside furniture) or at the map's edge."""
    along = (-math.sin(yaw), math.cos(yaw))
    inward = (-math.cos(yaw), -math.sin(yaw))
    step = grid.resolution / 2.0
    # The hit is the wall's near face (half a march step in front of it). Wall cells anywhere in the band count;
    # a gap needs the wall line itself (the first cell behind the face) seen non-wall: behind furniture the wall
    # line is unknown while the room beyond it is free.
    band = np.arange(-config.wall_band, config.wall_band + grid.resolution + 1e-9, step)
    line = np.arange(0.0, grid.resolution + 1e-9, step)
    steps = int(math.ceil(config.min_wall_span / step - 1e-9))
    total = 0.0
    for side in (1.0, -1.0):
        reach = 0.0
        for i in range(1, steps + 1):
            s = i * step
            px, py = x + side * s * along[0], y + side * s * along[1]

            def values(depths):
                return [grid.value(*grid.to_cell(px + d * inward[0], py + d * inward[1])) for d in depths]

            around = [v for v in values(band) if v is not None]
            if not around:
                break  # off the map
            on_line = [v for v in values(line) if v is not None]
            gap = bool(on_line) and all(0 <= v < config.occupied_threshold for v in on_line)
            if any(v >= config.occupied_threshold for v in around) or not gap:
                reach = s
            elif s - reach > config.max_wall_gap:
                break
        total += reach
    return total


def _free_around(grid: GridMap, x: float, y: float, radius: float, config: GeometryConfig) -> bool:
    col0, row0 = grid.to_cell(x, y)
    reach = int(math.ceil(radius / grid.resolution))
    for row in range(row0 - reach, row0 + reach + 1):
        for col in range(col0 - reach, col0 + reach + 1):
            value = grid.value(col, row)
            if value is None:
                return False
            wx, wy = grid.to_world(col, row)
            if value >= config.occupied_threshold and math.hypot(wx - x, wy - y) <= radius:
                return False
    return True


def edge_pixels(texts, room: str, box) -> Tuple[Tuple[float, float], Tuple[float, float]]:
    """Pixels (u, v) of the left and right edge of a group's room number at its middle height (of the group's
    box when it has no room number): the rays place_sign checks. texts: (kind, text, box, confidence) as for
    door_sign_fusion.group_texts; the room number's own box, as the group's may span a neighbour's lines."""
    for kind, text, text_box, _ in texts:
        if room and kind == 0 and text == room:  # iana_msgs/TextInImage KIND_ROOM_NUMBER
            box = text_box
            break
    middle = (box[1] + box[3]) / 2.0
    return (box[0], middle), (box[2], middle)


def cut_by_image_edge(texts, room: str, box, image_width: int, margin_px: float) -> bool:
    """The group's room number (its box when it has none) reaches within margin_px of the image's left or right
    edge: the plate may go on beyond it. In the bags of full-stack runs 5-7, 11 of 27 room numbers read there were
    wrong (`5.2H` for a cut `5.2H12`), against 21 of 451 elsewhere. image_width 0 = unknown, never cut."""
    if image_width <= 0 or margin_px < 0:
        return False
    (left, _), (right, _) = edge_pixels(texts, room, box)
    return left <= margin_px or right >= image_width - 1 - margin_px


def place_sign(grid: GridMap, camera_position: Sequence[float], ray_map: Sequence[float],
               config: GeometryConfig, edge_rays: Sequence[Sequence[float]] = ()) -> Optional[SignPlacement]:
    """Sign pose and approach pose from the camera position and the sign's ray, both in the map frame.

    edge_rays: rays (map frame) through the text's left and right edges; None if any of them meets no wall or
    one farther or nearer than config.max_edge_depth_step from the centre's hit (the text is cut by an
    occluding edge, or the centre ray missed the sign's wall). None too if the hit is not on a straight wall run
    of config.min_wall_span (wall_span)."""
    px, py, pz = camera_position
    rx, ry, rz = ray_map
    horizontal = math.hypot(rx, ry)
    if horizontal < 1e-6:
        return None
    hit = cast_to_wall(grid, (px, py), (rx, ry), config)
    if hit is None:
        return None
    x, y, distance = hit
    for edge in edge_rays:
        edge_hit = cast_to_wall(grid, (px, py), (edge[0], edge[1]), config)
        if edge_hit is None or abs(edge_hit[2] - distance) > config.max_edge_depth_step:
            return None
    z = pz + distance * rz / horizontal
    if not config.min_sign_height <= z <= config.max_sign_height:
        return None
    yaw = wall_normal(grid, x, y, (px, py), config)
    if yaw is None:
        return None
    if config.min_wall_span > 0 and wall_span(grid, x, y, yaw, config) < config.min_wall_span:
        return None  # furniture or an isolated blob, not a wall a sign hangs on
    d = config.approach_distance
    while d >= config.min_approach_distance:
        ax, ay = x + d * math.cos(yaw), y + d * math.sin(yaw)
        if _free_around(grid, ax, ay, config.robot_radius, config):
            return SignPlacement(x, y, z, yaw, ax, ay, _wrap(yaw + math.pi), distance)
        d -= grid.resolution
    return None


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


def quaternion_to_matrix(x: float, y: float, z: float, w: float) -> np.ndarray:
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if n < 1e-12:
        raise ValueError('zero quaternion')
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def yaw_to_quaternion(yaw: float) -> Tuple[float, float, float, float]:
    return 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)
