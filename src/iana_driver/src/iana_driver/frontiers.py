"""Frontier detection and clustering (thesis 3.8.3.2, extended).

The thesis' DetectFrontiers is a 4-connected BFS from the robot's cell over free cells that collects the
unknown neighbours. Here the BFS runs over *standable* cells (free, and the robot's disc touches no
occupied cell), so every frontier found is one the robot's footprint can actually reach; the BFS also
gives the path distance to every reached cell. Frontier cells are clustered 8-connected, small clusters
dropped, and each cluster gets a goal on a reached cell next to it (known free, the robot fits there),
instead of the thesis' goal on the unknown cell itself.
"""
import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from iana_driver.grid import standable_mask

_N4 = ((1, 0), (-1, 0), (0, 1), (0, -1))
_N8 = _N4 + ((1, 1), (1, -1), (-1, 1), (-1, -1))


@dataclass
class Frontier:
    cells: list                 # [(row, col)] unknown cells of the cluster
    goal_cell: tuple            # (row, col), reached standable cell next to the cluster
    goal: tuple                 # (x, y) m, centre of goal_cell
    centroid: tuple             # (x, y) m, mean of the cluster's cells
    path_distance: float        # m, BFS distance from the robot to goal_cell
    size: float = 0.0           # m, number of cells * resolution (the frontier's length)


@dataclass
class Reachability:
    start: tuple = None         # (row, col) the BFS started from, None if the robot stands nowhere free
    distance: np.ndarray = None  # cells, -1 where not reached
    frontier_cells: list = field(default_factory=list)


def _snap_start(standable, cell, max_cells):
    """The robot's cell, or the nearest standable cell within max_cells (SLAM puts the robot next to a
    wall or the inflated disc covers its own cell); None if there is none."""
    r0, c0 = cell
    if standable[r0, c0]:
        return cell
    h, w = standable.shape
    best, best_d = None, None
    for dr in range(-max_cells, max_cells + 1):
        for dc in range(-max_cells, max_cells + 1):
            r, c = r0 + dr, c0 + dc
            d = dr * dr + dc * dc
            if 0 <= r < h and 0 <= c < w and standable[r, c] and d <= max_cells * max_cells:
                if best_d is None or d < best_d:
                    best, best_d = (r, c), d
    return best


def reachable_frontier_cells(grid, robot_cell, occupied_threshold, robot_radius, snap_radius):
    """BFS from the robot's cell over standable cells; unknown 4-neighbours of reached cells are frontier."""
    standable = standable_mask(grid, occupied_threshold, robot_radius)
    result = Reachability(distance=np.full(grid.data.shape, -1, dtype=np.int32))
    if robot_cell is None:
        return result
    start = _snap_start(standable, robot_cell, int(math.ceil(snap_radius / grid.resolution)))
    if start is None:
        return result
    result.start = start
    unknown = grid.unknown_mask()
    dist = result.distance
    seen_frontier = np.zeros(grid.data.shape, dtype=bool)
    h, w = standable.shape
    dist[start] = 0
    queue = deque([start])
    while queue:
        r, c = queue.popleft()
        d = dist[r, c] + 1
        for dr, dc in _N4:
            nr, nc = r + dr, c + dc
            if not (0 <= nr < h and 0 <= nc < w):
                continue
            if standable[nr, nc]:
                if dist[nr, nc] < 0:
                    dist[nr, nc] = d
                    queue.append((nr, nc))
            elif unknown[nr, nc] and not seen_frontier[nr, nc]:
                seen_frontier[nr, nc] = True
                result.frontier_cells.append((nr, nc))
    return result


