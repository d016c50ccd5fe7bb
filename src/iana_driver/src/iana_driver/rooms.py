"""The robot's room: the free space it can reach without passing a door.

A door is a gap narrower than 2 * door_clearance between occupied cells. The known free cells at least
door_clearance from every occupied cell fall apart at such gaps into one component per room (corridors
included); each then grows back over the free cells near its walls and into its doorways (room_labels), and the
robot's room is the one its cell belongs to.

The selection's room_bonus uses it to finish a room before leaving it: in imvs_office the greedy choice
left corners of rooms it had entered for the end of the run, which then cost a second trip through the
corridor (session 7: rooms left for the end in most runs).
"""
import math

import cv2
import numpy as np


def room_labels(grid, occupied_threshold, door_clearance):
    """int32 (grid shape): 1.. per room, 0 for cells of no room (occupied, unknown, or more than 2 door_clearance
    along free cells from every wide cell).

    The wide cells (known free, at least door_clearance from every occupied cell) are labelled per 4-connected
    component; each label then grows cell by cell over known free cells, 2 door_clearance deep, so a cell near a
    wall or in a doorway joins the room it is nearest to along free space (a thin wall does not lead into the
    room behind it)."""
    clear_cells = door_clearance / grid.resolution
    free = grid.free_mask(occupied_threshold)
    not_occupied = (~grid.occupied_mask(occupied_threshold)).astype(np.uint8)
    clearance = cv2.distanceTransform(not_occupied, cv2.DIST_L2, 5)
    wide = (free & (clearance >= clear_cells)).astype(np.uint8)
    _, labels = cv2.connectedComponents(wide, connectivity=4, ltype=cv2.CV_32S)
    for _ in range(2 * int(math.ceil(clear_cells))):   # steps are 4-connected: room corners lie up to 2x away
        grown = labels.copy()
        for src, dst in (((slice(None), slice(1, None)), (slice(None), slice(None, -1))),
                         ((slice(None), slice(None, -1)), (slice(None), slice(1, None))),
                         ((slice(1, None), slice(None)), (slice(None, -1), slice(None))),
                         ((slice(None, -1), slice(None)), (slice(1, None), slice(None)))):
            take = (grown[dst] == 0) & free[dst] & (labels[src] > 0)
            grown[dst][take] = labels[src][take]
        if np.array_equal(grown, labels):
            break
        labels = grown
    return labels


def room_mask(grid, robot_xy, occupied_threshold, door_clearance):
    """Boolean mask (grid shape) of the robot's room, or None when it stands in no room (or door_clearance 0)."""
    if door_clearance <= 0 or robot_xy is None:
        return None
    cell = grid.to_cell(*robot_xy)
    if cell is None:
        return None
    labels = room_labels(grid, occupied_threshold, door_clearance)
    label = labels[cell]
    return None if label == 0 else labels == label


def mark_room_frontiers(grid, frontiers, robot_xy, occupied_threshold, door_clearance):
    """Sets f.in_room for each frontier whose goal lies in the robot's room; returns the room mask (or None)."""
    room = room_mask(grid, robot_xy, occupied_threshold, door_clearance)
    for f in frontiers:
        f.in_room = bool(room is not None and room[f.goal_cell[0], f.goal_cell[1]])
    return room
