#!/usr/bin/env python3
"""The reader and the sign placement on the simulator's rendered zoom-camera frames (iana_sim, imvs_office).

For every door sign of the world, the zoom camera is put in front of it at several distances and view
angles (the robot turned to face the sign, as the aiming behaviour would); each frame is read, and the
reading is placed on the world's true occupancy grid with the ray-to-wall geometry of the mapper.
Prints exact rates, placement errors and time per frame. Figures only. Needs iana_sim on the PYTHONPATH.
    nice -n 10 python3 scripts/benchmark_sim_signs.py
"""

import argparse
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))

from iana_text_recognition.door_sign_fusion import group_texts  # noqa: E402
from iana_text_recognition.door_sign_geometry import (CameraModel, GeometryConfig, GridMap, edge_pixels,  # noqa: E402
                                                      place_sign)
from iana_text_recognition.lexicon import load_word_list  # noqa: E402
from iana_text_recognition.sign_reader import ReaderConfig, build_reader  # noqa: E402
from iana_text_recognition.text_recognition_config import DEFAULT_ROOM_PATTERNS  # noqa: E402


def optical_to_world(ray, yaw, pitch):
    """Inverse of iana_sim.camera_model.world_to_optical for a direction."""
    ox, oy, oz = ray
    c, s = math.cos(pitch), math.sin(pitch)
    forward, down = -oy * s + oz * c, oy * c + oz * s
    return np.array([forward * math.cos(yaw) + ox * math.sin(yaw), forward * math.sin(yaw) - ox * math.cos(yaw), -down])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--world', default='imvs_office')
    parser.add_argument('--distances', type=float, nargs='*', default=[1.2, 1.6, 2.0, 2.5])
    parser.add_argument('--angles-deg', type=float, nargs='*', default=[-25.0, 0.0, 25.0])
    parser.add_argument('--no-lexicon', dest='lexicon', action='store_false')
    parser.add_argument('--name-engine', default='rapidocr', choices=('rapidocr', 'tesseract'))
    args = parser.parse_args()

    from iana_sim.camera_renderer import CameraRenderer
    from iana_sim.camera_rig import default_zoom_camera, zoom_camera_pose
    from iana_sim.ground_truth import rasterize_world
    from iana_sim.world_loader import load_world
    from iana_sim.world_state import WorldState

    world = load_world(args.world)
    spec = default_zoom_camera().spec('zoom_camera')
    renderer = CameraRenderer(WorldState(world), spec, '/work/shared/datasets/faces', np.random.default_rng(1))
    model = spec.model
    camera = CameraModel(model.fx, model.fy, model.cx, model.cy)
    truth = rasterize_world(world)
    sx, sy, syaw = world.start
    if abs(syaw) > 1e-9:
        raise SystemExit('start yaw %.3f: frame conversion not implemented' % syaw)
    grid = GridMap(truth.data, truth.resolution, truth.origin[0] + sx, truth.origin[1] + sy)
    phrases = []
    if args.lexicon:
        words, phrases = load_word_list(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'config',
                                                     'lexicon_fhnw.txt'))
    reader = build_reader(ReaderConfig(room_number_patterns=DEFAULT_ROOM_PATTERNS, lexicon_phrases=phrases,
                                       name_line_engine=args.name_engine))
    geometry = GeometryConfig()
    frames = rooms = lines = lines_total = placed = within = 0
    errors, seconds, cpu_seconds, misses = [], [], [], []
    for sign in world.door_signs:
        for distance in args.distances:
            for angle in np.radians(args.angles_deg):
                view = sign.yaw + angle
                cx, cy = sign.x + math.cos(view) * distance, sign.y + math.sin(view) * distance
                pose = zoom_camera_pose(cx + 0.10 * math.cos(view), cy + 0.10 * math.sin(view), view + math.pi)
                image = renderer.render(*pose, 0.0)
                start, cpu = time.perf_counter(), time.process_time()
                result = reader.read(image)
                seconds.append(time.perf_counter() - start)
                cpu_seconds.append(time.process_time() - cpu)
                frames += 1
                ok_room = sign.room in result.room_numbers
                rooms += ok_room
                lines += sum(line in result.name_lines for line in sign.lines)
                lines_total += len(sign.lines)
                if not ok_room:
                    misses.append('%s at %.1f m %+.0f deg -> %s' % (sign.room, distance, math.degrees(angle),
                                                                     result.room_numbers))
                texts = [(r.kind, r.text, (r.box.x_min, r.box.y_min, r.box.x_max, r.box.y_max), r.confidence)
                         for r in result.readings]
                for room, _, box, _ in group_texts(texts):
                    if room != sign.room:
                        continue
                    ray = optical_to_world(camera.ray((box[0] + box[2]) / 2.0, (box[1] + box[3]) / 2.0),
                                           pose[3], pose[4])
                    edges = [optical_to_world(camera.ray(u, v), pose[3], pose[4])
                             for u, v in edge_pixels(texts, room, box)]
                    placement = place_sign(grid, pose[:3], ray, geometry, edges)
                    if placement is None:
                        continue
                    placed += 1
                    error = math.hypot(placement.x - sign.x, placement.y - sign.y)
                    errors.append(error)
                    within += error <= 0.5
    t = np.array(seconds)
    print('| world %s, %d signs, %d frames (%s m x %s deg) | value |' % (
        args.world, len(world.door_signs), frames, args.distances, args.angles_deg))
    print('|---|---|')
    print('| room numbers read | %.1f %% (%d/%d) |' % (100.0 * rooms / frames, rooms, frames))
    print('| name lines exact | %.1f %% (%d/%d) |' % (100.0 * lines / lines_total, lines, lines_total))
    print('| readings placed on a wall | %d of %d read room numbers |' % (placed, rooms))
    if errors:
        print('| placement error (2D) median / 95th pct / max | %.2f / %.2f / %.2f m; %.1f %% within 0.5 m |' % (
            np.median(errors), np.percentile(errors, 95), max(errors), 100.0 * within / len(errors)))
    print('| wall s/frame mean / median / max | %.2f / %.2f / %.2f |' % (t.mean(), np.median(t), t.max()))
    c = np.array(cpu_seconds)
    print('| CPU s/frame mean / 95th pct | %.2f / %.2f |' % (c.mean(), np.percentile(c, 95)))
    for miss in misses[:20]:
        print('    miss:', miss)


if __name__ == '__main__':
    main()