def blocked_by_costmap(grid, costmap, max_cost):
    """Boolean mask in grid's cells: True where costmap (a Grid, any origin/resolution) has cost >= max_cost.

    move_base refuses goals in its inscribed zone ("goal too close to an obstacle") without aborting; the
    explorer's own map does not hold the obstacles only the lidar's costmap layer sees, so goals are checked
    against move_base's costmap too. Cells outside the costmap or unknown in it are not blocked.
    """
    out = np.zeros(grid.data.shape, dtype=bool)
    if costmap is None:
        return out
    rows, cols = np.indices(grid.data.shape)
    xs = grid.origin_x + (cols + 0.5) * grid.resolution
    ys = grid.origin_y + (rows + 0.5) * grid.resolution
    cc = np.floor((xs - costmap.origin_x) / costmap.resolution).astype(int)
    cr = np.floor((ys - costmap.origin_y) / costmap.resolution).astype(int)
    inside = (cr >= 0) & (cr < costmap.height) & (cc >= 0) & (cc < costmap.width)
    out[inside] = costmap.data[cr[inside], cc[inside]] >= max_cost
    return out


def _goal_cell(members, reach, centroid_rc, goal_blocked, search_cells):
    """The reached, not blocked cell closest to the cluster's centroid among the cells bordering the cluster
    (so the robot looks into the middle of the unknown area from a place it is known to fit); if all of
    those are blocked, among reached cells up to search_cells from the cluster. None if there is none."""
    h, w = reach.distance.shape
    cr, cc = centroid_rc
    for ring in range(1, search_cells + 1):
        best, best_d2 = None, None
        for r, c in members:
            for dr in range(-ring, ring + 1):
                for dc in range(-ring, ring + 1):
                    if ring == 1 and abs(dr) + abs(dc) != 1:
                        continue           # first the 4-neighbours, as the thesis' BFS sees them
                    nr, nc = r + dr, c + dc
                    if 0 <= nr < h and 0 <= nc < w and reach.distance[nr, nc] >= 0 and \
                            (goal_blocked is None or not goal_blocked[nr, nc]):
                        d2 = (nr - cr) ** 2 + (nc - cc) ** 2
                        if best_d2 is None or d2 < best_d2:
                            best, best_d2 = (nr, nc), d2
        if best is not None:
            return best
        if goal_blocked is None:
            return None
    return None


def cluster_frontiers(grid, reach, min_size, goal_blocked=None, goal_search=0.2):
    """8-connected clusters of frontier cells of at least min_size (m); one goal per cluster, not on a
    goal_blocked cell (searched up to goal_search m from the cluster); clusters without a goal are dropped."""
    cells = set(reach.frontier_cells)
    frontiers = []
    res = grid.resolution
    h, w = grid.data.shape
    while cells:
        seed = cells.pop()
        members, queue = [seed], deque([seed])
        while queue:
            r, c = queue.popleft()
            for dr, dc in _N8:
                n = (r + dr, c + dc)
                if n in cells:
                    cells.discard(n)
                    members.append(n)
                    queue.append(n)
        if len(members) * res < min_size:
            continue
        rows = np.array([m[0] for m in members], dtype=float)
        cols = np.array([m[1] for m in members], dtype=float)
        cr, cc = rows.mean(), cols.mean()
        best = _goal_cell(members, reach, (cr, cc), goal_blocked,
                          max(1, int(math.ceil(goal_search / res))))
        if best is None:
            continue
        frontiers.append(Frontier(
            cells=members, goal_cell=best, goal=grid.to_world(*best),
            centroid=(grid.origin_x + (cc + 0.5) * res, grid.origin_y + (cr + 0.5) * res),
            path_distance=float(reach.distance[best]) * res, size=len(members) * res))
    frontiers.sort(key=lambda f: f.path_distance)
    return frontiers


def detect_frontiers(grid, robot_xy, occupied_threshold=50, robot_radius=0.22, min_size=0.3,
                     snap_radius=0.3, goal_blocked=None, goal_search=0.2):
    """Clusters reachable from robot_xy (m); (frontiers, Reachability). goal_blocked: see cluster_frontiers."""
    cell = grid.to_cell(*robot_xy) if robot_xy is not None else None
    reach = reachable_frontier_cells(grid, cell, occupied_threshold, robot_radius, snap_radius)
    return cluster_frontiers(grid, reach, min_size, goal_blocked, goal_search), reach
