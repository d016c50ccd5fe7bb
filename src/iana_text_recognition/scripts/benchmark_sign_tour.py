#!/usr/bin/env python3
"""A scripted sign tour of a simulator world without ROS: viewpoints -> zoom frames -> reading -> placement
-> fusion -> labels -> GoToLabel resolution, with the mapper's own core code.

The world's true occupancy grid stands in for the SLAM map (no exploration, no SLAM, no driving: the robot
is put at each viewpoint with a pose error like navigation's goal tolerance, and the mapper places with the
pose it believes, i.e. the viewpoint). The tour visits the nearest pending viewpoint until none is left.
Each label is then checked: right text, within 0.5 m of the true sign, and its approach pose reachable
from the start on the grid inflated by the robot radius (what GoToLabel would send to go_to).
Figures only. Needs iana_sim on the PYTHONPATH:
    PYTHONPATH=src/iana_sim/src:$PYTHONPATH nice -n 10 python3 src/iana_text_recognition/scripts/benchmark_sign_tour.py
"""

import argparse
import collections
import math
import os
import sys
import time

import cv2
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))

from iana_text_recognition.door_sign_fusion import (KIND_ROOM_NUMBER, DoorSignMap, FusionConfig, Sighting,  # noqa: E402
                                                    find_label, group_texts)
from iana_text_recognition.door_sign_geometry import (CameraModel, GeometryConfig, GridMap, edge_pixels,  # noqa: E402
                                                      place_sign)
from iana_text_recognition.lexicon import load_word_list  # noqa: E402
from iana_text_recognition.sign_reader import ReaderConfig, build_reader  # noqa: E402
from iana_text_recognition.sign_viewpoints import ViewpointConfig, find_viewpoints, pending  # noqa: E402
from iana_text_recognition.text_recognition_config import DEFAULT_ROOM_PATTERNS  # noqa: E402


def optical_to_world(ray, yaw, pitch):
    """Inverse of iana_sim.camera_model.world_to_optical for a direction."""
    ox, oy, oz = ray
    c, s = math.cos(pitch), math.sin(pitch)
    forward, down = -oy * s + oz * c, oy * c + oz * s
    return np.array([forward * math.cos(yaw) + ox * math.sin(yaw), forward * math.sin(yaw) - ox * math.cos(yaw), -down])


