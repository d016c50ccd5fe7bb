#!/usr/bin/env python3
"""Benchmark: time from a face's first camera frame to its entered event, with a 10 Hz camera.

Each trial: the view is empty for 0.2-0.4 s, then an LFW gallery person (enrolled from 5 other photos,
or not enrolled) stands in the upper band of the 1280x720 image, face about 105 px wide, drifting a
few pixels per frame. Frames are taken newest-first (as the node's queue_size=1 subscriber; frames not
taken in time are dropped) and go through PersonDetectionPipeline.process(frame, stamp, now), the node's
image-callback path. Latency = time of the entered event minus the stamp of the first frame showing
the face. Two clocks:

  --clock cpu (default): a simulated timeline in which the camera stamps a frame every 0.1 s and the
    processing advances by the measured CPU time of each process() call (thread_time), i.e. the
    latency this code has when it gets one core to itself. Independent of the other engineers' load.
  --clock wall: a real camera thread and the real clock (inflated by whatever else runs).

  nice -n 10 python3 scripts/benchmark_latency.py --cache /tmp/lfw.npz --trials 8
"""

import argparse
import os
import sys
import threading
import time

import cv2
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from iana_person_detection.face_detection import DetectorConfig, create_detector  # noqa: E402
from iana_person_detection.face_embedding import FaceEmbedder  # noqa: E402
from iana_person_detection.face_matching import Gallery, KnownPerson  # noqa: E402
from iana_person_detection.person_tracker import TrackerConfig  # noqa: E402
from iana_person_detection.pipeline import PersonDetectionPipeline, PipelineConfig  # noqa: E402

PERIOD = 0.1   # s, 10 Hz camera

NO_EARLY = dict(early_known_frames=0, early_unknown_frames=0)
# name: (scale, upsample, ROI end_y or -1, full_detection_interval, TrackerConfig overrides of the defaults
# (and max_embeddings_per_frame of PipelineConfig))
VARIANTS = [
    ("baseline: full frame every frame, 5 frames", 0.5, 1, -1, 1, NO_EARLY),
    ("early decisions", 0.5, 1, -1, 1, {}),
    ("default: 2 frames, tracked ROI (full every 3rd), 1 embedding per frame", 0.5, 1, -1, 3, {}),
    ("session-3 default: 3 frames, early at 2, all faces embedded", 0.5, 1, -1, 3,
     dict(min_track_frames=3, max_embeddings_per_frame=0)),
    # The node's face band cuts the full detection at a row; at tilt -0.15 rad it is 452 (face_band.py),
    # which keeps every face of this scene (photos at y 60-450).
    ("default + face band at tilt -0.15 rad (full detection y < 452)", 0.5, 1, 452, 3, {}),
    ("early + tracked ROI + band y < 480", 0.5, 1, 480, 3, {}),
    ("early + tracked ROI + scale 0.4", 0.4, 1, -1, 3, {}),
    ("early + tracked ROI, unknown at 3 >= 0.60 (round-1 default)", 0.5, 1, -1, 3,
     dict(early_unknown_frames=3, early_unknown_distance=0.60)),
]


class Camera(threading.Thread):
    """Publishes frames[k] stamped with the clock every PERIOD into a one-frame slot."""

    def __init__(self, frames, face_from):
        super().__init__(daemon=True)
        self.frames, self.face_from = frames, face_from
        self.slot, self.cond, self.done = None, threading.Condition(), False
        self.first_face_stamp, self.published = None, 0

    def run(self):
        start = time.time()
        for k, frame in enumerate(self.frames):
            if self.done:
                return
            delay = start + k * PERIOD - time.time()
            if delay > 0:
                time.sleep(delay)
            stamp = time.time()
            if k == self.face_from:
                self.first_face_stamp = stamp
            with self.cond:
                self.slot = (frame, stamp)
                self.published += 1
                self.cond.notify()
        with self.cond:
            self.done = True
            self.cond.notify()

    def newest(self):
        with self.cond:
            while self.slot is None and not self.done:
                self.cond.wait()
            item, self.slot = self.slot, None
            return item


def stage_times(result, stages):
    if not result.cpu_timings:
        return
    key = "full detection" if result.full_detection else "tracked detection"
    stages.setdefault(key, []).append(result.cpu_timings["detect"])
    if result.embedded:
        stages.setdefault("embedding per face", []).append(result.cpu_timings["embed"] / result.embedded)
    stages.setdefault("tracking", []).append(result.cpu_timings["track"])


