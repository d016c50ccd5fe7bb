"""Geometry of an occupancy grid: world <-> cell conversion and cell lookup (no ROS).

The grid follows nav_msgs/OccupancyGrid: cell (0, 0) sits at `origin`, rows run along the origin's
+y axis, values are -1 (unknown) or 0..100 (occupancy probability in percent).
"""
import math
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

UNKNOWN = -1


@dataclass(frozen=True)
class Pose2D:
    """A planar pose: x, y [m] and yaw [rad] about +z."""

    x: float
    y: float
    yaw: float


@dataclass(frozen=True)
class Grid:
    """An occupancy grid in its own frame.

    Args:
        width, height: size [cells].
        resolution: cell edge [m].
        origin: pose of cell (0, 0)'s outer corner in `frame_id`.
        data: row-major values, len == width * height.
        frame_id: the frame the grid lives in (REP 105: normally "map").
    """

    width: int
    height: int
    resolution: float
    origin: Pose2D
    data: Sequence[int]
    frame_id: str = "map"

    def world_to_cell(self, x: float, y: float) -> Optional[Tuple[int, int]]:
        """Returns (column, row) of the cell containing world point (x, y) [m], or None if outside."""
        dx, dy = x - self.origin.x, y - self.origin.y
        c, s = math.cos(self.origin.yaw), math.sin(self.origin.yaw)
        # Rotate into the grid's axes (inverse of the origin rotation).
        gx, gy = c * dx + s * dy, -s * dx + c * dy
        col = math.floor(gx / self.resolution)
        row = math.floor(gy / self.resolution)
        if 0 <= col < self.width and 0 <= row < self.height:
            return col, row
        return None

    def cell_to_world(self, col: float, row: float) -> Tuple[float, float]:
        """Returns the world point [m] at fractional cell coordinates (col, row)."""
        gx, gy = col * self.resolution, row * self.resolution
        c, s = math.cos(self.origin.yaw), math.sin(self.origin.yaw)
        return self.origin.x + c * gx - s * gy, self.origin.y + s * gx + c * gy

    def value_at(self, x: float, y: float) -> Optional[int]:
        """Returns the cell value at world point (x, y) [m], or None if outside the grid."""
        cell = self.world_to_cell(x, y)
        if cell is None:
            return None
        return int(self.data[cell[1] * self.width + cell[0]])


def yaw_from_quaternion(x: float, y: float, z: float, w: float) -> float:
    """Returns the rotation about +z [rad] of a quaternion (the planar part of its orientation)."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def quaternion_from_yaw(yaw: float) -> Tuple[float, float, float, float]:
    """Returns (x, y, z, w) of the rotation by `yaw` [rad] about +z."""
    return 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)


def compose(a: Pose2D, b: Pose2D) -> Pose2D:
    """Returns a * b: pose b (given in frame a) expressed in a's parent frame."""
    c, s = math.cos(a.yaw), math.sin(a.yaw)
    yaw = math.atan2(math.sin(a.yaw + b.yaw), math.cos(a.yaw + b.yaw))
    return Pose2D(a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, yaw)
