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

import cv2
import numpy as np

from iana_driver.grid import dilate, standable_mask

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
    window: bool = False        # looks out of the building (see mark_window_frontiers): visited last
    in_room: bool = False       # its goal lies in the robot's room (rooms.mark_room_frontiers): finished first
    glass_approach: float = 0.0  # m of the straight line robot -> goal near the unknown, window frontiers only
                                 # (mark_glass_approaches)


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
    h, w = standable.shape
    # Level by level over flat indices of a grid padded by one cell (no bounds checks), on a bytearray:
    # indexing numpy per cell cost 0.85 s CPU per search on the 800 x 544 freiburg79 map.
    W = w + 2
    padded = np.zeros((h + 2, w + 2), dtype=np.uint8)
    padded[1:-1, 1:-1] = standable
    todo = bytearray(padded.tobytes())
    dist = np.full((h + 2) * W, -1, dtype=np.int32)
    s = (start[0] + 1) * W + start[1] + 1
    todo[s] = 0
    level, current = 0, [s]
    offsets = (1, -1, W, -W)
    while current:
        dist[current] = level
        nxt = []
        append = nxt.append
        for i in current:
            for o in offsets:
                j = i + o
                if todo[j]:
                    todo[j] = 0
                    append(j)
        current = nxt
        level += 1
    result.distance = dist.reshape(h + 2, W)[1:-1, 1:-1].copy()
    reached = result.distance >= 0
    near = np.zeros_like(reached)
    near[1:, :] |= reached[:-1, :]
    near[:-1, :] |= reached[1:, :]
    near[:, 1:] |= reached[:, :-1]
    near[:, :-1] |= reached[:, 1:]
    result.frontier_cells = [tuple(rc) for rc in np.argwhere(near & grid.unknown_mask()).tolist()]
    return result