def run_cpu_clock(pipeline, frames, face_from):
    """Simulated timeline: frame k is stamped k * PERIOD; processing advances by its CPU time.

    Returns ((latency, cpu, entered event) or None, faces embedded until then, frames dropped, stages).
    """
    t, last, embedded, dropped, cpu, stages = 0.0, -1, 0, 0, 0.0, {}
    while True:
        k = int(t / PERIOD + 1e-9)
        if k <= last:                 # nothing new yet: wait for the next frame
            k = last + 1
            t = k * PERIOD
        if k >= len(frames):
            return None, embedded, dropped, stages
        dropped += k - last - 1
        last = k
        stamp = k * PERIOD
        c0 = time.thread_time()
        result = pipeline.process(frames[k], stamp, now=t)
        spent = time.thread_time() - c0
        t += spent
        if k >= face_from:
            cpu += spent
            embedded += result.embedded
            stage_times(result, stages)
        if result.entered and k >= face_from:
            return (t - face_from * PERIOD, cpu, result.entered[0]), embedded, dropped, stages


def run_wall(pipeline, frames, face_from):
    """A real 10 Hz camera thread and the real clock; same returns as run_cpu_clock."""
    camera = Camera(frames, face_from)
    camera.start()
    cpu_start, processed, event, embedded, stages = None, 0, None, 0, {}
    while True:
        item = camera.newest()
        if item is None:
            break
        frame, stamp = item
        if camera.first_face_stamp is not None and cpu_start is None:
            cpu_start = time.process_time()
        result = pipeline.process(frame, stamp, now=time.time())
        processed += 1
        if camera.first_face_stamp is not None and stamp >= camera.first_face_stamp:
            embedded += result.embedded
            stage_times(result, stages)
            if result.entered:
                event = (time.time() - camera.first_face_stamp, time.process_time() - cpu_start, result.entered[0])
                break
    dropped = camera.published - processed
    camera.done = True
    camera.join()
    return event, embedded, dropped, stages


def split_gallery(lfw, seed):
    """The gallery's photos by person, the 18 enrolled and 9 stranger identities (seeded), and the rng after it."""
    lines = [l.split("\t") for l in open(os.path.join(lfw, "gallery.txt")).read().splitlines()
             if l and not l.startswith("#")]
    by_person = {}
    for person, rel in lines:
        by_person.setdefault(person, []).append(rel)
    people = sorted(by_person)
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(people))
    return by_person, [people[i] for i in order[9:]], [people[i] for i in order[:9]], rng


def load(lfw, rel):
    return cv2.cvtColor(cv2.imread(os.path.join(lfw, rel)), cv2.COLOR_BGR2RGB)


