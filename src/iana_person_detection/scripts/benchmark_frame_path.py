#!/usr/bin/env python3
"""Benchmark: CPU and wall time of the node's whole per-frame path, without ROS running.

Each frame is a serialised sensor_msgs/Image (bgr8 1280x720, as iana_sim publishes) and goes through what
person_detection_node's image callback does: deserialise, read the pixels (session 5: image_to_rgb, a full
RGB copy; now: CameraImage, grey band only), PersonDetectionPipeline.process with the face band's row for
the head tilt, and the FaceBoundingBoxes message. Scenes as benchmark_node_rate.py (`empty` wall, or
`people`: LFW photos placed by the camera geometry, 1-2 people 0.8-2.5 m away per layout, held --hold s,
then 1 s empty), stamped at --rate so that the tracker's timers (re-embedding every 0.5 s, leaving
after 5 s) act as with a camera at that rate. Printed per variant: CPU ms per frame (process time, all
threads), wall ms per frame, the fps they allow, per-step CPU of the calling thread, embeddings.

  nice -n 10 python3 scripts/benchmark_frame_path.py --scene empty --frames 150
  nice -n 10 python3 scripts/benchmark_frame_path.py --scene people --frames 300
"""

import argparse
import io
import os
import sys
import time

import numpy as np
from iana_msgs.msg import FaceBoundingBox, FaceBoundingBoxes
from sensor_msgs.msg import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_face_band import make_frames  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from iana_person_detection.face_band import FaceBand, FaceBandConfig  # noqa: E402
from iana_person_detection.face_detection import DetectorConfig, create_detector  # noqa: E402
from iana_person_detection.face_embedding import FaceEmbedder  # noqa: E402
from iana_person_detection.image_conversion import CameraImage, image_to_rgb  # noqa: E402
from iana_person_detection.person_tracker import TrackerConfig  # noqa: E402
from iana_person_detection.pipeline import PersonDetectionPipeline, PipelineConfig  # noqa: E402

W, H = 1280, 720
# name: (CameraImage instead of image_to_rgb, HOG threads)
VARIANTS = {
    "s5": ("session-5 node path: image_to_rgb copy, HOG in one thread", False, 1),
    "view": ("CameraImage (grey band only), HOG in one thread", True, 1),
    "strips": ("CameraImage, HOG on 2 column strips in 2 threads (default since session 6)", True, 2),
}


def serialised(bgr):
    msg = Image(height=H, width=W, encoding="bgr8", step=W * 3, data=np.ascontiguousarray(bgr).tobytes())
    msg.header.frame_id = "wide_camera_optical_frame"
    buffer = io.BytesIO()
    msg.serialize(buffer)
    return buffer.getvalue()


def scene_frames(args):
    """(serialised message, stamp) per frame."""
    rng = np.random.default_rng(args.seed)
    walls = [serialised(rng.normal(120, 12, size=(H, W, 3)).clip(0, 255).astype(np.uint8)) for _ in range(4)]
    layouts = []
    if args.scene == "people":
        for frame, _, _ in make_frames(args.lfw, args.layouts, args.seed, FaceBandConfig(), (args.tilt,), (0.8, 2.5)):
            bgr = frame[:, :, ::-1]
            layouts.append([serialised(np.roll(bgr, 2 * k, axis=1)) for k in range(8)])
    out = []
    for n in range(args.frames):
        t = n / args.rate
        cycle = args.hold + 1.0
        k, phase = int(t // cycle), t % cycle
        if not layouts or phase >= args.hold:
            out.append((walls[n % len(walls)], t))
        else:
            drift = layouts[k % len(layouts)]
            m = int(phase * args.rate) % (2 * len(drift) - 2)
            out.append((drift[m if m < len(drift) else 2 * len(drift) - 2 - m], t))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lfw", default="/work/shared/datasets/faces/lfw")
    parser.add_argument("--scene", choices=("empty", "people"), default="empty")
    parser.add_argument("--frames", type=int, default=150)
    parser.add_argument("--rate", type=float, default=20.0, help="Hz of the stamps")
    parser.add_argument("--tilt", type=float, default=-0.35, help="rad, head tilt (face band)")
    parser.add_argument("--hold", type=float, default=4.0)
    parser.add_argument("--layouts", type=int, default=8)
    parser.add_argument("--seed", type=int, default=21)
    parser.add_argument("--variants", default="s5,view,strips")
    args = parser.parse_args()
    frames = scene_frames(args)
    band = FaceBand(FaceBandConfig(min_face_px=72.0))
    row = band.max_row(args.tilt, W, H)
    embedder = FaceEmbedder()
    print("load average before: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))
    print("scene %s, %d frames stamped at %.0f Hz, tilt %.2f rad (band row %d)" % (
        args.scene, len(frames), args.rate, args.tilt, row))
    print("| variant | CPU ms / frame | wall ms / frame | fps by CPU | fps by wall | deserialise | pixels | "
          "detect (calling thread) | embed | embeddings | faces |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for key in args.variants.split(","):
        name, in_place, threads = VARIANTS[key]
        config = PipelineConfig(
            detector=DetectorConfig(scale_factor=0.5, hog_upsample=1, hog_threads=threads, hog_strip_overlap=192),
            tracker=TrackerConfig(), full_detection_interval=3)
        pipeline = PersonDetectionPipeline(config, detector=create_detector(config.detector), embedder=embedder)
        steps = {"deserialise": 0.0, "pixels": 0.0, "detect": 0.0, "embed": 0.0}
        embeddings = faces = 0
        cpu0, wall0 = time.process_time(), time.perf_counter()
        for data, stamp in frames:
            t0 = time.thread_time()
            msg = Image().deserialize(data)
            t1 = time.thread_time()
            if in_place:
                image = CameraImage(msg.encoding, msg.height, msg.width, msg.step, msg.data)
            else:
                image = image_to_rgb(msg.encoding, msg.height, msg.width, msg.step, bytes(msg.data))
            t2 = time.thread_time()
            result = pipeline.process(image, stamp, stamp, row)
            FaceBoundingBoxes(header=msg.header, image_width=msg.width, image_height=msg.height,
                              faces=[FaceBoundingBox(x_min=b.x_min, y_min=b.y_min, x_max=b.x_max, y_max=b.y_max,
                                                     confidence=b.score, person_id=tid)
                                     for b, tid in zip(result.faces, result.track_ids)]).serialize(io.BytesIO())
            steps["deserialise"] += t1 - t0
            steps["pixels"] += t2 - t1
            steps["detect"] += result.cpu_timings.get("detect", 0.0)
            steps["embed"] += result.cpu_timings.get("embed", 0.0)
            embeddings += result.embedded
            faces += len(result.faces)
        cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
        n = float(len(frames))
        print("| %s | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %.1f | %.1f | %d | %d |" % (
            name, 1000 * cpu / n, 1000 * wall / n, n / cpu, n / wall, 1000 * steps["deserialise"] / n,
            1000 * steps["pixels"] / n, 1000 * steps["detect"] / n, 1000 * steps["embed"] / n, embeddings, faces))
        sys.stdout.flush()
    print("load average after: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))


if __name__ == "__main__":
    main()