def blocked_by_costmap(grid, costmap, max_cost):
    """Boolean mask in grid's cells: True where costmap (a Grid, any origin/resolution) has cost >= max_cost.

    move_base refuses goals in its inscribed zone ("goal too close to an obstacle") without aborting; the
    explorer's own map does not hold the obstacles only the lidar's costmap layer sees, so goals are checked
    against move_base's costmap too. Cells unknown in the costmap are blocked (move_base rejects them: seen
    in imvs_office when its copy of the map lagged SLAM's); cells outside the costmap are not.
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
    cost = costmap.data[cr[inside], cc[inside]]
    # unknown in the costmap (its map copy lags SLAM's): move_base rejects such a goal ("in unknown space")
    out[inside] = (cost >= max_cost) | (cost < 0)
    return out


def grow(mask, diagonal):
    """mask dilated by one cell: 4-neighbours, or all 8 with diagonal."""
    out = mask.copy()
    out[1:, :] |= mask[:-1, :]
    out[:-1, :] |= mask[1:, :]
    out[:, 1:] |= mask[:, :-1]
    out[:, :-1] |= mask[:, 1:]
    if diagonal:
        out[1:, 1:] |= mask[:-1, :-1]
        out[1:, :-1] |= mask[:-1, 1:]
        out[:-1, 1:] |= mask[1:, :-1]
        out[:-1, :-1] |= mask[1:, 1:]
    return out


def _goal_cell(members, reach, centroid_rc, goal_blocked, search_cells):
    """The reached, not blocked cell closest to the cluster's centroid among the cells bordering the cluster
    (so the robot looks into the middle of the unknown area from a place it is known to fit); if all of
    those are blocked, among reached cells up to search_cells from the cluster (square rings, nearest ring
    first). None if there is none. Works on the cluster's bounding box (numpy, not per cell)."""
    h, w = reach.distance.shape
    m = np.asarray(members)
    r0, c0 = max(0, m[:, 0].min() - search_cells), max(0, m[:, 1].min() - search_cells)
    r1, c1 = min(h, m[:, 0].max() + search_cells + 1), min(w, m[:, 1].max() + search_cells + 1)
    cluster = np.zeros((r1 - r0, c1 - c0), dtype=bool)
    cluster[m[:, 0] - r0, m[:, 1] - c0] = True
    ok = reach.distance[r0:r1, c0:c1] >= 0
    if goal_blocked is not None:
        ok &= ~goal_blocked[r0:r1, c0:c1]
    rows, cols = np.indices(cluster.shape)
    # ties (centroid between two cells) go to the cell nearer to the robot along the BFS
    d2 = (rows + r0 - centroid_rc[0]) ** 2 + (cols + c0 - centroid_rc[1]) ** 2 + 1e-3 * reach.distance[r0:r1, c0:c1]
    # first the 4-neighbours, as the thesis' BFS sees them
    candidates = grow(cluster, diagonal=False) & ok
    if not candidates.any() and goal_blocked is not None:
        # Then every cell up to search_cells away, not only the nearest ring that has one: a frontier along
        # both sides of a wedge the lidar got no return from (walls beyond its 6 m) has free cells next to the
        # wedge's narrow tip at the robot, and the goal there showed nothing new (seen: the plain test room
        # "complete" after 10 s and 0.3 m); the cell nearest the centroid lies beside the wedge's middle.
        square = cluster
        for _ in range(search_cells):
            square = grow(square, diagonal=True)
        candidates = square & ok
    if candidates.any():
        i = int(np.argmin(np.where(candidates, d2, np.inf)))
        return (int(i // cluster.shape[1]) + r0, int(i % cluster.shape[1]) + c0)
    return None


def cluster_frontiers(grid, reach, min_size, goal_blocked=None, goal_search=0.2, fallback_blocked=None):
    """8-connected clusters of frontier cells of at least min_size (m); one goal per cluster, not on a
    goal_blocked cell (searched up to goal_search m from the cluster), else not on a fallback_blocked cell
    (the looser rule: a small first map has no cell far enough from the unknown, and the explorer declared
    "complete" after 12 s); clusters without a goal are dropped."""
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
        search = max(1, int(math.ceil(goal_search / res)))
        best = _goal_cell(members, reach, (cr, cc), goal_blocked, search)
        if best is None and fallback_blocked is not None:
            best = _goal_cell(members, reach, (cr, cc), fallback_blocked, search)
        if best is None:
            continue
        frontiers.append(Frontier(
            cells=members, goal_cell=best, goal=grid.to_world(*best),
            centroid=(grid.origin_x + (cc + 0.5) * res, grid.origin_y + (cr + 0.5) * res),
            path_distance=float(reach.distance[best]) * res, size=len(members) * res))
    frontiers.sort(key=lambda f: f.path_distance)
    return frontiers


def seen_through_cells(grid, cells, viewpoints, occupied_threshold, seen_range, views=6):
    """Boolean array over cells (row, col): True where the cell is still unknown although at least `views`
    viewpoints (x, y) within seen_range m had a line of sight to it over known-free cells.

    The lidar looked at such a cell and got no return: glass (the lidar sees through the imvs_office window
    front), a surface it cannot see, or a drop. SLAM leaves no-return beams out of the map, so these cells
    stay frontier for ever, and the explorer drove along the glass and into it (seen: 77 s stuck and 2
    contacts behind a desk at the window). One view is not enough: SLAM marks a cell free only after about
    four beams passed it and adds a scan only every 0.2 m of travel, so from a standing robot cells 3 m away
    stay unknown (seen: "complete" 5 s into the test room). Each cell is tested against its views + 2
    nearest viewpoints.
    """
    out = np.zeros(len(cells), dtype=bool)
    if not len(cells) or len(viewpoints) < views:
        return out
    res = grid.resolution
    rc = np.asarray(cells, dtype=float)
    vp = np.asarray(viewpoints, dtype=float)
    cxy = np.stack([grid.origin_x + (rc[:, 1] + 0.5) * res, grid.origin_y + (rc[:, 0] + 0.5) * res], axis=1)
    free = grid.free_mask(occupied_threshold)
    unknown = grid.unknown_mask()
    h, w = free.shape
    samples = max(2, int(math.ceil(seen_range / (0.5 * res))))
    edge = 2.0 * res       # m before the cell where unknown samples are allowed: SLAM's free area ends raggedly
    t = (np.arange(samples) + 0.5) / samples
    for start in range(0, len(cells), 512):           # bounds the (cells x viewpoints) distance matrix
        c = cxy[start:start + 512]
        d = np.hypot(c[:, None, 0] - vp[None, :, 0], c[:, None, 1] - vp[None, :, 1])
        k = min(views + 2, vp.shape[0])
        clear_views = np.zeros(len(c), dtype=int)
        nearest = np.argpartition(d, k - 1, axis=1)[:, :k] if vp.shape[0] > k else \
            np.tile(np.arange(vp.shape[0]), (len(c), 1))
        for j in range(nearest.shape[1]):
            idx = nearest[:, j]
            dist = d[np.arange(len(c)), idx]
            p = vp[idx]
            # points along viewpoint -> cell centre; those inside the target cell itself do not count
            xs = p[:, None, 0] + (c[:, None, 0] - p[:, None, 0]) * t[None, :]
            ys = p[:, None, 1] + (c[:, None, 1] - p[:, None, 1]) * t[None, :]
            cc = np.floor((xs - grid.origin_x) / res).astype(int)
            rr = np.floor((ys - grid.origin_y) / res).astype(int)
            target = (rr == rc[start:start + 512, None, 0].astype(int)) & \
                     (cc == rc[start:start + 512, None, 1].astype(int))
            inside = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
            ok = np.zeros(rr.shape, dtype=bool)
            ok[inside] = free[rr[inside], cc[inside]]
            near_end = (1.0 - t[None, :]) * dist[:, None] <= edge
            ragged = np.zeros(rr.shape, dtype=bool)
            ragged[inside] = unknown[rr[inside], cc[inside]]
            ok |= near_end & ragged
            clear = np.all(ok | target, axis=1)
            clear_views += clear & (dist <= seen_range) & (dist > res)
        out[start:start + 512] = clear_views >= views
    return out


def detect_frontiers(grid, robot_xy, occupied_threshold=50, robot_radius=0.22, min_size=0.3,
                     snap_radius=0.3, goal_blocked=None, goal_search=0.2, viewpoints=None, seen_range=0.0,
                     seen_views=6, fallback_blocked=None):
    """Clusters reachable from robot_xy (m); (frontiers, Reachability). goal_blocked: see cluster_frontiers.
    viewpoints: past robot positions (x, y) the map already holds the scans of; frontier cells one of them
    looked at over free cells within seen_range m are dropped (see seen_through_cells)."""
    cell = grid.to_cell(*robot_xy) if robot_xy is not None else None
    reach = reachable_frontier_cells(grid, cell, occupied_threshold, robot_radius, snap_radius)
    if viewpoints is not None and len(viewpoints) and seen_range > 0 and reach.frontier_cells:
        seen = seen_through_cells(grid, reach.frontier_cells, viewpoints, occupied_threshold, seen_range,
                                  seen_views)
        reach.frontier_cells = [c for c, s in zip(reach.frontier_cells, seen) if not s]
    return cluster_frontiers(grid, reach, min_size, goal_blocked, goal_search, fallback_blocked), reach


def occupied_envelope(grid, occupied_threshold):
    """(r0, r1, c0, c1): the bounding box (cells, inclusive) of the occupied cells, or None without any."""
    occ = np.argwhere(grid.occupied_mask(occupied_threshold))
    if not len(occ):
        return None
    (r0, c0), (r1, c1) = occ.min(axis=0), occ.max(axis=0)
    return int(r0), int(r1), int(c0), int(c1)


def mark_window_frontiers(grid, frontiers, occupied_threshold, margin, radius, room_area):
    """Set frontier.window where the frontier looks out of the building rather than into a room.

    The envelope is the bounding box of the map's occupied cells. A window frontier lies within margin m of
    the envelope's edge and has less than room_area m^2 of unknown inside the envelope within radius m of
    its centroid: beyond the glass there is only the outside, which no scan will ever map, and the strip
    between a desk and the window is small. A door into a room not yet entered has the room behind it.
    Offline on three imvs_office final maps (R 1.5 m): the 22 window-front frontiers held 1.3-2.9 m^2 of
    unknown inside the envelope, the three west rooms seen only through their doors 3.0-3.6 m^2.
    """
    env = occupied_envelope(grid, occupied_threshold) if frontiers else None
    if env is None:
        return frontiers
    r0, r1, c0, c1 = env
    res = grid.resolution
    x0, y0 = grid.origin_x + c0 * res, grid.origin_y + r0 * res
    x1, y1 = grid.origin_x + (c1 + 1) * res, grid.origin_y + (r1 + 1) * res
    unknown = grid.unknown_mask().copy()
    # only the unknown inside the envelope counts: outside it lies what no scan can map
    unknown[:r0, :] = False
    unknown[r1 + 1:, :] = False
    unknown[:, :c0] = False
    unknown[:, c1 + 1:] = False
    n = max(1, int(round(radius / res)))
    dr, dc = np.ogrid[-n:n + 1, -n:n + 1]
    disc = dr * dr + dc * dc <= n * n
    h, w = unknown.shape
    for f in frontiers:
        x, y = f.centroid
        if min(x - x0, x1 - x, y - y0, y1 - y) > margin:
            continue
        r = int(math.floor((y - grid.origin_y) / res))
        c = int(math.floor((x - grid.origin_x) / res))
        ra, rb, ca, cb = max(0, r - n), min(h, r + n + 1), max(0, c - n), min(w, c + n + 1)
        if ra >= rb or ca >= cb:
            continue
        d = disc[ra - r + n:rb - r + n, ca - c + n:cb - c + n]
        f.window = float((unknown[ra:rb, ca:cb] & d).sum()) * res * res < room_area
    return frontiers


def solid_unknown(unknown):
    """Unknown cells whose 8 neighbours are all unknown: the inside of unknown areas, not the specks between
    diverging lidar beams a few metres out."""
    return unknown & ~grow(~unknown, diagonal=True)


def keep_window_goals_clear(grid, frontiers, reach, blocked, clearance, goal_search):
    """Moves each window frontier's goal to a reached cell at least clearance m from the unknown (within goal_search
    m of the frontier, not on a blocked cell); a window frontier without such a cell is dropped.

    Behind glass the last free cell is the glass itself, which neither SLAM's map nor move_base's costmap holds:
    goals 0.3 m from the unknown put the robot's front against it (session 6, imvs_office: 6 of 16 contacts at the
    south glass, each after a window goal at the end of a run). The unknown is dilated only around the window
    frontiers (the whole office grid at this radius would cost ~0.3 s per update)."""
    windows = [f for f in frontiers if f.window]
    if not windows or clearance <= 0 or reach is None or reach.distance is None:
        return frontiers
    res = grid.resolution
    h, w = grid.data.shape
    radius = clearance / res + 1.0 + 1e-6    # from the solid unknown, one cell behind its edge; 0.6 / 0.05 < 12
    search = max(1, int(math.ceil(goal_search / res)))
    pad = search + int(math.ceil(radius)) + 2
    unknown = grid.unknown_mask()
    far = np.zeros((h, w), dtype=bool) if blocked is None else blocked.copy()
    for f in windows:
        m = np.asarray(f.cells)
        r0, c0 = max(0, m[:, 0].min() - pad), max(0, m[:, 1].min() - pad)
        r1, c1 = min(h, m[:, 0].max() + pad + 1), min(w, m[:, 1].max() + pad + 1)
        far[r0:r1, c0:c1] |= dilate(solid_unknown(unknown[r0:r1, c0:c1]), radius)
    kept = []
    for f in frontiers:
        if f.window:
            m = np.asarray(f.cells, dtype=float)
            best = _goal_cell(f.cells, reach, (m[:, 0].mean(), m[:, 1].mean()), far, search)
            if best is None:
                continue
            f.goal_cell, f.goal, f.path_distance = best, grid.to_world(*best), float(reach.distance[best]) * res
        kept.append(f)
    return kept


def mark_glass_approaches(grid, frontiers, robot_xy, clearance):
    """Sets f.glass_approach of each window frontier: the length (m) of the straight line from the robot to its goal
    that lies within clearance m of the solid unknown (the glass; SLAM leaves the band along it unknown).

    Window goals one after another along imvs_office's south glass took the robot through the strips between the
    desks and the glass, where move_base left the goals' line towards the glass, which is in no costmap (session 8:
    6 of one run's 9 contacts, all between window goals 0.6-1.2 m from the glass)."""
    windows = [f for f in frontiers if f.window]
    if not windows or clearance <= 0 or robot_xy is None:
        return
    far_from_unknown = (~solid_unknown(grid.unknown_mask())).astype(np.uint8)
    distance = cv2.distanceTransform(far_from_unknown, cv2.DIST_L2, 5) * grid.resolution
    step = grid.resolution
    for f in windows:
        length = math.hypot(f.goal[0] - robot_xy[0], f.goal[1] - robot_xy[1])
        n = max(1, int(length / step))
        near = 0
        for i in range(n + 1):
            u = i / n
            cell = grid.to_cell(robot_xy[0] + u * (f.goal[0] - robot_xy[0]), robot_xy[1] + u * (f.goal[1] - robot_xy[1]))
            if cell is not None and distance[cell] < clearance:
                near += 1
        f.glass_approach = near * length / (n + 1)
