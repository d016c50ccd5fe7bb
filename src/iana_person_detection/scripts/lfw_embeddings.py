#!/usr/bin/env python3
"""Benchmark step 1: detect (HOG and Haar) and embed every LFW image of shared/datasets/faces.

Writes an .npz cache used by benchmark_verification.py and benchmark_open_set.py and prints the
detection recall of both detectors. Criterion (as in shared/notes/perception-anchors.md): a
detection whose centre lies within 30 px of the image centre (LFW faces are centred). When HOG finds
no centred face, the embedding uses the median HOG box of the set, so every image gets a vector.

  nice -n 10 python3 scripts/lfw_embeddings.py --lfw /work/shared/datasets/faces/lfw --out /tmp/lfw.npz
"""

import argparse
import os
import sys
import time

import cv2
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from iana_person_detection.face_detection import DetectorConfig, FaceBox, create_detector, detect_faces  # noqa: E402
from iana_person_detection.face_embedding import FaceEmbedder  # noqa: E402


def centred(boxes, width, height, radius=30.0):
    best, best_d = None, radius
    for box in boxes:
        d = np.hypot((box.x_min + box.x_max) / 2 - width / 2, (box.y_min + box.y_max) / 2 - height / 2)
        if d <= best_d:
            best, best_d = box, d
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lfw", default="/work/shared/datasets/faces/lfw")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    image_dir = os.path.join(args.lfw, "images")
    paths = sorted(os.path.join(name, f) for name in os.listdir(image_dir)
                   for f in os.listdir(os.path.join(image_dir, name)) if f.endswith(".jpg"))
    # LFW faces are ~100 px in 250 px images: full resolution with one upsampling step, as in the notes.
    hog_config = DetectorConfig(detector="hog", scale_factor=1.0, hog_upsample=1)
    haar_config = DetectorConfig(detector="haar", scale_factor=1.0)
    hog, haar = create_detector(hog_config), create_detector(haar_config)
    embedder = FaceEmbedder()
    images, hog_boxes, found_hog, found_haar, t_hog, t_haar = [], [], [], [], [], []
    for path in paths:
        rgb = cv2.cvtColor(cv2.imread(os.path.join(image_dir, path)), cv2.COLOR_BGR2RGB)
        h, w = rgb.shape[:2]
        t0 = time.perf_counter()
        box = centred(detect_faces(hog, rgb, hog_config), w, h)
        t1 = time.perf_counter()
        haar_box = centred(detect_faces(haar, rgb, haar_config), w, h)
        t2 = time.perf_counter()
        t_hog.append(t1 - t0)
        t_haar.append(t2 - t1)
        found_hog.append(box is not None)
        found_haar.append(haar_box is not None)
        hog_boxes.append(box)
        images.append(rgb)
    sizes = np.array([[b.x_min, b.y_min, b.x_max, b.y_max] for b in hog_boxes if b is not None])
    median = FaceBox(*[int(v) for v in np.median(sizes, axis=0)], score=0.0)
    embeddings, t_embed = [], []
    for rgb, box in zip(images, hog_boxes):
        t0 = time.perf_counter()
        embeddings.append(embedder.embed(rgb, box or median))
        t_embed.append(time.perf_counter() - t0)
    np.savez(args.out, paths=np.array(paths), embeddings=np.vstack(embeddings),
             found_hog=np.array(found_hog), found_haar=np.array(found_haar))
    n = len(paths)
    print("images: %d" % n)
    print("HOG (scale 1, upsample 1) recall: %d/%d = %.1f %%, %.1f ms per 250x250 image"
          % (sum(found_hog), n, 100.0 * sum(found_hog) / n, 1000 * np.mean(t_hog)))
    print("Haar frontalface_default recall: %d/%d = %.1f %%, %.1f ms per image"
          % (sum(found_haar), n, 100.0 * sum(found_haar) / n, 1000 * np.mean(t_haar)))
    print("embedding: %.1f ms per face (median %.1f)" % (1000 * np.mean(t_embed), 1000 * np.median(t_embed)))


if __name__ == "__main__":
    main()
