#!/usr/bin/env python3
"""Benchmark: small and turned faces in 1280x720 frames, dlib HOG and OpenCV Haar vs torch MTCNN.

The same seeded frames for every detector (noisy grey wall, three faces per frame, one of each kind):
  small   an LFW gallery photo scaled to 110-190 px (face ~45-80 px wide: above min_face_size, below
          the 80 px that full-frame HOG 0.5 / upsample 1 reaches; the simulator's faces at 1-1.5 m),
  rolled  an LFW photo at zoom 0.9 rotated in the image plane by +-20..40 deg (a tilted head),
  orl     an ORL photo (92x112, faces with small pose changes, looking aside / up / down) at zoom 1.3
          (face ~75 px). There is no yaw-labelled face set in shared/datasets: ORL is the turned-face
          proxy, and LFW's own pose spread is measured by lfw_embeddings.py.
Found = a box centre within 25 % of the pasted photo size of its centre. Also printed (dlib venv): the
CPU time of dlib's 5-point shape predictor, the alignment step MTCNN's landmarks could replace.

  nice -n 10 python3 scripts/benchmark_hard_faces.py --detectors hog,haar
  nice -n 10 /work/ws_person/venv-torch/bin/python3 scripts/benchmark_hard_faces.py --detectors mtcnn
(MTCNN needs the torch venv of benchmark_mtcnn.py; HOG/Haar the package's venv.)
"""

import argparse
import glob
import os
import sys
import time

import cv2
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
KINDS = ("small", "rolled", "orl")


def make_frames(lfw, orl, count, seed):
    lines = [l.split("\t") for l in open(os.path.join(lfw, "gallery.txt")).read().splitlines()
             if l and not l.startswith("#")]
    orl_paths = sorted(glob.glob(os.path.join(orl, "s*", "*.pgm")))
    rng = np.random.default_rng(seed)
    frames = []
    for _ in range(count):
        frame = rng.normal(120, 12, size=(720, 1280, 3)).clip(0, 255).astype(np.uint8)
        placed = []
        for slot, kind in enumerate(KINDS):
            if kind == "orl":
                grey = cv2.imread(orl_paths[int(rng.integers(len(orl_paths)))], cv2.IMREAD_GRAYSCALE)
                photo = cv2.resize(np.dstack([grey] * 3), None, fx=1.3, fy=1.3, interpolation=cv2.INTER_LINEAR)
            else:
                rel = lines[int(rng.integers(len(lines)))][1]
                photo = cv2.cvtColor(cv2.imread(os.path.join(lfw, rel)), cv2.COLOR_BGR2RGB)
                if kind == "small":
                    size = int(rng.integers(110, 191))
                    photo = cv2.resize(photo, (size, size), interpolation=cv2.INTER_AREA)
                else:
                    photo = cv2.resize(photo, None, fx=0.9, fy=0.9, interpolation=cv2.INTER_AREA)
                    angle = float(rng.uniform(20, 40) * rng.choice([-1, 1]))
                    h, w = photo.shape[:2]
                    m = cv2.getRotationMatrix2D((w / 2, h / 2), angle, 1.0)
                    photo = cv2.warpAffine(photo, m, (w, h), borderMode=cv2.BORDER_REFLECT)
            h, w = photo.shape[:2]
            x = int(slot * 420 + rng.integers(10, 420 - w - 10 if w < 400 else 11))
            y = int(rng.integers(20, 720 - h - 20))
            frame[y:y + h, x:x + w] = photo
            placed.append((kind, x + w / 2, y + h / 2, max(w, h)))
        frames.append((frame, placed))
    return frames


def dlib_detectors(names):
    sys.path.insert(0, os.path.join(HERE, "..", "src"))
    from iana_person_detection.face_detection import DetectorConfig, create_detector, detect_faces
    out = []
    for name in names:
        if name == "hog":
            for scale, up in ((0.5, 1), (1.0, 1)):
                c = DetectorConfig(detector="hog", scale_factor=scale, hog_upsample=up)
                det = create_detector(c)
                out.append(("dlib HOG scale %.1f upsample %d" % (scale, up),
                            lambda f, d=det, c=c: ([(b.x_min, b.y_min, b.x_max, b.y_max) for b in detect_faces(d, f, c)], None)))
        elif name == "haar":
            for scale in (0.5, 1.0):
                c = DetectorConfig(detector="haar", scale_factor=scale)
                det = create_detector(c)
                out.append(("OpenCV Haar scale %.1f" % scale,
                            lambda f, d=det, c=c: ([(b.x_min, b.y_min, b.x_max, b.y_max) for b in detect_faces(d, f, c)], None)))
    return out


