"""Viewpoints in front of door signs from door gaps in the map, and dropping visited/read ones (no ROS)."""

import math

import numpy as np
import pytest

from iana_text_recognition.door_sign_geometry import GridMap
from iana_text_recognition.sign_viewpoints import ViewpointConfig, find_viewpoints, pending


def office(resolution=0.05, angle=0.0, unknown_rooms=False):
    """A 12 m corridor (y 0-2.5 m) with one door (x 3.0-4.0) in the south wall and one (x 8.0-9.0) in the
    north wall, rooms 4 m deep behind; turned by `angle` about the origin (a map started at a slant)."""
    c, s = math.cos(angle), math.sin(angle)
    size = int(20 / resolution)
    data = np.full((size, size), -1, np.int8)
    grid = GridMap(data, resolution, -4.0, -6.0)  # cells stay axis-aligned: turned walls cut across them

    def mark(x, y, value):
        x, y = np.ravel(x), np.ravel(y)
        cols = np.floor((c * x - s * y - grid.origin_x) / resolution).astype(int)
        rows = np.floor((s * x + c * y - grid.origin_y) / resolution).astype(int)
        data[rows, cols] = value

    step = resolution / 3
    xs, ys = np.meshgrid(np.arange(0.0, 12.0, step), np.arange(-4.0, 6.5, step))
    keep = ~((ys < 0) | (ys > 2.5)) if unknown_rooms else np.ones(xs.shape, bool)
    mark(xs[keep], ys[keep], 0)
    walls = [((0.0, 0.0), (3.0, 0.0)), ((4.0, 0.0), (12.0, 0.0)), ((0.0, 2.5), (8.0, 2.5)), ((9.0, 2.5), (12.0, 2.5)),
             ((0.0, -4.0), (0.0, 6.5)), ((12.0, -4.0), (12.0, 6.5)), ((0.0, -4.0), (12.0, -4.0)),
             ((0.0, 6.5), (12.0, 6.5)), ((6.0, -4.0), (6.0, 0.0)), ((5.0, 2.5), (5.0, 6.5))]
    for (x0, y0), (x1, y1) in walls:
        t = np.linspace(0.0, 1.0, int(math.hypot(x1 - x0, y1 - y0) / step) + 1)
        mark(x0 + t * (x1 - x0), y0 + t * (y1 - y0), 100)
    return grid, (c, s)


def local(v, rot):
    c, s = rot
    return (c * v.x + s * v.y, -s * v.x + c * v.y, math.atan2(math.sin(v.yaw - math.atan2(s, c)),
                                                                   math.cos(v.yaw - math.atan2(s, c))))


@pytest.mark.parametrize('angle', [0.0, 0.3])
def test_two_viewpoints_per_door_on_the_corridor_side_facing_the_wall(angle):
    grid, rot = office(angle=angle)
    config = ViewpointConfig()
    found = [local(v, rot) for v in find_viewpoints(grid, config)]
    assert len(found) == 4, found
    south = sorted(v for v in found if v[2] < 0)   # facing the south wall
    north = sorted(v for v in found if v[2] > 0)
    assert len(south) == 2 and len(north) == 2
    # In front of each jamb + sign_offset, reading_distance from the wall, facing it.
    for (x, y, yaw), want_x in zip(south, (3.0 - 0.35, 4.0 + 0.35)):
        assert x == pytest.approx(want_x, abs=0.1) and y == pytest.approx(1.5, abs=0.1)
        assert yaw == pytest.approx(-math.pi / 2, abs=0.05)
    for (x, y, yaw), want_x in zip(north, (8.0 - 0.35, 9.0 + 0.35)):
        assert x == pytest.approx(want_x, abs=0.1) and y == pytest.approx(1.0, abs=0.1)
        assert yaw == pytest.approx(math.pi / 2, abs=0.05)


