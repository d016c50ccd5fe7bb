#!/usr/bin/env python3
"""Benchmark: facenet-pytorch's MTCNN (torch, CPU) on the frames of benchmark_speed.py and on LFW.

Runs in a separate venv (torch 2.13 from the local wheel store, facenet-pytorch 2.6.0 --no-deps): torch
pulls setuptools >= 81 on some installs, which makes face_recognition_models quit(), and PyPI's
torchvision does not load against torch 2.13 ("operator torchvision::nms does not exist"). MTCNN only
needs batched NMS from torchvision, so this script provides a plain-torch NMS under that name (nothing
else of torchvision is used by detection). MTCNN's weights ship inside the facenet-pytorch wheel.

  python3 -m venv --system-site-packages /tmp/venv-torch
  /tmp/venv-torch/bin/pip install -c scripts/constraints.txt torch==2.13.0
  /tmp/venv-torch/bin/pip install --no-deps facenet-pytorch==2.6.0
  nice -n 10 /tmp/venv-torch/bin/python3 scripts/benchmark_mtcnn.py --lfw /work/shared/datasets/faces/lfw
"""

import argparse
import os
import sys
import time
import types

import cv2
import numpy as np
import torch


def _batched_nms(boxes, scores, idxs, threshold):
    """Greedy NMS per group (idxs), indices of kept boxes by decreasing score."""
    if boxes.numel() == 0:
        return torch.empty((0,), dtype=torch.int64)
    # Offsetting each group by more than the largest coordinate keeps groups from overlapping.
    offsets = idxs.to(boxes) * (boxes.max() + 1)
    b = boxes + offsets[:, None]
    order = torch.argsort(scores, descending=True)
    x0, y0, x1, y1 = b[:, 0], b[:, 1], b[:, 2], b[:, 3]
    areas = (x1 - x0).clamp(min=0) * (y1 - y0).clamp(min=0)
    keep = []
    while order.numel():
        i = order[0]
        keep.append(int(i))
        rest = order[1:]
        w = (torch.minimum(x1[i], x1[rest]) - torch.maximum(x0[i], x0[rest])).clamp(min=0)
        h = (torch.minimum(y1[i], y1[rest]) - torch.maximum(y0[i], y0[rest])).clamp(min=0)
        inter = w * h
        iou = inter / (areas[i] + areas[rest] - inter)
        order = rest[iou <= threshold]
    return torch.tensor(keep, dtype=torch.int64)


def _install_torchvision_stand_in():
    tv = types.ModuleType("torchvision")
    transforms = types.ModuleType("torchvision.transforms")
    functional = types.ModuleType("torchvision.transforms.functional")
    ops = types.ModuleType("torchvision.ops")
    boxes = types.ModuleType("torchvision.ops.boxes")
    boxes.batched_nms = _batched_nms
    tv.transforms, transforms.functional, tv.ops, ops.boxes = transforms, functional, ops, boxes
    sys.modules.update({"torchvision": tv, "torchvision.transforms": transforms,
                        "torchvision.transforms.functional": functional, "torchvision.ops": ops,
                        "torchvision.ops.boxes": boxes})
    # inception_resnet_v1 imports requests and tqdm for weight downloads, which are never triggered.
    sys.modules.setdefault("requests", types.ModuleType("requests"))
    if "tqdm" not in sys.modules:
        try:
            import tqdm  # noqa: F401
        except ImportError:
            stub = types.ModuleType("tqdm")
            stub.tqdm = None
            sys.modules["tqdm"] = stub
    adapters = types.ModuleType("requests.adapters")
    adapters.HTTPAdapter = object
    sys.modules.setdefault("requests.adapters", adapters)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lfw", default="/work/shared/datasets/faces/lfw")
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--lfw-images", type=int, default=400, help="first N LFW images (sorted) for recall")
    args = parser.parse_args()
    _install_torchvision_stand_in()
    from facenet_pytorch.models.mtcnn import MTCNN
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from benchmark_speed import make_frames
    torch.set_num_threads(2)
    print("torch %s, threads %d; load average before: %s" % (
        torch.__version__, torch.get_num_threads(), " ".join(open("/proc/loadavg").read().split()[:3])))
    frames = make_frames(args.lfw, args.frames, args.seed)
    total = sum(len(p) for _, p in frames)
    print("| MTCNN min_face_size | scale | detect ms wall / CPU | recall all / faces >= 100 px | extra boxes |")
    print("|---|---|---|---|---|")
    for min_face, scale in ((40, 0.5), (20, 0.5), (40, 1.0)):
        mtcnn = MTCNN(min_face_size=min_face, keep_all=True, device="cpu")
        t_wall, t_cpu, found, found_big, big, extra = [], [], 0, 0, 0, 0
        for frame, placed in frames:
            small = cv2.resize(frame, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA) if scale < 1 else frame
            w0, c0 = time.perf_counter(), time.process_time()
            with torch.no_grad():
                boxes, _ = mtcnn.detect(small)
            t_wall.append(time.perf_counter() - w0)
            t_cpu.append(time.process_time() - c0)
            boxes = [] if boxes is None else [b / scale for b in boxes]
            used = set()
            for x, y, size in placed:
                cx, cy = x + size / 2, y + size / 2
                hits = [k for k, b in enumerate(boxes) if abs((b[0] + b[2]) / 2 - cx) < 0.15 * size
                        and abs((b[1] + b[3]) / 2 - cy) < 0.15 * size]
                big += 0.42 * size >= 100
                if hits:
                    found += 1
                    found_big += 0.42 * size >= 100
                    used.update(hits)
            extra += len(boxes) - len(used)
        print("| %d | %.1f | %.1f / %.1f | %.1f %% / %.1f %% | %d |" % (
            min_face, scale, 1000 * np.mean(t_wall), 1000 * np.mean(t_cpu), 100 * found / total,
            100 * found_big / max(big, 1), extra))
    image_dir = os.path.join(args.lfw, "images")
    paths = sorted(os.path.join(n, f) for n in os.listdir(image_dir) for f in os.listdir(os.path.join(image_dir, n)))
    paths = paths[:args.lfw_images]
    mtcnn = MTCNN(min_face_size=40, keep_all=True, device="cpu")
    hits, t_cpu = 0, []
    for rel in paths:
        rgb = cv2.cvtColor(cv2.imread(os.path.join(image_dir, rel)), cv2.COLOR_BGR2RGB)
        c0 = time.process_time()
        with torch.no_grad():
            boxes, _ = mtcnn.detect(rgb)
        t_cpu.append(time.process_time() - c0)
        if boxes is not None and any(np.hypot((b[0] + b[2]) / 2 - 125, (b[1] + b[3]) / 2 - 125) <= 30 for b in boxes):
            hits += 1
    print("LFW recall (first %d images sorted by name, centre within 30 px): %d/%d = %.1f %%, %.1f ms CPU per image"
          % (len(paths), hits, len(paths), 100.0 * hits / len(paths), 1000 * np.mean(t_cpu)))
    print("load average after: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))


if __name__ == "__main__":
    main()