def reachable_cells(grid, start, robot_radius, occupied_threshold=65):
    """Cells a robot of `robot_radius` can reach from `start` (8-connected flood fill of the inflated map)."""
    free = (grid.data >= 0) & (grid.data < occupied_threshold)
    clearance = cv2.distanceTransform(free.astype(np.uint8), cv2.DIST_L2, 5) * grid.resolution
    passable = (free & (clearance >= robot_radius)).astype(np.uint8)
    col, row = grid.to_cell(*start)
    _, labels = cv2.connectedComponents(passable, connectivity=8)
    return labels == labels[row, col] if passable[row, col] else np.zeros_like(passable, bool)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--world', default='imvs_office')
    parser.add_argument('--frames', type=int, default=3, help='frames read at each viewpoint (1 Hz dwell)')
    parser.add_argument('--position-error', type=float, default=0.05, help='m, sigma of the stop position')
    parser.add_argument('--yaw-error-deg', type=float, default=2.0, help='sigma of the stop heading')
    parser.add_argument('--seed', type=int, default=1)
    args = parser.parse_args()

    from iana_sim.camera_renderer import CameraRenderer
    from iana_sim.camera_rig import default_zoom_camera, zoom_camera_pose
    from iana_sim.ground_truth import rasterize_world
    from iana_sim.world_loader import load_world
    from iana_sim.world_state import WorldState

    rng = np.random.default_rng(args.seed)
    world = load_world(args.world)
    spec = default_zoom_camera().spec('zoom_camera')
    renderer = CameraRenderer(WorldState(world), spec, '/work/shared/datasets/faces', np.random.default_rng(args.seed))
    model = spec.model
    camera = CameraModel(model.fx, model.fy, model.cx, model.cy)
    truth = rasterize_world(world)
    sx, sy, syaw = world.start
    if abs(syaw) > 1e-9:
        raise SystemExit('start yaw %.3f: frame conversion not implemented' % syaw)
    grid = GridMap(truth.data, truth.resolution, truth.origin[0] + sx, truth.origin[1] + sy)
    _, phrases = load_word_list(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'config',
                                             'lexicon_fhnw.txt'))
    reader = build_reader(ReaderConfig(room_number_patterns=DEFAULT_ROOM_PATTERNS, lexicon_phrases=phrases))
    geometry, fusion, view_config = GeometryConfig(), FusionConfig(), ViewpointConfig()

    cpu0 = time.process_time()
    doors = find_viewpoints(grid, view_config)
    search_cpu = time.process_time() - cpu0
    signs = DoorSignMap(fusion)
    visited, tour = [], []
    robot = (sx, sy)
    travel = 0.0
    read_cpu = []
    while True:
        todo = pending(doors, visited, [(s.x, s.y, s.yaw, bool(s.room_number and signs.lines_of(s)))
                                        for s in signs.confirmed()], view_config)
        if not todo:
            break
        goal = min(todo, key=lambda v: math.hypot(v.x - robot[0], v.y - robot[1]))
        travel += math.hypot(goal.x - robot[0], goal.y - robot[1])
        robot = (goal.x, goal.y)
        read_here = set()
        for _ in range(args.frames):
            x = goal.x + rng.normal(0.0, args.position_error)
            y = goal.y + rng.normal(0.0, args.position_error)
            yaw = goal.yaw + math.radians(rng.normal(0.0, args.yaw_error_deg))
            true_pose = zoom_camera_pose(x, y, yaw)
            believed = zoom_camera_pose(goal.x, goal.y, goal.yaw)
            image = renderer.render(*true_pose, 0.0)
            cpu = time.process_time()
            result = reader.read(image)
            read_cpu.append(time.process_time() - cpu)
            texts = [(r.kind, r.text, (r.box.x_min, r.box.y_min, r.box.x_max, r.box.y_max), r.confidence)
                     for r in result.readings if r.confidence >= 0.5]
            for room, lines, box, confidence in group_texts(texts):
                ray = optical_to_world(camera.ray((box[0] + box[2]) / 2.0, (box[1] + box[3]) / 2.0),
                                       believed[3], believed[4])
                edges = [optical_to_world(camera.ray(u, v), believed[3], believed[4])
                         for u, v in edge_pixels(texts, room, box)]
                placement = place_sign(grid, believed[:3], ray, geometry, edges)
                if placement is None:
                    continue
                signs.add(Sighting(room, tuple(lines), placement.x, placement.y, placement.z, placement.yaw,
                                   placement.approach_x, placement.approach_y, placement.approach_yaw, confidence,
                                   0.0, travel))
                read_here.add(room or '(names)')
        visited.append((goal.x, goal.y))
        tour.append((goal, sorted(read_here)))

    labels = signs.labels()
    reach = reachable_cells(grid, (sx, sy), geometry.robot_radius)
    rows = []
    line_use = collections.Counter(line for sign in world.door_signs for line in sign.lines)
    unique_lines = sum(1 for count in line_use.values() if count == 1)
    for sign in world.door_signs:
        label = find_label(labels, sign.room)
        placed = label is not None and label.kind == KIND_ROOM_NUMBER
        error = math.hypot(label.x - sign.x, label.y - sign.y) if placed else float('nan')
        fused = [s for s in signs.confirmed() if s.room_number == sign.room]
        lines = signs.lines_of(fused[0]) if fused else []
        reached = False
        if placed:
            col, row = grid.to_cell(label.approach_x, label.approach_y)
            in_front = math.hypot(label.approach_x - sign.x, label.approach_y - sign.y)
            facing = math.cos(label.approach_yaw - math.atan2(sign.y - label.approach_y, sign.x - label.approach_x))
            reached = bool(reach[row, col]) and in_front <= 1.5 and facing > 0.9
        by_name = [find_label(labels, line) for line in sign.lines if line_use[line] == 1]  # a shared line means any sign
        rows.append((sign.room, placed, error, sum(line in lines for line in sign.lines), len(sign.lines), reached,
                     sum(1 for l in by_name if l is not None and math.hypot(l.x - sign.x, l.y - sign.y) <= 0.5)))
    wrong_text = [s.room_number for s in signs.confirmed()
                  if s.room_number and s.room_number not in {d.room for d in world.door_signs}]

    n = len(rows)
    read = sum(r[1] for r in rows)
    within = sum(1 for r in rows if r[1] and r[2] <= 0.5)
    errors = [r[2] for r in rows if r[1]]
    print('| world %s: %d signs, %d door viewpoints (search %.3f s CPU), %d visited, tour %.1f m straight-line |'
          % (args.world, n, len(doors), search_cpu, len(tour), travel))
    print('|---|')
    print('| signs read (room-number label) | %d/%d (%.1f %%) |' % (read, n, 100.0 * read / n))
    print('| labels within 0.5 m of the true sign | %d/%d read |' % (within, read))
    if errors:
        print('| placement error median / max | %.2f / %.2f m |' % (np.median(errors), max(errors)))
    print('| name lines on the labels, exact | %d/%d |' % (sum(r[3] for r in rows), sum(r[4] for r in rows)))
    print('| room-number labels with a text not in the world | %d %s |' % (len(wrong_text), wrong_text))
    print('| GoToLabel(room): approach pose reachable, <= 1.5 m in front, facing the sign | %d/%d read |'
          % (sum(r[5] for r in rows), read))
    print('| GoToLabel(name line found on one sign only) resolving to a label within 0.5 m of that sign | %d/%d |'
          % (sum(r[6] for r in rows), unique_lines))
    c = np.array(read_cpu)
    print('| frames read | %d, CPU %.2f s mean / %.2f s 95th pct |' % (len(c), c.mean(), np.percentile(c, 95)))
    for room, placed, error, lines_ok, lines_n, reached, _ in rows:
        print('    %-7s read=%s error=%.2f m lines %d/%d goto=%s' % (room, placed, error, lines_ok, lines_n, reached))
    counts = collections.Counter(len(read_here) > 0 for _, read_here in tour)
    print('    viewpoints with a reading: %d of %d' % (counts[True], len(tour)))


if __name__ == '__main__':
    main()