def test_room_side_only_on_request_and_unknown_doors_give_nothing():
    grid, _ = office()
    assert len(find_viewpoints(grid, ViewpointConfig(both_sides=True))) == 8
    # A gap that is unknown is a wall the lidar has not seen: no door yet.
    data = grid.data.copy()
    for x in np.arange(3.0, 4.0, 0.02):
        col, row = grid.to_cell(x, 0.0)
        data[row, col] = -1
    masked = GridMap(data, grid.resolution, grid.origin_x, grid.origin_y, grid.origin_yaw)
    assert len(find_viewpoints(masked, ViewpointConfig())) == 2


def test_blocked_reading_distance_moves_closer_within_limits():
    grid, _ = office()
    data = grid.data.copy()
    for x in np.arange(2.2, 3.2, 0.02):   # a cabinet where the south-west viewpoint would stand
        for y in np.arange(1.6, 1.9, 0.02):
            col, row = grid.to_cell(x, y)
            data[row, col] = 100
    blocked = GridMap(data, grid.resolution, grid.origin_x, grid.origin_y)
    found = [v for v in find_viewpoints(blocked, ViewpointConfig()) if v.yaw < 0]
    west = [v for v in found if v.x < 3.0]
    assert len(west) == 1 and 1.2 <= west[0].y <= 1.4, west  # closer than 1.5 m, not closer than 1.2 m


def test_empty_or_wall_free_maps_give_no_viewpoints():
    empty = GridMap(np.full((50, 50), -1, np.int8), 0.05, 0.0, 0.0)
    assert find_viewpoints(empty) == []
    free = GridMap(np.zeros((50, 50), np.int8), 0.05, 0.0, 0.0)
    assert find_viewpoints(free) == []


def test_visited_and_read_viewpoints_are_dropped():
    grid, _ = office()
    config = ViewpointConfig()
    found = find_viewpoints(grid, config)
    south_west = min(found, key=lambda v: math.hypot(v.x - 2.65, v.y - 1.5))
    left = pending(found, [(south_west.x + 0.3, south_west.y)], [], config)
    assert south_west not in left and len(left) == 3
    # A sign read beside the north door (facing the corridor, -y): both of that door's viewpoints go.
    left = pending(found, [], [(9.35, 2.5, -math.pi / 2, True)], config)
    assert len(left) == 2 and all(v.yaw < 0 for v in left)
    # The same sign read on the room side (facing +y) leaves the corridor viewpoints alone.
    assert len(pending(found, [], [(9.35, 2.5, math.pi / 2, True)], config)) == 4
    # Only its room number read (at a slant, from the other jamb): nothing dropped, its name lines are missing.
    assert len(pending(found, [], [(9.35, 2.5, -math.pi / 2, False)], config)) == 4


def test_every_sign_of_the_simulated_office_has_a_viewpoint_in_front_of_it():
    """On imvs_office's true map (iana_sim, a test dependency) each of the 11 signs is aimed at."""
    ground_truth = pytest.importorskip('iana_sim.ground_truth')
    world_loader = pytest.importorskip('iana_sim.world_loader')
    world = world_loader.load_world('imvs_office')
    truth = ground_truth.rasterize_world(world)
    sx, sy, _ = world.start
    grid = GridMap(truth.data, truth.resolution, truth.origin[0] + sx, truth.origin[1] + sy)
    config = ViewpointConfig()
    found = find_viewpoints(grid, config)
    assert len(found) == 2 * len(world.door_signs)
    for sign in world.door_signs:
        best = min(found, key=lambda v: math.hypot(v.target_x - sign.x, v.target_y - sign.y))
        # 0.15 m: the printer against the wall east of 5.2H12's door thickens that wall run (face 0.11 m out).
        assert math.hypot(best.target_x - sign.x, best.target_y - sign.y) < 0.15, sign.room
        assert math.hypot(best.x - sign.x, best.y - sign.y) == pytest.approx(config.reading_distance, abs=0.15)
        # Facing the sign's wall: opposite to the direction the plate faces.
        assert math.cos(best.yaw - sign.yaw) < -0.99, sign.room


