"""Face detection on a downscaled region of interest, boxes returned in full-resolution pixels.

Two detectors (thesis §3.9.2.1): dlib's HOG (few false positives) and OpenCV's Haar cascade (the
faster one on the thesis robot). Detecting on a smaller image saves time; recognition later uses the
full-resolution image (thesis §3.9.2.2), so only the boxes cross that boundary.
"""

import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace
from typing import List, Optional, Sequence, Tuple

import numpy as np

from .image_conversion import gray_region

HAAR_CASCADE_DIRS = ("/usr/share/opencv4/haarcascades", "/usr/share/opencv/haarcascades")


class ModelError(RuntimeError):
    """A model file is missing or cannot be loaded."""


@dataclass(frozen=True)
class FaceBox:
    """A face in image pixels: [x_min, x_max) x [y_min, y_max); score is 0..1 (not calibrated)."""

    x_min: int
    y_min: int
    x_max: int
    y_max: int
    score: float

    @property
    def width(self) -> int:
        return self.x_max - self.x_min

    @property
    def height(self) -> int:
        return self.y_max - self.y_min


@dataclass
class DetectorConfig:
    """How and where faces are searched (thesis §4.9.1.1 parameters)."""

    detector: str = "hog"          # "hog" (dlib) or "haar" (OpenCV)
    scale_factor: float = 0.5      # detection image = ROI scaled by this (0 < s <= 1)
    start_x: int = -1              # ROI in full-resolution px; start_x = -1 means the whole image
    end_x: int = 700
    start_y: int = 0
    end_y: int = 300
    hog_upsample: int = 0          # dlib pyramid upsampling; each step finds 2x smaller faces, ~4x slower
    hog_adjust_threshold: float = 0.0
    haar_cascade: str = "haarcascade_frontalface_default.xml"
    haar_scale_step: float = 1.1
    haar_min_neighbors: int = 5
    haar_min_size: int = 30        # px in the detection image
    hog_threads: int = 1           # HOG on this many column strips in parallel threads (dlib releases the GIL)
    hog_strip_overlap: int = 192   # px at full resolution shared by neighbouring strips (see StripHogDetector)


def _sigmoid(value: float) -> float:
    return 1.0 / (1.0 + math.exp(-value))


class HogFaceDetector:
    """dlib's frontal HOG + linear SVM detector."""

    def __init__(self, upsample: int = 0, adjust_threshold: float = 0.0):
        import dlib
        self._detector = dlib.get_frontal_face_detector()
        self._upsample = int(upsample)
        self._adjust = float(adjust_threshold)

    def detect(self, gray: np.ndarray, upsample: Optional[int] = None) -> List[Tuple[int, int, int, int, float]]:
        """Returns (x, y, w, h, score) boxes in the given 8-bit grey image (upsample None: the configured one)."""
        rects, scores, _ = self._detector.run(gray, self._upsample if upsample is None else int(upsample),
                                              self._adjust)
        return [(r.left(), r.top(), r.width(), r.height(), _sigmoid(s)) for r, s in zip(rects, scores)]


