"""The static and moving content of a simulated world, independent of how it was loaded."""
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np


@dataclass
class DoorSign:
    """A plate on a wall: room number on a tiled panel, name lines below on a plain background."""
    x: float                 # m, centre of the plate (map frame)
    y: float                 # m
    yaw: float               # rad, direction the plate's face points to (its outward normal)
    height: float            # m, height of the plate centre above the floor
    room: str                # e.g. "5.2C"
    lines: List[str]         # name lines, e.g. "Hochschule für Technik FHNW"
    width: float = 0.30      # m
    plate_height: float = 0.20  # m


@dataclass
class Waypoint:
    x: float                 # m
    y: float                 # m
    pause: float = 0.0       # s, standing still on arrival
    yaw: Optional[float] = None  # rad, direction the person faces while pausing (None: keep walking direction)


@dataclass
class PersonSpec:
    """A person walking a closed loop of waypoints; faces are real photos from a folder."""
    name: str
    faces: str               # folder of face images, relative to the faces root (or absolute)
    path: List[Waypoint]
    speed: float = 0.8       # m/s walking speed
    radius: float = 0.22     # m, body radius seen by the lidar and the bumper
    height: float = 1.70     # m, top of the head
    shirt_bgr: Tuple[int, int, int] = (140, 90, 60)


@dataclass
class OccupancyLayer:
    """A map_server-style occupancy image turned into a boolean grid (row 0 = lowest y)."""
    occupied: np.ndarray     # (H, W) bool
    resolution: float        # m per cell
    origin: Tuple[float, float]  # m, map-frame position of the lower-left corner of cell (0, 0)
    source: str = ''


@dataclass
class World:
    """Everything the simulator needs to know about a world, in map-frame metres and radians."""
    name: str
    walls: np.ndarray                     # (N, 4) opaque segments, seen by lidar and cameras
    glass: np.ndarray                     # (M, 4) glass segments: solid for the robot, invisible to the lidar
    start: Tuple[float, float, float] = (0.0, 0.0, 0.0)  # x, y, yaw of base_footprint at t = 0
    wall_height: float = 2.6              # m, for the cameras
    occupancy: Optional[OccupancyLayer] = None
    door_signs: List[DoorSign] = field(default_factory=list)
    people: List[PersonSpec] = field(default_factory=list)
    cliffs: List[np.ndarray] = field(default_factory=list)  # polygons (K, 2) where the floor drops away
    low: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))   # (K, 4) obstacles lower than the walls
    low_heights: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (K,) their heights [m]
    source: str = ''

    def bounds(self):
        """Axis-aligned bounds (xmin, ymin, xmax, ymax) [m] of all geometry."""
        pts = [self.walls[:, 0:2], self.walls[:, 2:4], self.glass[:, 0:2], self.glass[:, 2:4],
               self.low[:, 0:2], self.low[:, 2:4]]
        pts += list(self.cliffs)
        if self.occupancy is not None:
            grid = self.occupancy
            h, w = grid.occupied.shape
            ox, oy = grid.origin
            pts.append(np.array([[ox, oy], [ox + w * grid.resolution, oy + h * grid.resolution]]))
        pts = [p for p in pts if len(p)]
        if not pts:
            return (-1.0, -1.0, 1.0, 1.0)
        allp = np.vstack(pts)
        return (float(allp[:, 0].min()), float(allp[:, 1].min()),
                float(allp[:, 0].max()), float(allp[:, 1].max()))