def mtcnn_detectors():
    import torch
    sys.path.insert(0, HERE)
    from benchmark_mtcnn import _install_torchvision_stand_in
    _install_torchvision_stand_in()
    from facenet_pytorch.models.mtcnn import MTCNN
    torch.set_num_threads(2)
    out = []
    for min_face, scale in ((20, 0.5), (20, 1.0)):
        net = MTCNN(min_face_size=min_face, keep_all=True, device="cpu")

        def run(frame, net=net, scale=scale):
            small = cv2.resize(frame, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA) if scale < 1 else frame
            with torch.no_grad():
                boxes, _, points = net.detect(small, landmarks=True)
            if boxes is None:
                return [], []
            return [tuple(b / scale) for b in boxes], [p / scale for p in points]
        out.append(("MTCNN min_face_size %d scale %.1f" % (min_face, scale), run))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lfw", default="/work/shared/datasets/faces/lfw")
    parser.add_argument("--orl", default="/work/shared/datasets/faces/orl")
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--seed", type=int, default=11)
    parser.add_argument("--detectors", default="hog,haar", help="hog, haar, mtcnn (comma-separated)")
    args = parser.parse_args()
    names = args.detectors.split(",")
    detectors = []
    if "mtcnn" in names:
        detectors += mtcnn_detectors()
    detectors += dlib_detectors([n for n in names if n != "mtcnn"])
    frames = make_frames(args.lfw, args.orl, args.frames, args.seed)
    print("load average before: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))
    print("%d frames, %d faces per kind" % (len(frames), len(frames)))
    print("| detector | small (45-80 px) | rolled 20-40 deg | ORL (pose) | extra boxes | ms CPU / wall per frame |")
    print("|---|---|---|---|---|---|")
    for label, run in detectors:
        found = {k: 0 for k in KINDS}
        extra, cpu, wall, spread = 0, [], [], []
        for frame, placed in frames:
            c0, w0 = time.process_time(), time.perf_counter()
            boxes, points = run(frame)
            cpu.append(time.process_time() - c0)
            wall.append(time.perf_counter() - w0)
            used = set()
            for kind, cx, cy, size in placed:
                hits = [i for i, b in enumerate(boxes) if abs((b[0] + b[2]) / 2 - cx) < 0.25 * size
                        and abs((b[1] + b[3]) / 2 - cy) < 0.25 * size]
                if hits:
                    found[kind] += 1
                    used.update(hits)
            extra += len(boxes) - len(used)
        n = len(frames)
        print("| %s | %d / %d | %d / %d | %d / %d | %d | %.0f / %.0f |" % (
            label, found["small"], n, found["rolled"], n, found["orl"], n, extra,
            1000 * np.mean(cpu), 1000 * np.mean(wall)))
        sys.stdout.flush()
    if any(n != "mtcnn" for n in names):
        alignment_cost(frames)
    print("load average after: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))


def alignment_cost(frames):
    """CPU per face of dlib's 5-point landmarks vs the ResNet descriptor, on the rolled faces."""
    import dlib
    from iana_person_detection.face_embedding import FaceEmbedder
    embedder = FaceEmbedder()
    shape, net = embedder._landmarks, embedder._resnet
    t_shape, t_net = [], []
    for frame, placed in frames:
        for kind, cx, cy, size in placed:
            rect = dlib.rectangle(int(cx - 0.25 * size), int(cy - 0.25 * size), int(cx + 0.25 * size), int(cy + 0.25 * size))
            c0 = time.process_time()
            landmarks = shape(frame, rect)
            c1 = time.process_time()
            net.compute_face_descriptor(frame, landmarks)
            t_shape.append(c1 - c0)
            t_net.append(time.process_time() - c1)
    print("alignment: dlib 5-point shape predictor %.2f ms CPU per face, ResNet descriptor %.1f ms (%d faces)"
          % (1000 * np.mean(t_shape), 1000 * np.mean(t_net), len(t_shape)))


if __name__ == "__main__":
    main()