class StripHogDetector:
    """dlib's HOG on vertical strips of the image, one thread per strip, so that one frame uses several cores.

    dlib's run() releases the GIL (benchmark_gil.py), and a frame's cost is proportional to its pixels, so
    two strips take about half the wall time of the whole image. Neighbouring strips share overlap px:
    a face whose box (plus the HOG window's border cells) is narrower than overlap / 2 on either side of
    the cut lies whole in one strip (the nearest face of interest, 0.8 m away, is 133 px at full
    resolution). Faces found in both strips are kept once. Images narrower than 4 overlaps (the tracked
    windows) are searched in one piece.
    """

    def __init__(self, upsample: int = 0, adjust_threshold: float = 0.0, threads: int = 2, overlap: int = 96):
        self._strips = [HogFaceDetector(upsample, adjust_threshold) for _ in range(max(1, int(threads)))]
        self._overlap = max(0, int(overlap))   # px in the detection image
        self._pool = ThreadPoolExecutor(len(self._strips) - 1) if len(self._strips) > 1 else None

    def detect(self, gray: np.ndarray, upsample: Optional[int] = None) -> List[Tuple[int, int, int, int, float]]:
        """Returns (x, y, w, h, score) boxes in the whole grey image."""
        width = gray.shape[1]
        count = len(self._strips)
        if count == 1 or width < 4 * max(self._overlap, 1):
            return self._strips[0].detect(gray, upsample)
        # Cuts on multiples of 4 px: with upsampling 1 the HOG's 8 px cells of the strips then fall on the
        # same pixels as in the whole image.
        cuts = [int(round(width * k / count / 4.0)) * 4 for k in range(count + 1)]
        half = -(-self._overlap // 8) * 4
        spans = [(max(0, cuts[k] - half), min(width, cuts[k + 1] + half)) for k in range(count)]
        futures = [self._pool.submit(self._strips[k].detect, np.ascontiguousarray(gray[:, a:b]), upsample)
                   for k, (a, b) in enumerate(spans) if k > 0]
        found = [[(x + spans[0][0], y, w, h, s) for x, y, w, h, s in
                  self._strips[0].detect(np.ascontiguousarray(gray[:, spans[0][0]:spans[0][1]]), upsample)]]
        for (a, _), future in zip(spans[1:], futures):
            found.append([(x + a, y, w, h, s) for x, y, w, h, s in future.result()])
        boxes: List[Tuple[int, int, int, int, float]] = []
        for box in (b for strip in found for b in strip):
            same = [k for k, other in enumerate(boxes) if _iou_xywh(box, other) > 0.5]
            if not same:
                boxes.append(box)
            elif box[4] > boxes[same[0]][4]:
                boxes[same[0]] = box
        return boxes


def _iou_xywh(a, b) -> float:
    w = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    h = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    inter = max(0, w) * max(0, h)
    union = a[2] * a[3] + b[2] * b[3] - inter
    return inter / union if union > 0 else 0.0


class HaarFaceDetector:
    """OpenCV's Viola-Jones cascade (Debian opencv-data XML files)."""

    def __init__(self, cascade: str, scale_step: float = 1.1, min_neighbors: int = 5, min_size: int = 30):
        import cv2
        path = cascade if os.path.isabs(cascade) else _find_cascade(cascade)
        self._cascade = cv2.CascadeClassifier(path)
        if self._cascade.empty():
            raise ModelError("cannot load Haar cascade %s" % path)
        self._scale_step = scale_step
        self._min_neighbors = min_neighbors
        self._min_size = (min_size, min_size)

    def detect(self, gray: np.ndarray, upsample: Optional[int] = None) -> List[Tuple[int, int, int, int, float]]:
        """Returns (x, y, w, h, score) boxes (upsample is a HOG option, ignored); score rises with the cascade's final-stage weight."""
        rects, _, weights = self._cascade.detectMultiScale3(
            gray, scaleFactor=self._scale_step, minNeighbors=self._min_neighbors,
            minSize=self._min_size, outputRejectLevels=True)
        return [(int(x), int(y), int(w), int(h), _sigmoid(float(wt)))
                for (x, y, w, h), wt in zip(np.reshape(rects, (-1, 4)), np.ravel(weights))]


def _find_cascade(name: str) -> str:
    for directory in HAAR_CASCADE_DIRS:
        candidate = os.path.join(directory, name)
        if os.path.exists(candidate):
            return candidate
    raise ModelError("Haar cascade %s not found in %s (Debian package opencv-data)"
                     % (name, ", ".join(HAAR_CASCADE_DIRS)))


MAX_DETECTION_THREADS = 8   # a 2-core robot gains nothing from more strips; each one holds a dlib detector


def check_strip_settings(config: DetectorConfig) -> Tuple[DetectorConfig, List[str]]:
    """The config with an out-of-range hog_threads / hog_strip_overlap replaced by a safe value, and one
    message per replacement (the node logs them and keeps running). A negative overlap would lose faces on
    the cuts, a huge thread count would build a detector per strip."""
    errors = []
    threads, overlap = config.hog_threads, config.hog_strip_overlap
    if not 1 <= threads <= MAX_DETECTION_THREADS:
        errors.append("detection_threads must be in [1, %d], got %r; using 1 (one detector, no strips)"
                      % (MAX_DETECTION_THREADS, threads))
        threads = 1
    if overlap < 0:
        default = DetectorConfig.hog_strip_overlap
        errors.append("hog_strip_overlap must be >= 0 px, got %r; using %d" % (overlap, default))
        overlap = default
    return replace(config, hog_threads=threads, hog_strip_overlap=overlap), errors


def create_detector(config: DetectorConfig):
    """Builds the detector named in config; raises ModelError or ValueError."""
    if config.detector == "hog":
        if config.hog_threads > 1:
            return StripHogDetector(config.hog_upsample, config.hog_adjust_threshold, config.hog_threads,
                                    int(round(config.hog_strip_overlap * config.scale_factor)))
        return HogFaceDetector(config.hog_upsample, config.hog_adjust_threshold)
    if config.detector == "haar":
        return HaarFaceDetector(config.haar_cascade, config.haar_scale_step,
                                config.haar_min_neighbors, config.haar_min_size)
    raise ValueError("unknown detector '%s' (expected 'hog' or 'haar')" % config.detector)


def region_of_interest(config: DetectorConfig, width: int, height: int) -> Tuple[int, int, int, int]:
    """The ROI (x0, y0, x1, y1) clipped to the image; the whole image when start_x < 0."""
    if config.start_x < 0:
        return 0, 0, width, height
    x0 = min(max(config.start_x, 0), width)
    x1 = min(max(config.end_x, x0), width)
    y0 = min(max(config.start_y, 0), height)
    y1 = min(max(config.end_y, y0), height)
    return x0, y0, x1, y1


def detect_faces(detector, image: np.ndarray, config: DetectorConfig) -> List[FaceBox]:
    """Detects faces in the ROI of image scaled by config.scale_factor.

    Args:
        detector: HogFaceDetector or HaarFaceDetector.
        image: full-resolution RGB (h, w, 3) or grey (h, w) uint8 image, or an image_conversion.CameraImage
            (only the ROI is converted to grey).
    Returns:
        Boxes in full-resolution pixel coordinates, clipped to the image.
    """
    import cv2
    if not 0.0 < config.scale_factor <= 1.0:
        raise ValueError("scale_factor must be in (0, 1], got %r" % config.scale_factor)
    height, width = image.shape[:2]
    x0, y0, x1, y1 = region_of_interest(config, width, height)
    if x1 - x0 < 2 or y1 - y0 < 2:
        return []
    gray = gray_region(image, x0, y0, x1, y1)
    scale = config.scale_factor
    if scale < 1.0:
        small_size = (max(1, int(round((x1 - x0) * scale))), max(1, int(round((y1 - y0) * scale))))
        gray = cv2.resize(gray, small_size, interpolation=cv2.INTER_AREA)
    gray = np.ascontiguousarray(gray)
    boxes = []
    for x, y, w, h, score in detector.detect(gray):
        bx0 = int(round(x / scale)) + x0
        by0 = int(round(y / scale)) + y0
        bx1 = int(round((x + w) / scale)) + x0
        by1 = int(round((y + h) / scale)) + y0
        bx0, bx1 = max(bx0, 0), min(bx1, width)
        by0, by1 = max(by0, 0), min(by1, height)
        if bx1 > bx0 and by1 > by0:
            boxes.append(FaceBox(bx0, by0, bx1, by1, float(score)))
    return boxes


def _iou(a: FaceBox, b: FaceBox) -> float:
    w = min(a.x_max, b.x_max) - max(a.x_min, b.x_min)
    h = min(a.y_max, b.y_max) - max(a.y_min, b.y_min)
    inter = max(0, w) * max(0, h)
    union = a.width * a.height + b.width * b.height - inter
    return inter / union if union > 0 else 0.0


def detect_faces_near(detector, image: np.ndarray, previous: Sequence[Tuple[int, int, int, int]],
                      margin: float = 0.75, face_px: int = 100) -> List[FaceBox]:
    """Detects faces only around the boxes of the previous frame (tracked region of interest).

    Each search window is a previous box (x0, y0, x1, y1, full-resolution px) enlarged by margin
    times its size on every side, scaled so that the face is about face_px wide: dlib's HOG window
    is 80 px, so a face of ~100 px is found without pyramid upsampling even if it shrinks by 20 %
    or grows; the window costs the same whatever the face size (a few ms instead of a full frame), and
    a small face (found by the full detection with upsampling) is enlarged to face_px.
    Boxes found twice (overlapping windows) are kept once.
    """
    import cv2
    height, width = image.shape[:2]
    found: List[FaceBox] = []
    for bx0, by0, bx1, by1 in previous:
        size = max(bx1 - bx0, by1 - by0, 1)
        x0, y0 = max(0, int(bx0 - margin * size)), max(0, int(by0 - margin * size))
        x1, y1 = min(width, int(bx1 + margin * size)), min(height, int(by1 + margin * size))
        if x1 - x0 < 2 or y1 - y0 < 2:
            continue
        # Small faces are enlarged (cheaper than dlib's 2x pyramid upsampling of the whole window).
        scale = float(face_px) / size
        gray = gray_region(image, x0, y0, x1, y1)
        if abs(scale - 1.0) > 0.05:
            gray = cv2.resize(gray, (max(1, int(round((x1 - x0) * scale))), max(1, int(round((y1 - y0) * scale)))),
                              interpolation=cv2.INTER_AREA if scale < 1.0 else cv2.INTER_LINEAR)
        else:
            scale = 1.0
        for x, y, w, h, score in detector.detect(np.ascontiguousarray(gray), upsample=0):
            box = FaceBox(max(0, int(round(x / scale)) + x0), max(0, int(round(y / scale)) + y0),
                          min(width, int(round((x + w) / scale)) + x0), min(height, int(round((y + h) / scale)) + y0),
                          float(score))
            if box.width <= 0 or box.height <= 0:
                continue
            duplicate = [k for k, other in enumerate(found) if _iou(box, other) > 0.5]
            if not duplicate:
                found.append(box)
            elif box.score > found[duplicate[0]].score:
                found[duplicate[0]] = box
    return found
