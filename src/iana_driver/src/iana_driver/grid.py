"""Occupancy grid in plain numpy (row = y, column = x), with the ROS OccupancyGrid conventions."""
import math
from dataclasses import dataclass

import numpy as np

UNKNOWN = -1


@dataclass
class Grid:
    data: np.ndarray        # int8/int16 (height, width): -1 unknown, 0..100 occupancy probability in %
    resolution: float       # m per cell
    origin_x: float = 0.0   # m, world position of cell (0, 0)'s corner
    origin_y: float = 0.0

    @staticmethod
    def from_flat(flat, width, height, resolution, origin_x, origin_y):
        data = np.asarray(flat, dtype=np.int16).reshape(height, width)
        return Grid(data, float(resolution), float(origin_x), float(origin_y))

    @property
    def height(self):
        return self.data.shape[0]

    @property
    def width(self):
        return self.data.shape[1]

    def to_cell(self, x, y):
        """(row, col) of the cell holding world point (x, y), or None if outside."""
        if not (math.isfinite(x) and math.isfinite(y)):
            return None
        c = int(math.floor((x - self.origin_x) / self.resolution))
        r = int(math.floor((y - self.origin_y) / self.resolution))
        if 0 <= r < self.height and 0 <= c < self.width:
            return r, c
        return None

    def to_world(self, r, c):
        """Centre of cell (row, col) in metres."""
        return (self.origin_x + (c + 0.5) * self.resolution, self.origin_y + (r + 0.5) * self.resolution)

    def free_mask(self, occupied_threshold):
        return (self.data >= 0) & (self.data < occupied_threshold)

    def occupied_mask(self, occupied_threshold):
        return self.data >= occupied_threshold

    def unknown_mask(self):
        return self.data < 0


def dilate(mask, radius_cells):
    """Boolean dilation by a disc of radius_cells (cells), numpy shifts only."""
    out = mask.copy()
    rad = int(math.ceil(radius_cells))
    h, w = mask.shape
    for dr in range(-rad, rad + 1):
        for dc in range(-rad, rad + 1):
            if (dr == 0 and dc == 0) or dr * dr + dc * dc > radius_cells * radius_cells:
                continue
            src = mask[max(0, -dr):h - max(0, dr), max(0, -dc):w - max(0, dc)]
            out[max(0, dr):h - max(0, -dr), max(0, dc):w - max(0, -dc)] |= src
    return out


def standable_mask(grid, occupied_threshold, robot_radius):
    """Known-free cells where the robot's disc of robot_radius (m) touches no occupied cell."""
    blocked = dilate(grid.occupied_mask(occupied_threshold), robot_radius / grid.resolution)
    return grid.free_mask(occupied_threshold) & ~blocked
