"""A World at one instant: moving people placed, plus collision and visibility queries."""
import math

import numpy as np

from iana_sim.geometry import cast_rays_segments, point_segment_distances, points_in_polygon
from iana_sim.occupancy import GridQueries
from iana_sim.people import PersonTrack

_RIM_PROBES = 72    # 5 deg apart: fine enough to tell which bumper an occupancy cell touches
_NEAR_RADIUS = 1.5  # m: segments kept for contact checks around a cached centre
_NEAR_REUSE = 0.5   # m: the cache serves queries within this distance of its centre


class WorldState:
    def __init__(self, world):
        self.world = world
        self.solid = np.vstack([world.walls, world.glass, world.low])   # what the robot cannot pass
        self.grid = GridQueries(world.occupancy) if world.occupancy is not None else None
        self.tracks = [PersonTrack(p) for p in world.people]
        self.time = 0.0
        self._people = np.zeros((0, 4))   # x, y, facing yaw, radius
        self._near_center = None
        self._near = self.solid
        self._cliff_boxes = [(p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max()) for p in world.cliffs]
        self.set_time(0.0)

    def _near_segments(self, x, y):
        """Solid segments within _NEAR_RADIUS of a centre close to (x, y); beyond them the gap is at least
        _NEAR_RADIUS - _NEAR_REUSE, which is all a contact check needs to know."""
        c = self._near_center
        if c is None or math.hypot(x - c[0], y - c[1]) > _NEAR_REUSE:
            self._near_center = (x, y)
            if len(self.solid):
                dist, _ = point_segment_distances(np.array([x, y]), self.solid)
                self._near = self.solid[dist < _NEAR_RADIUS]
        return self._near

    def lidar_segments(self, beam_height):
        """Opaque segments a horizontal beam at beam_height [m] hits: walls and obstacles reaching that high."""
        key = round(beam_height, 4)
        if getattr(self, '_lidar_key', None) != key:
            w = self.world
            self._lidar_key = key
            self._lidar_segments = np.vstack([w.walls, w.low[w.low_heights >= beam_height]])
        return self._lidar_segments

    def set_time(self, t):
        self.time = t
        if self.tracks:
            rows = []
            for track in self.tracks:
                x, y, yaw, _ = track.pose(t)
                rows.append((x, y, yaw, track.spec.radius))
            self._people = np.array(rows)

    def people_poses(self):
        """(P, 4) array of x, y, facing yaw [rad], radius [m]."""
        return self._people

    def people_circles(self):
        return self._people[:, 0:2], self._people[:, 3]

    def clearance(self, x, y, radius):
        """Gap [m] between a disc of radius at (x, y) and the nearest solid thing (negative: overlapping),
        and the bearing [rad, map frame] of that thing (None when nothing is near)."""
        best, bearing = _NEAR_RADIUS - _NEAR_REUSE - radius, None
        p = np.array([x, y])
        near = self._near_segments(x, y)
        if len(near):
            dist, closest = point_segment_distances(p, near)
            i = int(np.argmin(dist))
            best = min(best, dist[i] - radius)
            bearing = math.atan2(closest[i, 1] - y, closest[i, 0] - x)
        if len(self._people):
            d = np.hypot(self._people[:, 0] - x, self._people[:, 1] - y) - self._people[:, 3] - radius
            i = int(np.argmin(d))
            if d[i] < best:
                best = d[i]
                bearing = math.atan2(self._people[i, 1] - y, self._people[i, 0] - x)
        if self.grid is not None:
            gap = self.grid.clearance(x, y) - radius
            if gap < best:
                best = gap
                bearing = self._grid_contact_bearing(x, y, radius + max(gap, 0.0) + self.grid.layer.resolution)
        return best, bearing

    def _grid_contact_bearing(self, x, y, probe_radius):
        angles = np.linspace(-math.pi, math.pi, _RIM_PROBES, endpoint=False)
        pts = np.column_stack([x + probe_radius * np.cos(angles), y + probe_radius * np.sin(angles)])
        hit = self.grid.occupied_at(pts)
        if not hit.any():
            return None
        # Mean direction of the touched probes.
        return math.atan2(np.sin(angles[hit]).sum(), np.cos(angles[hit]).sum())

    def near_cliff(self, x, y, radius):
        """True if a disc at (x, y) reaches into the bounding box of any cliff."""
        return any(x + radius >= x0 and x - radius <= x1 and y + radius >= y0 and y - radius <= y1
                   for x0, y0, x1, y1 in self._cliff_boxes)

    def in_cliff(self, points):
        """Which (N, 2) points lie over a cliff (a floor drop)."""
        points = np.atleast_2d(points)
        result = np.zeros(len(points), dtype=bool)
        for polygon, (x0, y0, x1, y1) in zip(self.world.cliffs, self._cliff_boxes):
            if (points[:, 0].max() < x0 or points[:, 0].min() > x1 or
                    points[:, 1].max() < y0 or points[:, 1].min() > y1):
                continue
            result |= points_in_polygon(points, polygon)
        return result

    def line_of_sight(self, a, b):
        """True if nothing opaque (walls, occupancy) lies between points a and b (glass is transparent)."""
        a = np.asarray(a, dtype=float)
        delta = np.asarray(b, dtype=float) - a
        length = float(np.hypot(*delta))
        if length < 1e-9:
            return True
        direction = (delta / length)[None, :]
        if len(self.world.walls):
            d, _ = cast_rays_segments(a, direction, self.world.walls, length)
            if d[0] < length - 1e-6:
                return False
        if self.grid is not None:
            d = self.grid.cast_rays(a, direction, length)
            if d[0] < length - 1e-6:
                return False
        return True
