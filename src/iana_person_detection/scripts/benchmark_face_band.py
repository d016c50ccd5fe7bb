#!/usr/bin/env python3
"""Benchmark: full-frame HOG on the whole 1280x720 image vs only above the face band, same frames.

Frames are laid out by the camera geometry (face_band's equidistant 110 x 54 deg lens, camera 0.67 m
high, head tilt per frame): LFW gallery photos as faces of people 0.8-4 m away at any azimuth in view,
face centre 1.12-1.85 m above the floor (seated to tall standing), face 0.16 m wide (the LFW photo
spans ~0.38 m), on a noisy wall. A face counts as found when a box centre lies within 35 % of its width
of the face centre. Printed: CPU ms per frame (process time, all threads), fps by CPU and by wall time, recall for faces >= 80 px (what
full-frame HOG 0.5/1 is built for) and for all faces >= 40 px (min_face_size), extra boxes.

  nice -n 10 python3 scripts/benchmark_face_band.py --frames 60
  nice -n 10 python3 scripts/benchmark_face_band.py --frames 200 --tilts -0.35 --distances 0.8,5 --min-px 0,64,56

Variants (all HOG scale 0.5, upsample 1, the node default): the whole image; the face band for faces up to
face_max_distance (4 m, the session-4 default); the face band only down to the farthest face the full
detection can find (face_band.detectable_distance, for each --min-px: the smallest face box in px at full
resolution; 0 = the 4 m band). Recall is also printed by face size, so that the smallest face HOG 0.5/1
finds can be read off (it chooses min_face_px). --strips 2 adds each band variant searched on 2 column strips
in parallel threads (the node's detection_threads), compared face by face with the whole image too.
"""

import argparse
import math
import os
import sys
import time

import cv2
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from iana_person_detection.face_band import (FaceBand, FaceBandConfig, detectable_distance,  # noqa: E402
                                             project_equidistant, to_optical)
from iana_person_detection.face_detection import DetectorConfig, create_detector, detect_faces  # noqa: E402

W, H = 1280, 720
FACE_WIDTH_M = 0.16
PHOTO_PER_FACE = 250 / 105.0    # an LFW photo is ~2.4 dlib face widths wide
TILTS = (0.0, 0.0, -0.15, -0.3, 0.1)   # rad; the head looks up at near people (face tracker)


def make_frames(lfw, count, seed, band_config, tilts=TILTS, distances=(0.8, 4.0)):
    lines = [l.split("\t") for l in open(os.path.join(lfw, "gallery.txt")).read().splitlines()
             if l and not l.startswith("#")]
    rng = np.random.default_rng(seed)
    fx = (W / 2.0) / (band_config.hfov / 2.0)
    frames = []
    while len(frames) < count:
        tilt = float(rng.choice(tilts))
        frame = rng.normal(120, 12, size=(H, W, 3)).clip(0, 255).astype(np.uint8)
        faces = []
        for _ in range(int(rng.integers(1, 3))):
            d, a = rng.uniform(*distances), rng.uniform(-0.9, 0.9)
            h = rng.uniform(1.12, 1.85)
            u, v, front = project_equidistant(
                to_optical(np.array([d * math.cos(a)]), np.array([d * math.sin(a)]),
                           np.array([h - band_config.camera_height]), tilt), W, H, band_config.hfov, band_config.vfov)
            face_px = fx * FACE_WIDTH_M / d
            if not front[0] or not (0 <= u[0] < W and 0 <= v[0] < H):
                continue
            if any(abs(u[0] - fu) < (fp + face_px) * 1.3 for fu, _, fp in faces):
                continue   # no overlapping photos
            size = int(round(face_px * PHOTO_PER_FACE))
            person, rel = lines[int(rng.integers(len(lines)))]
            photo = cv2.cvtColor(cv2.imread(os.path.join(lfw, rel)), cv2.COLOR_BGR2RGB)
            photo = cv2.resize(photo, (size, size), interpolation=cv2.INTER_AREA if size < 250 else cv2.INTER_LINEAR)
            x0, y0 = int(round(u[0] - size / 2)), int(round(v[0] - size / 2))
            cx0, cy0, cx1, cy1 = max(x0, 0), max(y0, 0), min(x0 + size, W), min(y0 + size, H)
            frame[cy0:cy1, cx0:cx1] = photo[cy0 - y0:cy1 - y0, cx0 - x0:cx1 - x0]
            faces.append((float(u[0]), float(v[0]), face_px))
        if faces:
            frames.append((frame, tilt, faces))
    return frames


