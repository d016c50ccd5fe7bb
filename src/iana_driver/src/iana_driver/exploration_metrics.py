"""Figures of an exploration run measured against the simulator's ground truth (benchmark, no ROS):
coverage of the reachable free area, path length, contacts of the robot's body with obstacles, and the
longest interval in which the robot did not get anywhere ("stuck").
"""
import math

import cv2
import numpy as np

from iana_driver.coverage import reachable_free


class CoverageMeter:
    """Coverage of one ground-truth map; the reachable mask is computed once (it is the expensive part)."""

    def __init__(self, truth, start_xy, occupied_threshold=50):
        self.truth = truth
        self.occupied_threshold = occupied_threshold
        self.mask = reachable_free(truth, start_xy, occupied_threshold)
        rows, cols = np.nonzero(self.mask)
        self._xs = truth.origin_x + (cols + 0.5) * truth.resolution
        self._ys = truth.origin_y + (rows + 0.5) * truth.resolution
        self.area = rows.size * truth.resolution ** 2      # m^2 of reachable free ground truth
        self._beside_wall = None

    def _explored_values(self, explored):
        """explored's value per reachable truth cell (in np.nonzero(mask) order); -1 (unknown) outside it."""
        ec = np.floor((self._xs - explored.origin_x) / explored.resolution).astype(int)
        er = np.floor((self._ys - explored.origin_y) / explored.resolution).astype(int)
        inside = (er >= 0) & (er < explored.height) & (ec >= 0) & (ec < explored.width)
        values = np.full(self._xs.size, -1, dtype=np.int16)
        values[inside] = explored.data[er[inside], ec[inside]]
        return values

    def known_free(self, explored):
        """Boolean per reachable truth cell (in np.nonzero(mask) order): free in explored."""
        values = self._explored_values(explored)
        return (values >= 0) & (values < self.occupied_threshold)

    def coverage(self, explored):
        """Fraction in [0, 1] of the reachable free truth cells that explored knows as free."""
        if self._xs.size == 0 or explored is None:
            return 0.0
        return float(self.known_free(explored).sum()) / self._xs.size

    def wall_side(self):
        """Boolean per reachable truth cell: one of its 8 neighbours is a true obstacle (computed once)."""
        if self._beside_wall is None:
            occupied = (self.truth.data >= self.occupied_threshold).astype(np.uint8)
            near = cv2.dilate(occupied, np.ones((3, 3), np.uint8)).astype(bool)
            self._beside_wall = near[self.mask]
        return self._beside_wall

    def known_occupied(self, explored):
        """Boolean per reachable truth cell: occupied in explored."""
        return self._explored_values(explored) >= self.occupied_threshold

    def coverage_wall_tolerant(self, explored):
        """Like coverage, but a truth free cell beside a true obstacle (8-neighbour) that explored marks occupied
        counts as correct as well.

        The simulator's walls have no thickness and lie on cell edges: the ground truth rasterises each into the
        cells on one side, SLAM's hits fall on both sides of the line and mark both, so the strict figure counts a
        wall drawn correctly to the map's resolution as a missing row of free cells along every wall (slam_eval's
        occupied precision allows the same one cell). Always reported beside the strict figure, never instead."""
        if self._xs.size == 0 or explored is None:
            return 0.0
        ok = self.known_free(explored) | (self.known_occupied(explored) & self.wall_side())
        return float(ok.sum()) / self._xs.size


class PathLength:
    """Length [m] of a sampled 2D path; steps below min_step (pose noise) are merged into the next one."""

    def __init__(self, min_step=0.02):
        self.min_step = min_step
        self.length = 0.0
        self._last = None

    def add(self, x, y):
        if not (math.isfinite(x) and math.isfinite(y)):
            return
        if self._last is None:
            self._last = (x, y)
            return
        step = math.hypot(x - self._last[0], y - self._last[1])
        if step >= self.min_step:
            self.length += step
            self._last = (x, y)


class ContactCounter:
    """Counts contacts of the robot's disc with the ground truth's obstacles from its true pose.

    The simulator's bumpers cover only the front half, so this is the count that also sees sides and back.
    A contact starts when the body comes within `tolerance` of an obstacle and ends once it is
    `release_gap` clear of it again (one scrape along a wall is one contact).
    """

    def __init__(self, truth, robot_radius, tolerance=0.01, release_gap=0.03, occupied_threshold=50):
        free = (~truth.occupied_mask(occupied_threshold)).astype(np.uint8)
        # distance [m] from each cell centre to the nearest occupied cell centre, minus half a cell for its edge
        self._clearance = cv2.distanceTransform(free, cv2.DIST_L2, 5) * truth.resolution - truth.resolution / 2
        self.truth = truth
        self.robot_radius = robot_radius
        self.tolerance = tolerance
        self.release_gap = release_gap
        self.count = 0
        self.events = []         # (t, x, y) of each contact start
        self.in_contact = False
        self.min_gap = math.inf  # m, smallest body-to-obstacle gap seen

    def gap(self, x, y):
        """m between the robot's body at (x, y) and the nearest obstacle (negative = overlap); inf off the map."""
        cell = self.truth.to_cell(x, y)
        if cell is None:
            return math.inf
        return float(self._clearance[cell]) - self.robot_radius

    def add(self, t, x, y):
        g = self.gap(x, y)
        self.min_gap = min(self.min_gap, g)
        if not self.in_contact and g <= self.tolerance:
            self.in_contact = True
            self.count += 1
            self.events.append((t, x, y))
        elif self.in_contact and g > self.release_gap:
            self.in_contact = False


class StuckMeter:
    """Longest time [s] the robot stayed inside a disc of `radius` m (turning on the spot counts as stuck)."""

    def __init__(self, radius=0.3):
        self.radius = radius
        self._anchor = None       # (t, x, y) where the current stay began
        self._last_t = None
        self.longest = 0.0
        self.longest_at = None    # (t_start, x, y) of the longest stay

    def add(self, t, x, y):
        if self._anchor is None or math.hypot(x - self._anchor[1], y - self._anchor[2]) > self.radius:
            self._anchor = (t, x, y)
        self._last_t = t
        stay = t - self._anchor[0]
        if stay > self.longest:
            self.longest, self.longest_at = stay, self._anchor


def first_time_reaching(curve, level):
    """First t of (t, coverage, ...) samples with coverage >= level, or None."""
    for sample in curve:
        if sample[1] >= level:
            return sample[0]
    return None
