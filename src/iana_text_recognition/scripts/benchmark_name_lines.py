#!/usr/bin/env python3
"""Name lines read from one zoom frame, by viewing distance, angle off the sign's normal and heading error,
on a simulator world's rendered signs (iana_sim's renderer, no ROS): where do lines come out wrong?

Each frame: base_footprint at `r` m from the sign along a direction `theta` deg off its normal, facing the
sign plus a heading error `e` deg (move_base stops within 8.6 deg). Prints one row per (r, theta, e):
room numbers right, name lines exact / of all, and the wrong lines seen. --dump DIR writes each frame.
    PYTHONPATH=src/iana_sim/src:$PYTHONPATH nice -n 10 python3 src/iana_text_recognition/scripts/benchmark_name_lines.py [--dump DIR]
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

from iana_text_recognition.door_sign_fusion import group_texts  # noqa: E402
from iana_text_recognition.lexicon import load_word_list  # noqa: E402
from iana_text_recognition.sign_reader import ReaderConfig, build_reader  # noqa: E402
from iana_text_recognition.text_recognition_config import DEFAULT_ROOM_PATTERNS  # noqa: E402


def floats(text):
    return [float(v) for v in text.split(',')]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--world', default='imvs_office')
    parser.add_argument('--rooms', default='', help='comma-separated room numbers (default: every sign)')
    parser.add_argument('--distances', type=floats, default=[1.5, 2.0, 3.0], help='m, base to sign along the view')
    parser.add_argument('--angles', type=floats, default=[0.0, 20.0, 40.0, 60.0], help='deg off the sign normal')
    parser.add_argument('--heading-errors', type=floats, default=[0.0, 8.0], help='deg')
    parser.add_argument('--dump', default='', help='directory for the rendered frames (png)')
    parser.add_argument('--seed', type=int, default=1)
    args = parser.parse_args()

    from iana_sim.camera_renderer import CameraRenderer
    from iana_sim.camera_rig import default_zoom_camera, zoom_camera_pose
    from iana_sim.world_loader import load_world
    from iana_sim.world_state import WorldState

    world = load_world(args.world)
    spec = default_zoom_camera().spec('zoom_camera')
    renderer = CameraRenderer(WorldState(world), spec, '/work/shared/datasets/faces', np.random.default_rng(args.seed))
    _, phrases = load_word_list(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'config',
                                             'lexicon_fhnw.txt'))
    reader = build_reader(ReaderConfig(room_number_patterns=DEFAULT_ROOM_PATTERNS, lexicon_phrases=phrases))
    rooms = set(args.rooms.split(',')) if args.rooms else None
    signs = [s for s in world.door_signs if rooms is None or s.room in rooms]
    if args.dump:
        os.makedirs(args.dump, exist_ok=True)

    cpu = []
    wrong = collections.Counter()
    print('| r m | theta deg | e deg | frames | room right | lines exact / all | wrong lines |')
    print('|---|---|---|---|---|---|---|')
    for r in args.distances:
        for theta in args.angles:
            for e in args.heading_errors:
                right, exact, total, bad = 0, 0, 0, 0
                for k, sign in enumerate(signs):
                    side = 1.0 if k % 2 == 0 else -1.0  # alternate sides, the corridor runs both ways
                    direction = sign.yaw + side * math.radians(theta)
                    x, y = sign.x + r * math.cos(direction), sign.y + r * math.sin(direction)
                    yaw = math.atan2(sign.y - y, sign.x - x) + math.radians(e) * (1.0 if k % 4 < 2 else -1.0)
                    image = renderer.render(*zoom_camera_pose(x, y, yaw), 0.0)
                    if args.dump:
                        cv2.imwrite(os.path.join(args.dump, '%s_r%.1f_t%02d_e%d.png' % (sign.room, r, theta, e)), image)
                    t0 = time.process_time()
                    result = reader.read(image)
                    cpu.append(time.process_time() - t0)
                    texts = [(q.kind, q.text, (q.box.x_min, q.box.y_min, q.box.x_max, q.box.y_max), q.confidence)
                             for q in result.readings if q.confidence >= 0.5]
                    groups = group_texts(texts)
                    mine = [g for g in groups if g[0] == sign.room]
                    lines = list(mine[0][1]) if mine else [l for g in groups for l in g[1]]
                    right += bool(mine)
                    total += len(sign.lines)
                    exact += sum(line in lines for line in sign.lines)
                    for line in lines:
                        if line not in sign.lines:
                            bad += 1
                            wrong[(sign.room, line)] += 1
                print('| %.1f | %.0f | %.0f | %d | %d | %d/%d | %d |' % (r, theta, e, len(signs), right, exact, total, bad))
                sys.stdout.flush()
    c = np.array(cpu)
    print('frames %d, CPU %.2f s mean, %.2f s max' % (len(c), c.mean(), c.max()))
    for (room, line), n in wrong.most_common():
        print('    wrong %-7s %dx %r' % (room, n, line))


if __name__ == '__main__':
    main()
