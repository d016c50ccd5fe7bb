"""Loading the real test photos (test/data, copied from shared/datasets/faces) and composing frames."""

import glob
import os

import cv2
import numpy as np

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def lfw_images(person):
    """RGB 250x250 LFW photos of person, sorted by number."""
    paths = sorted(glob.glob(os.path.join(DATA, "lfw", person, "*.jpg")))
    return [cv2.cvtColor(cv2.imread(p), cv2.COLOR_BGR2RGB) for p in paths]


def yale_images(subject):
    """{variant: RGB image} of one Yale subject (grey GIFs read with Pillow)."""
    from PIL import Image
    out = {}
    for path in sorted(glob.glob(os.path.join(DATA, "yale", subject + ".*"))):
        grey = np.array(Image.open(path).convert("L"))
        out[path.rsplit(".", 1)[1]] = np.dstack([grey, grey, grey])
    return out


def frame_with(photo, x, y, zoom=2.0, size=(1280, 720), seed=0):
    """A size[0] x size[1] RGB frame (noisy grey wall) with photo scaled by zoom at (x, y)."""
    rng = np.random.default_rng(seed)
    frame = rng.normal(120, 12, size=(size[1], size[0], 3)).clip(0, 255).astype(np.uint8)
    if photo is not None:
        scaled = cv2.resize(photo, None, fx=zoom, fy=zoom, interpolation=cv2.INTER_LINEAR)
        h, w = scaled.shape[:2]
        frame[y:y + h, x:x + w] = scaled
    return frame
