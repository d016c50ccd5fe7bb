"""Exploration coverage: share of the ground truth's free area (reachable from the start) that the
explored map knows as free. Both grids are in the same frame (the simulator's `map` = SLAM's `map`)."""
from collections import deque

import numpy as np


def reachable_free(grid, start_xy, occupied_threshold=50):
    """Boolean mask of the grid's free cells 4-connected to start_xy."""
    free = grid.free_mask(occupied_threshold)
    out = np.zeros(free.shape, dtype=bool)
    cell = grid.to_cell(*start_xy)
    if cell is None or not free[cell]:
        return out
    h, w = free.shape
    out[cell] = True
    queue = deque([cell])
    while queue:
        r, c = queue.popleft()
        for nr, nc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            if 0 <= nr < h and 0 <= nc < w and free[nr, nc] and not out[nr, nc]:
                out[nr, nc] = True
                queue.append((nr, nc))
    return out


def coverage(truth, explored, start_xy, occupied_threshold=50):
    """Fraction in [0, 1] of truth's reachable free cells whose centre falls on a free cell of explored."""
    mask = reachable_free(truth, start_xy, occupied_threshold)
    rows, cols = np.nonzero(mask)
    if rows.size == 0:
        return 0.0
    xs = truth.origin_x + (cols + 0.5) * truth.resolution
    ys = truth.origin_y + (rows + 0.5) * truth.resolution
    ec = np.floor((xs - explored.origin_x) / explored.resolution).astype(int)
    er = np.floor((ys - explored.origin_y) / explored.resolution).astype(int)
    inside = (er >= 0) & (er < explored.height) & (ec >= 0) & (ec < explored.width)
    values = np.full(rows.size, -1, dtype=np.int16)
    values[inside] = explored.data[er[inside], ec[inside]]
    known_free = (values >= 0) & (values < occupied_threshold)
    return float(known_free.sum()) / rows.size
