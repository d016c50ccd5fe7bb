#!/usr/bin/env python3
"""What the reader read in a full-stack run, by where the robot truly stood (a bag of
benchmark/full_exploration.launch with bag:=...), and what the name-line vote makes of it.

Each texts_in_image group (a room number with its lines, door_sign_fusion.group_texts) is matched to the world's
sign of that room number; the true pose nearest in time gives the camera's floor distance to the sign and the
angle off the sign's normal. Prints the exact share of the name lines by distance/angle bin, then replays the
vote per sign (every reading of that room number is one sighting; placement not replayed) with all sightings'
lines and with the view limits of FusionConfig (max_line_distance, max_line_view_angle_deg).
    PYTHONPATH=src/iana_sim/src:$PYTHONPATH python3 src/iana_text_recognition/scripts/analyse_full_exploration_bag.py BAG
"""
import argparse
import bisect
import collections
import math
import os
import sys
from dataclasses import replace

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))

from iana_text_recognition.door_sign_fusion import DoorSignMap, FusionConfig, Sighting, group_texts  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('bag')
    parser.add_argument('--world', default='imvs_office')
    args = parser.parse_args()

    import rosbag
    from iana_sim.camera_rig import zoom_camera_pose
    from iana_sim.world_loader import load_world

    world = load_world(args.world)
    sx, sy, syaw = world.start
    c, s = math.cos(-syaw), math.sin(-syaw)
    # sim/ground_truth/pose is in the map frame (the start pose's): the signs are turned into it too.
    signs = {d.room: replace(d, x=c * (d.x - sx) - s * (d.y - sy), y=s * (d.x - sx) + c * (d.y - sy), yaw=d.yaw - syaw)
             for d in world.door_signs}
    poses, texts = [], []
    with rosbag.Bag(args.bag) as bag:
        for topic, message, _ in bag.read_messages(topics=['sim/ground_truth/pose', 'texts_in_image',
                                                             '/sim/ground_truth/pose', '/texts_in_image']):
            if topic.endswith('pose'):
                q = message.pose.orientation
                yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
                poses.append((message.header.stamp.to_sec(), message.pose.position.x, message.pose.position.y, yaw))
            else:
                texts.append(message)
    poses.sort()
    stamps = [p[0] for p in poses]
    readings = []  # (room, lines, distance, angle, stamp)
    for message in texts:
        t = message.header.stamp.to_sec()
        i = min(max(bisect.bisect_left(stamps, t), 0), len(poses) - 1)
        if i > 0 and abs(stamps[i - 1] - t) < abs(stamps[i] - t):
            i -= 1
        _, x, y, yaw = poses[i]
        cx, cy = zoom_camera_pose(x, y, yaw)[:2]
        groups = group_texts([(q.kind, q.text, (q.x_min, q.y_min, q.x_max, q.y_max), q.confidence)
                              for q in message.texts if q.confidence >= 0.5])
        for room, lines, _, _ in groups:
            sign = signs.get(room)
            if sign is None:
                continue
            distance = math.hypot(cx - sign.x, cy - sign.y)
            toward = math.atan2(cy - sign.y, cx - sign.x)
            angle = abs(math.atan2(math.sin(toward - sign.yaw), math.cos(toward - sign.yaw)))
            readings.append((room, tuple(lines), distance, angle, t))
    print('frames %d, true poses %d, readings of a right room number %d' % (len(texts), len(poses), len(readings)))

    bins = collections.OrderedDict()
    for d_lo, d_hi in ((0, 2.0), (2.0, 2.5), (2.5, 3.5), (3.5, 99)):
        for a_lo, a_hi in ((0, 20), (20, 30), (30, 45), (45, 90)):
            bins[(d_lo, d_hi, a_lo, a_hi)] = [0, 0, 0, 0]  # readings, with lines, exact lines, wrong lines
    for room, lines, distance, angle, _ in readings:
        for (d_lo, d_hi, a_lo, a_hi), row in bins.items():
            if d_lo <= distance < d_hi and a_lo <= math.degrees(angle) < a_hi:
                row[0] += 1
                row[1] += 1 if lines else 0
                row[2] += sum(line in signs[room].lines for line in lines)
                row[3] += sum(line not in signs[room].lines for line in lines)
    print('| camera to sign m | off normal deg | readings | with lines | exact lines (of 3 per reading) | wrong lines |')
    print('|---|---|---|---|---|---|')
    for (d_lo, d_hi, a_lo, a_hi), (n, with_lines, exact, wrong) in bins.items():
        if n:
            print('| %.1f-%s | %d-%d | %d | %d | %d/%d | %d |' % (d_lo, '%.1f' % d_hi if d_hi < 99 else 'inf', a_lo, a_hi,
                                                               n, with_lines, exact, 3 * n, wrong))

    for title, config in (('all sightings vote (before 0c04a76)', FusionConfig(max_line_distance=1e9,
                                                                                max_line_view_angle_deg=180.0)),
                          ('view limits, share rule alone (before the session-7 rules)',
                           FusionConfig(min_line_reads=0, variant_similarity=1.0)),
                          ('view limits (FusionConfig defaults)', FusionConfig())):
        exact_total, wrong_total, per_sign = 0, 0, []
        for room, sign in sorted(signs.items()):
            fused = DoorSignMap(config)
            for r, lines, distance, angle, t in readings:
                if r == room:
                    fused.add(Sighting(room, lines, sign.x, sign.y, sign.height, sign.yaw, 0, 0, 0, 0.9, t, 0.0,
                                       distance, angle))
            kept = fused.lines_of(fused.signs[0]) if fused.signs else []
            exact = sum(line in kept for line in sign.lines)
            exact_total += exact
            wrong_total += sum(line not in sign.lines for line in kept)
            per_sign.append('%s %d/%d' % (room, exact, len(sign.lines)))
        print('%s: name lines exact %d/%d, wrong lines kept %d: %s'
              % (title, exact_total, sum(len(s.lines) for s in signs.values()), wrong_total, ', '.join(per_sign)))


if __name__ == '__main__':
    main()