def test_a_visited_viewpoint_of_a_sign_seen_but_not_complete_comes_back_for_a_retry():
    grid, _ = office()
    config = ViewpointConfig(max_visits=2, retry_after_sec=10.0)
    found = find_viewpoints(grid, config)
    v = found[0]
    sign = (v.target_x + 0.1, v.target_y, v.yaw + math.pi)  # hangs where v aims, facing it
    visit = [(v.x, v.y, 100.0)]
    # Read once (unconfirmed): gone right after the visit, so the controller sees it leave the list...
    assert v not in pending(found, visit, [], config, 105.0, [sign])
    # ... and back 10 s later, for a second visit.
    assert v in pending(found, visit, [], config, 110.0, [sign])
    # Not a third time.
    assert v not in pending(found, visit + [(v.x + 0.1, v.y, 130.0)], [], config, 200.0, [sign])
    # Nothing seen where it aims (the other jamb, a sign on the other face, or none): no retry.
    assert v not in pending(found, visit, [], config, 200.0, [])
    assert v not in pending(found, visit, [], config, 200.0, [(sign[0], sign[1], v.yaw)])
    far = (v.target_x + 1.5, v.target_y + 1.5, sign[2])
    assert v not in pending(found, visit, [], config, 200.0, [far])
    # A complete sign there that is settled (not in the unfinished list) drops it; an unsettled one (lines read
    # once, or partly) does not: its own viewpoint comes back like that of an unconfirmed sign.
    assert v not in pending(found, visit, [(sign[0], sign[1], sign[2], True)], config, 200.0, [])
    assert v in pending(found, visit, [(sign[0], sign[1], sign[2], True)], config, 200.0, [sign])
    # max_visits 1: the old behaviour, never again; reports without a time (x, y) count as old visits.
    assert v not in pending(found, visit, [], ViewpointConfig(max_visits=1), 200.0, [sign])
    assert v in pending(found, [(v.x, v.y)], [], config, 0.0, [sign])


def test_a_complete_but_unsettled_sign_keeps_its_own_viewpoint_and_drops_the_other_jambs():
    """Read while passing (room number and a line, at a slant): the viewpoint in front of it is still visited
    (up to max_visits), the one at the door's other jamb is not (a door face carries one sign)."""
    grid, _ = office()
    config = ViewpointConfig(max_visits=3, retry_after_sec=10.0)
    found = find_viewpoints(grid, config)
    v = found[0]
    other = min((w for w in found if w is not v and math.hypot(w.door_x - v.door_x, w.door_y - v.door_y) < 0.1),
                key=lambda w: math.hypot(w.x - v.x, w.y - v.y))
    sign = (v.target_x + 0.1, v.target_y, v.yaw + math.pi)
    complete = [(sign[0], sign[1], sign[2], True)]
    # Never visited: in front of the unsettled sign it stays, the other jamb goes; settled, both go.
    left = pending(found, [], complete, config, 0.0, [sign])
    assert v in left and other not in left
    left = pending(found, [], complete, config, 0.0, [])
    assert v not in left and other not in left
    # Visited twice without settling: a third visit, 10 s after the last; then never again.
    visits = [(v.x, v.y, 100.0), (v.x + 0.05, v.y, 150.0)]
    assert v not in pending(found, visits, complete, config, 155.0, [sign])
    assert v in pending(found, visits, complete, config, 160.0, [sign])
    assert v not in pending(found, visits + [(v.x, v.y, 200.0)], complete, config, 300.0, [sign])


def test_a_door_whose_corridor_side_was_visited_gets_no_room_side_viewpoints():
    grid, _ = office()
    config = ViewpointConfig()
    both = find_viewpoints(grid, ViewpointConfig(both_sides=True))
    corridor = find_viewpoints(grid, config)
    room = [v for v in both if v not in corridor]
    assert len(corridor) == 4 and len(room) == 4 and all(v.y < 0.0 or v.y > 2.5 for v in room)
    south_room = [v for v in room if v.y < 0.0]
    # The south door's corridor viewpoints were visited: its room side (the side find_viewpoints may pick once
    # the room is explored) is not offered; the north door's room side is.
    visited = [(v.x, v.y, 0.0) for v in corridor if v.yaw < 0.0]  # facing the south wall
    left = pending(room, visited, [], config, now=100.0)
    assert len(south_room) == 2 and not any(v in left for v in south_room)
    assert sorted(left, key=lambda v: v.x) == sorted([v for v in room if v.y > 2.5], key=lambda v: v.x)
    # The corridor viewpoints of the north door (across the corridor, not behind its wall) stay.
    assert all(v in pending(corridor, visited, [], config, now=100.0) for v in corridor if v.yaw > 0.0)
    # both_sides: signs on both faces, both are read.
    assert len(pending(room, visited, [], ViewpointConfig(both_sides=True), now=100.0)) == 4


