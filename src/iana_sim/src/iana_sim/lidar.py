"""RPLidar A1 model: 360 beams cast against opaque walls, people and occupancy cells; glass is not seen."""
import math
from dataclasses import dataclass

import numpy as np

from iana_sim.geometry import cast_rays_circles, cast_rays_segments, point_segment_distances, wrap_angle


@dataclass
class LidarConfig:
    num_beams: int = 360                  # RPLidar A1: about 1 degree per beam in the ROS driver
    rate: float = 7.0                     # Hz, A1 default motor speed
    range_min: float = 0.15               # m, A1 spec
    range_max: float = 6.0                # m, A1 spec (white targets)
    range_noise_fraction: float = 0.005   # 1-sigma noise as a fraction of range (A1 spec: < 1 % accuracy as 2 sigma)
    dropout_probability: float = 0.005    # fraction of beams that return nothing (dark or shiny spots)
    mount_x: float = 0.0                  # m, laser origin in base_footprint (URDF: 0, 0)
    mount_y: float = 0.0
    mount_yaw: float = math.pi            # rad, URDF mounts the laser rotated 180 deg: beam 0 points backwards
    mount_height: float = 0.3902          # m above the floor (URDF: base_link 0.0102 + laser 0.38); lower
                                          # obstacles pass under the beam
    dead_angle_center: float = math.pi    # rad in the base frame: the mount column stands behind the lidar
    dead_angle_width: float = math.radians(40.0)   # rad, sector shadowed by that column (0 disables it)


class Lidar:
    """Makes LaserScan-style range arrays (REP 117: +inf no return, -inf too close, NaN invalid)."""

    def __init__(self, config):
        self.config = config
        c = config
        self.angle_min = -math.pi
        self.angle_increment = 2.0 * math.pi / c.num_beams
        self.angle_max = self.angle_min + (c.num_beams - 1) * self.angle_increment
        self.beam_angles = self.angle_min + self.angle_increment * np.arange(c.num_beams)   # laser frame
        base_angles = wrap_angle(self.beam_angles + c.mount_yaw)
        self.dead = np.abs(wrap_angle(base_angles - c.dead_angle_center)) < 0.5 * c.dead_angle_width
        self._base_cos = np.cos(base_angles)
        self._base_sin = np.sin(base_angles)

    def true_ranges(self, world_state, x, y, yaw):
        """Noise-free ranges [m] from the robot pose (x, y, yaw) (range_max where nothing is hit)."""
        c = self.config
        cos_yaw, sin_yaw = math.cos(yaw), math.sin(yaw)
        origin = np.array([x + cos_yaw * c.mount_x - sin_yaw * c.mount_y,
                           y + sin_yaw * c.mount_x + cos_yaw * c.mount_y])
        # Beam directions: the fixed base-frame directions rotated by the robot's yaw.
        directions = np.empty((c.num_beams, 2))
        directions[:, 0] = self._base_cos * cos_yaw - self._base_sin * sin_yaw
        directions[:, 1] = self._base_cos * sin_yaw + self._base_sin * cos_yaw
        walls = world_state.lidar_segments(c.mount_height)
        if len(walls):
            # Only segments that come within range can be hit; in a large office that is a small subset.
            near = point_segment_distances(origin, walls)[0] < c.range_max
            walls = walls[near]
        ranges, _ = cast_rays_segments(origin, directions, walls, c.range_max)
        centers, radii = world_state.people_circles()
        if len(centers):
            near = np.hypot(centers[:, 0] - origin[0], centers[:, 1] - origin[1]) - radii < c.range_max
            centers, radii = centers[near], radii[near]
        if len(centers):
            ranges = np.minimum(ranges, cast_rays_circles(origin, directions, centers, radii, c.range_max))
        if world_state.grid is not None:
            ranges = np.minimum(ranges, world_state.grid.cast_rays(origin, directions, c.range_max))
        return ranges

    def scan(self, world_state, x, y, yaw, rng):
        """One scan as float32 ranges with noise, dropouts, limits and the dead angle applied."""
        c = self.config
        true = self.true_ranges(world_state, x, y, yaw)
        ranges = true * (1.0 + c.range_noise_fraction * rng.standard_normal(true.shape))
        dropout = rng.random(true.shape) < c.dropout_probability
        ranges[(true >= c.range_max) | (ranges > c.range_max)] = np.inf
        ranges[ranges < c.range_min] = -np.inf
        ranges[dropout | self.dead] = np.nan
        return ranges.astype(np.float32)
