"""The true map of a world as an occupancy grid, for evaluating SLAM (never for the robot's own use)."""
import math
from dataclasses import dataclass

import cv2
import numpy as np


@dataclass
class TrueMap:
    data: np.ndarray     # (H, W) int8, 0 free / 100 occupied, row 0 = lowest y (nav_msgs/OccupancyGrid order)
    resolution: float    # m per cell
    origin: tuple        # (x, y, yaw) of cell (0, 0)'s corner in the ground-truth frame (start pose = origin)


def rasterize_world(world, resolution=0.05, margin=1.0):
    """Draws walls, glass, obstacles and occupancy cells into a grid expressed relative to the start pose."""
    xmin, ymin, xmax, ymax = world.bounds()
    xmin, ymin, xmax, ymax = xmin - margin, ymin - margin, xmax + margin, ymax + margin
    width = int(math.ceil((xmax - xmin) / resolution))
    height = int(math.ceil((ymax - ymin) / resolution))
    grid = np.zeros((height, width), dtype=np.uint8)

    def to_px(x, y):
        return int(round((x - xmin) / resolution - 0.5)), int(round((y - ymin) / resolution - 0.5))

    for seg in np.vstack([world.walls, world.glass, world.low]):
        cv2.line(grid, to_px(seg[0], seg[1]), to_px(seg[2], seg[3]), 1, 1)
    layer = world.occupancy
    if layer is not None:
        iy, ix = np.nonzero(layer.occupied)
        xs = layer.origin[0] + (ix + 0.5) * layer.resolution
        ys = layer.origin[1] + (iy + 0.5) * layer.resolution
        gx = np.clip(((xs - xmin) / resolution).astype(np.int64), 0, width - 1)
        gy = np.clip(((ys - ymin) / resolution).astype(np.int64), 0, height - 1)
        grid[gy, gx] = 1
    sx, sy, syaw = world.start
    c, s = math.cos(-syaw), math.sin(-syaw)
    ox, oy = xmin - sx, ymin - sy
    origin = (c * ox - s * oy, s * ox + c * oy, -syaw)
    return TrueMap(data=(grid.astype(np.int8) * 100), resolution=resolution, origin=origin)