def test_a_cabinet_hiding_a_piece_of_wall_is_no_door():
    # Full-stack run 7: a cabinet (x 17.3-17.8, y 4.2-5.4 in imvs_office's room 5.2C, 0.2 m in front of the
    # partition x = 18) hid 1.2 m of the partition; SLAM's map showed that piece as a gap seen free (through the
    # slot behind the cabinet), and the robot made 3 detours (~120 s) to look at the cabinet. In the map here: the
    # partition behind it free, the cabinet's inside unknown, its faces walls.
    ground_truth = pytest.importorskip('iana_sim.ground_truth')
    world_loader = pytest.importorskip('iana_sim.world_loader')
    world = world_loader.load_world('imvs_office')
    truth = ground_truth.rasterize_world(world)
    sx, sy, _ = world.start
    grid = GridMap(truth.data.copy(), truth.resolution, truth.origin[0] + sx, truth.origin[1] + sy)
    c0, r0 = grid.to_cell(17.3, 4.2)
    c1, r1 = grid.to_cell(17.8, 5.4)
    grid.data[r0 + 1:r1, c0 + 1:c1] = -1                    # cabinet inside
    w0, _ = grid.to_cell(17.82, 0)
    w1, _ = grid.to_cell(18.2, 0)
    grid.data[r0 + 1:r1, w0:w1] = 0                         # the partition behind it, seen free through the slot

    def at_cabinet(found):
        return [v for v in found if abs(v.door_x - 18.0) < 0.3 and 4.2 < v.door_y < 5.4]

    assert at_cabinet(find_viewpoints(grid, ViewpointConfig(door_front_depth=0.0)))  # the old rule: a door
    found = find_viewpoints(grid, ViewpointConfig())
    assert not at_cabinet(found)
    assert len(found) == 2 * len(world.door_signs)          # every real door still has its two viewpoints


def test_the_jamb_where_a_sign_was_seen_goes_first():
    # Full-stack run 7: exploring west to east, the robot reached every door's west jamb first, but every sign hangs
    # east of its door; in 5 of those 10 detours the zoom camera had read the east jamb's sign once on the way.
    grid, _ = office()
    config = ViewpointConfig()
    found = find_viewpoints(grid, config)
    south = sorted((v for v in found if v.yaw < 0), key=lambda v: v.x)   # the south door's two jambs
    west, east = south
    sign = (east.target_x + 0.05, east.target_y, east.yaw + math.pi)    # seen once, hangs where `east` aims
    listed = pending(found, [], [], config, 0.0, [sign])
    assert east in listed and west not in listed
    assert len(listed) == len(found) - 1                                # the north door is not concerned
    # The east jamb visited and its sign still unfinished: west waits while east may come back for a retry...
    visits = [(east.x, east.y, 100.0)]
    assert west not in pending(found, visits, [], config, 105.0, [sign])
    later = pending(found, visits, [], config, 111.0, [sign])
    assert east in later and west not in later
    # ... and comes back once east had all its visits.
    visits = [(east.x, east.y, t) for t in (100.0, 120.0, 140.0)]
    assert west in pending(found, visits, [], config, 200.0, [sign])
    # Read complete there: west is dropped for good (a door face carries one sign).
    done = [(sign[0], sign[1], sign[2], True)]
    assert west not in pending(found, visits, done, config, 200.0, [])
    # No sign seen at either jamb: both are offered, as before.
    assert west in pending(found, [], [], config) and east in pending(found, [], [], config)