SIZE_BINS = (0, 40, 56, 64, 72, 80, 100, 1000)   # px, face size bins of the recall-by-size print


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--lfw", default="/work/shared/datasets/faces/lfw")
    parser.add_argument("--frames", type=int, default=60)
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--tilts", default=",".join(str(t) for t in TILTS),
                        help="rad, comma-separated; each frame draws one (repeat a value to weight it)")
    parser.add_argument("--distances", default="0.8,4.0", help="m, range of the people's distances")
    parser.add_argument("--min-px", default="0",
                        help="comma-separated min_face_px values of band variants (0 = band to face_max_distance)")
    parser.add_argument("--no-whole", action="store_true", help="skip the whole-image variant")
    parser.add_argument("--strips", type=int, default=0,
                        help="also run every band variant on this many column strips in parallel threads "
                             "(StripHogDetector, the node's detection_threads); 0 = not")
    parser.add_argument("--overlap", type=int, default=192, help="px at full resolution shared by the strips")
    args = parser.parse_args()
    tilts = tuple(float(t) for t in args.tilts.split(","))
    distances = tuple(float(d) for d in args.distances.split(","))
    base = FaceBandConfig()
    frames = make_frames(args.lfw, args.frames, args.seed, base, tilts, distances)
    n_faces = sum(len(f) for _, _, f in frames)
    print("load average before: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))
    print("%d frames, %d faces (%d >= 80 px, %d of 40-80 px, %d < 40 px), tilts %s rad, distances %s m" % (
        len(frames), n_faces, sum(p >= 80 for _, _, f in frames for _, _, p in f),
        sum(40 <= p < 80 for _, _, f in frames for _, _, p in f), sum(p < 40 for _, _, f in frames for _, _, p in f),
        sorted(set(tilts)), distances))
    variants = [] if args.no_whole else [("HOG 0.5/1, whole image", None, 1)]
    for value in args.min_px.split(","):
        px = float(value)
        band = FaceBand(FaceBandConfig(min_face_px=px))
        name = ("HOG 0.5/1, face band to %.1f m (faces >= %.0f px)" % (detectable_distance(band.config, W), px)
                if px > 0 else "HOG 0.5/1, face band to %.1f m (session-4 default)" % band.config.max_distance)
        variants.append((name, band, 1))
        if args.strips > 1:
            variants.append(("%s, %d strips (%d px overlap)" % (name, args.strips, args.overlap), band, args.strips))
        print("%s: rows %s" % (name, ", ".join("tilt %+.2f: %d" % (t, band.max_row(t, W, H))
                                                 for t in sorted(set(tilts)))))
    print("| variant | detect ms CPU / wall per frame | fps (CPU) | fps (wall) | recall faces >= 80 px | recall faces >= 40 px | extra boxes |")
    print("|---|---|---|---|---|---|---|")
    config = DetectorConfig(scale_factor=0.5, hog_upsample=1)
    detectors = {1: create_detector(config)}
    if args.strips > 1:
        detectors[args.strips] = create_detector(DetectorConfig(scale_factor=0.5, hog_upsample=1, hog_threads=args.strips,
                                                                hog_strip_overlap=args.overlap))
    tilt_lines, size_lines, diff_lines = [], [], []
    whole_hits = None
    for name, band, strips in variants:
        detector = detectors[strips]
        hits = []
        cpu, wall = 0.0, 0.0
        per_tilt = {}
        found = {"80": [0, 0], "40": [0, 0]}
        by_size = np.zeros((2, len(SIZE_BINS) - 1), dtype=int)
        extra = 0
        for frame, tilt, faces in frames:
            c = config
            if band is not None:
                c = DetectorConfig(scale_factor=0.5, hog_upsample=1, start_x=0, end_x=W, start_y=0,
                                   end_y=band.max_row(tilt, W, H))
            c0, w0 = time.process_time(), time.perf_counter()
            boxes = detect_faces(detector, frame, c)
            spent = time.process_time() - c0
            cpu += spent
            per_tilt.setdefault(tilt, []).append(spent)
            wall += time.perf_counter() - w0
            used = set()
            for u, v, px in faces:
                hit = [k for k, b in enumerate(boxes)
                       if abs((b.x_min + b.x_max) / 2 - u) < 0.35 * px and abs((b.y_min + b.y_max) / 2 - v) < 0.35 * px]
                used.update(hit)
                hits.append(bool(hit))
                for key, limit in (("80", 80), ("40", 40)):
                    if px >= limit:
                        found[key][1] += 1
                        found[key][0] += bool(hit)
                k = int(np.searchsorted(SIZE_BINS, px, side="right")) - 1
                by_size[1, k] += 1
                by_size[0, k] += bool(hit)
            extra += len(boxes) - len(used)
        if whole_hits is None and band is None:
            whole_hits = hits
        elif whole_hits is not None:
            lost = [p for (_, _, f) in frames for (_, _, p) in f]
            lost = [p for p, w, b in zip(lost, whole_hits, hits) if w and not b]
            gained = sum(b and not w for w, b in zip(whole_hits, hits))
            diff_lines.append("%s: %d faces found in the whole image but not here (%s px), %d found only here" % (
                name, len(lost), ", ".join("%.0f" % p for p in lost) or "-", gained))
        n = len(frames)
        print("| %s | %.1f / %.1f | %.1f | %.1f | %d / %d (%.1f %%) | %d / %d (%.1f %%) | %d |" % (
            name, 1000 * cpu / n, 1000 * wall / n, n / cpu, n / wall, found["80"][0], found["80"][1],
            100.0 * found["80"][0] / max(found["80"][1], 1), found["40"][0], found["40"][1],
            100.0 * found["40"][0] / max(found["40"][1], 1), extra))
        tilt_lines.append("%s: %s" % (name, ", ".join("tilt %+.2f %.1f ms (%.1f fps, %d frames)" % (
            t, 1000 * np.mean(v), 1 / np.mean(v), len(v)) for t, v in sorted(per_tilt.items()))))
        size_lines.append("%s: %s" % (name, ", ".join("%d-%d px %d/%d" % (
            SIZE_BINS[k], SIZE_BINS[k + 1], by_size[0, k], by_size[1, k]) for k in range(len(SIZE_BINS) - 1))))
        sys.stdout.flush()
    print("CPU per frame by tilt:")
    for line in tilt_lines:
        print(line)
    print("recall by face size (found / faces):")
    for line in size_lines:
        print(line)
    print("against the whole image, face by face:")
    for line in diff_lines:
        print(line)
    print("load average after: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))


if __name__ == "__main__":
    main()