def scene(background, photo, count, face_from, rng):
    """count frames: empty before face_from, then the photo in the upper band, drifting."""
    x, y = int(rng.integers(100, 800)), int(rng.integers(60, 200))
    frames = []
    for k in range(count):
        frame = background.copy()
        if k >= face_from:
            dx, dy = 4 * (k - face_from), int(2 * np.sin(k))
            frame[y + dy:y + dy + 250, x + dx:x + dx + 250] = photo
        frames.append(frame)
    return frames


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lfw", default="/work/shared/datasets/faces/lfw")
    parser.add_argument("--trials", type=int, default=8, help="known and as many unknown trials per variant")
    parser.add_argument("--seed", type=int, default=5)
    parser.add_argument("--cache", required=True, help="embeddings written by lfw_embeddings.py")
    parser.add_argument("--variants", default="", help="comma-separated indices into VARIANTS (default: all)")
    parser.add_argument("--clock", choices=("cpu", "wall"), default="cpu")
    args = parser.parse_args()
    by_person, known, unknown, rng = split_gallery(args.lfw, args.seed)
    embedder = FaceEmbedder()
    # Enrolment vectors from lfw_embeddings.py's cache (the same embedder on the HOG box of each photo).
    cache = np.load(args.cache)
    index = {p: i for i, p in enumerate(cache["paths"])}
    enrolled, probes = [], {}
    for pid, person in enumerate(known):
        usable = [rel for rel in by_person[person] if cache["found_hog"][index[rel.replace("images/", "")]]]
        vectors = [cache["embeddings"][index[rel.replace("images/", "")]] for rel in usable[:5]]
        probes[person] = usable[5:]
        enrolled.append(KnownPerson(pid, person, np.vstack(vectors)))
    background = rng.normal(120, 12, size=(720, 1280, 3)).clip(0, 255).astype(np.uint8)
    trials = []
    for k in range(args.trials):
        person = known[k % len(known)]
        trials.append((person, load(args.lfw, probes[person][int(rng.integers(len(probes[person])))])))
    for k in range(args.trials):
        person = unknown[k % len(unknown)]
        trials.append((None, load(args.lfw, by_person[person][int(rng.integers(len(by_person[person])))])))
    print("load average before: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))
    print("%d enrolled, %d trials known + %d unknown per variant, camera %.0f Hz, clock %s" % (
        len(enrolled), args.trials, args.trials, 1 / PERIOD, args.clock))
    print("| variant | known: latency median / max s | CPU median s | right name | unknown: latency median / max s "
          "| named | frames embedded to decide (median) | frames dropped |")
    print("|---|---|---|---|---|---|---|---|")
    stage_lines, trial_lines = [], []
    chosen = [VARIANTS[int(i)] for i in args.variants.split(",")] if args.variants else VARIANTS
    for name, scale, upsample, end_y, interval, overrides in chosen:
        detector = DetectorConfig(scale_factor=scale, hog_upsample=upsample, start_x=0 if end_y > 0 else -1,
                                  end_x=1280, start_y=0, end_y=end_y if end_y > 0 else 720)
        overrides = dict(overrides)
        limit = overrides.pop("max_embeddings_per_frame", PipelineConfig.max_embeddings_per_frame)
        tracker = TrackerConfig(**overrides)
        config = PipelineConfig(detector=detector, tracker=tracker, full_detection_interval=interval,
                                max_embeddings_per_frame=limit)
        results = {"known": [], "unknown": []}
        right, named, dropped, stage_cpu = 0, 0, 0, {}
        for truth, photo in trials:
            face_from = 2 + int(rng.integers(0, 3))
            frames = scene(background, photo, face_from + 25, face_from, rng)
            pipeline = PersonDetectionPipeline(config, Gallery(enrolled), detector=create_detector(detector),
                                               embedder=embedder)
            if args.clock == "wall":
                event, embedded, drops, stages = run_wall(pipeline, frames, face_from)
            else:
                event, embedded, drops, stages = run_cpu_clock(pipeline, frames, face_from)
            dropped += drops
            for key, values in stages.items():
                stage_cpu.setdefault(key, []).extend(values)
            if event is None:
                results["known" if truth else "unknown"].append((float("inf"), float("inf"), embedded))
                continue
            latency, cpu, entered = event
            if truth is not None:
                right += entered.person is not None and entered.person.name == truth
            else:
                named += entered.person is not None
            results["known" if truth else "unknown"].append((latency, cpu, embedded))
        k = np.array(results["known"])
        u = np.array(results["unknown"])
        print("| %s | %.2f / %.2f | %.2f | %d / %d | %.2f / %.2f | %d / %d | %d / %d | %d |" % (
            name, np.median(k[:, 0]), k[:, 0].max(), np.median(k[:, 1]), right, len(k),
            np.median(u[:, 0]), u[:, 0].max(), named, len(u), np.median(k[:, 2]), np.median(u[:, 2]), dropped))
        # latency (faces embedded until the decision) of every trial, sorted by latency
        trial_lines.append("%s: known %s; unknown %s" % (
            name, " ".join("%.2f(%d)" % (v, e) for v, _, e in sorted(map(tuple, k))),
            " ".join("%.2f(%d)" % (v, e) for v, _, e in sorted(map(tuple, u)))))
        stage_lines.append("| %s | %s |" % (name, " | ".join(
            "%.1f (%d)" % (1000 * np.mean(stage_cpu[key]), len(stage_cpu[key])) if stage_cpu.get(key) else "-"
            for key in ("full detection", "tracked detection", "embedding per face", "tracking"))))
        sys.stdout.flush()
    print()
    print("Per-stage CPU ms per call (calls) in the face frames of these trials:")
    print("| variant | full detection | tracked detection | embedding per face | tracking |")
    print("|---|---|---|---|---|")
    for line in stage_lines:
        print(line)
    print()
    print("Latencies of every trial, sorted (s):")
    for line in trial_lines:
        print(line)
    print("load average after: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))


if __name__ == "__main__":
    main()
