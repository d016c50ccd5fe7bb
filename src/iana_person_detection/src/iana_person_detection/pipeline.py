"""One camera frame through detection, embedding and tracking, with per-stage timings.

Detection runs on the whole region of interest every full_detection_interval-th frame (and whenever
no track was seen recently, so a face appearing in an empty view is found in its first frame); in
between only around the recent tracks' boxes (face_detection.detect_faces_near), a few ms instead of
~90 ms. Faces appearing next to somebody already tracked are then found at the next full frame.

The full detection can be limited to the rows above face_band's bound for the head's tilt (the node
passes it), and at most max_embeddings_per_frame faces are embedded per frame (the one nearest a
decision first), so one frame costs at most a detection plus one ~125 ms embedding.

Images older than ignore_images_older_than (stamp vs now) are dropped before any work: a subscriber
queue of 1 still delivers old frames that were buffered in TCP (thesis §4.9.1.1).
"""

import time
from dataclasses import dataclass, field, replace
from typing import Dict, List, Optional

import numpy as np

from .face_detection import (DetectorConfig, FaceBox, create_detector, detect_faces, detect_faces_near,
                             region_of_interest)
from .face_embedding import FaceEmbedder
from .face_matching import Gallery
from .image_conversion import as_rgb, crop_with_margin
from .person_tracker import PersonEntered, PersonLeft, PersonTracker, TrackerConfig


@dataclass
class PipelineConfig:
    detector: DetectorConfig = field(default_factory=DetectorConfig)
    tracker: TrackerConfig = field(default_factory=TrackerConfig)
    ignore_images_older_than: float = 1.0   # s; <= 0 disables the check
    min_face_size: int = 40                 # px (full resolution); smaller faces embed poorly
    preview_margin: float = 0.25            # preview crop = box + this fraction per side
    full_detection_interval: int = 1        # frames; 1 = whole ROI every frame, k = every k-th frame
    track_search_margin: float = 0.75       # tracked search window = box + this times its size per side
    track_search_face_px: int = 100         # px; the tracked window is scaled so the face is this wide
    track_search_max_age: float = 0.5       # s; tracks seen this recently are searched around
    max_embeddings_per_frame: int = 1       # faces embedded per frame (0 = all); see process()


@dataclass
class FrameResult:
    """What one frame produced; skipped is a reason string when the frame was not processed."""

    faces: List[FaceBox] = field(default_factory=list)
    track_ids: List[int] = field(default_factory=list)
    entered: List[PersonEntered] = field(default_factory=list)
    relabelled: List[PersonLeft] = field(default_factory=list)     # unknown tracks now named (in entered)
    previews: Dict[int, np.ndarray] = field(default_factory=dict)   # track id -> RGB crop
    timings: Dict[str, float] = field(default_factory=dict)        # stage -> seconds (wall)
    cpu_timings: Dict[str, float] = field(default_factory=dict)    # stage -> seconds (CPU of this thread)
    embedded: int = 0                                               # faces embedded in this frame
    deferred: int = 0                                               # faces left for a later frame
    full_detection: bool = True                                     # False: only around tracks
    skipped: Optional[str] = None


class PersonDetectionPipeline:
    """Detector + embedder + tracker; not thread-safe (the node holds one lock around it)."""

    def __init__(self, config: PipelineConfig, gallery: Optional[Gallery] = None,
                 detector=None, embedder=None, gallery_ready: bool = True):
        self.config = config
        self.gallery = gallery if gallery is not None else Gallery()
        self.detector = detector if detector is not None else create_detector(config.detector)
        self.embedder = embedder if embedder is not None else FaceEmbedder()
        self.tracker = PersonTracker(config.tracker, self.gallery, gallery_ready)
        self._frames_since_full = None   # None: no full detection yet

    def process(self, rgb: np.ndarray, stamp: float, now: Optional[float] = None,
                max_face_row: Optional[int] = None) -> FrameResult:
        """Runs one frame taken at stamp; now defaults to stamp (no age check).

        rgb: an (h, w, 3) RGB array or an image_conversion.CameraImage (converted only where needed).

        max_face_row (face_band.FaceBand): the full detection searches only rows above it (faces of
        interest cannot appear lower at the head's current tilt); None = the configured ROI.
        """
        result = FrameResult()
        age = (now - stamp) if now is not None else 0.0
        limit = self.config.ignore_images_older_than
        if limit > 0 and age > limit:
            result.skipped = "image is %.2f s old (limit %.2f s)" % (age, limit)
            return result
        start, cpu_start = time.perf_counter(), time.thread_time()
        c = self.config
        near = self.tracker.recent_boxes(stamp, c.track_search_max_age)
        full = (c.full_detection_interval <= 1 or not near or self._frames_since_full is None
                or self._frames_since_full + 1 >= c.full_detection_interval)
        if full:
            boxes = detect_faces(self.detector, rgb, self._band_config(rgb, max_face_row))
            self._frames_since_full = 0
        else:
            boxes = detect_faces_near(self.detector, rgb, near, c.track_search_margin, c.track_search_face_px)
            self._frames_since_full += 1
        result.full_detection = full
        detected, cpu_detected = time.perf_counter(), time.thread_time()
        boxes = [b for b in boxes if min(b.width, b.height) >= self.config.min_face_size]
        claims = self.tracker.claim_without_embedding(stamp, boxes)
        fresh = [k for k, claim in enumerate(claims) if claim is None]
        fresh, deferred = self._select_for_embedding(fresh, boxes)
        if fresh:
            rgb = as_rgb(rgb)   # a CameraImage is converted to RGB only in frames that embed
        embeddings = [self.embedder.embed(rgb, boxes[k]) for k in fresh]
        embedded, cpu_embedded = time.perf_counter(), time.thread_time()
        fresh_ids, entered = self.tracker.observe(stamp, embeddings, [boxes[k] for k in fresh])
        held_ids = self.tracker.hold_without_embedding(stamp, [boxes[k] for k in deferred])
        tracked, cpu_tracked = time.perf_counter(), time.thread_time()
        track_ids = list(claims)
        for k, track_id in list(zip(fresh, fresh_ids)) + list(zip(deferred, held_ids)):
            track_ids[k] = track_id
        result.deferred = len(deferred)
        result.faces, result.track_ids, result.entered = boxes, track_ids, entered
        result.relabelled = self.tracker.take_relabelled()
        result.embedded = len(fresh)
        for event in entered:
            result.previews[event.track_id] = crop_with_margin(
                as_rgb(rgb), boxes[fresh[event.detection_index]], self.config.preview_margin)
        result.timings = {"detect": detected - start, "embed": embedded - detected,
                          "track": tracked - embedded, "total": tracked - start}
        result.cpu_timings = {"detect": cpu_detected - cpu_start, "embed": cpu_embedded - cpu_detected,
                              "track": cpu_tracked - cpu_embedded, "total": cpu_tracked - cpu_start}
        return result

    def _band_config(self, rgb: np.ndarray, max_face_row: Optional[int]) -> DetectorConfig:
        """The detector ROI cut at max_face_row (intersected with the configured ROI)."""
        c = self.config.detector
        if max_face_row is None:
            return c
        height, width = rgb.shape[:2]
        x0, y0, x1, y1 = region_of_interest(c, width, height)
        return replace(c, start_x=x0, end_x=x1, start_y=y0, end_y=max(y0, min(y1, int(max_face_row))))

    def _select_for_embedding(self, fresh: List[int], boxes: List[FaceBox]):
        """Splits the indices of boxes needing an embedding into (embedded now, deferred), both sorted.

        Each embedding costs ~125 ms of one core: two faces entering together would otherwise both
        be embedded in every frame and both be greeted after 4 embeddings (~0.6 s). With a limit,
        the face nearest to a decision goes first (tracker.embedding_priority), the other waits a frame.
        """
        limit = self.config.max_embeddings_per_frame
        if limit <= 0 or len(fresh) <= limit:
            return fresh, []
        keys = self.tracker.embedding_priority([boxes[k] for k in fresh])
        order = sorted(range(len(fresh)), key=lambda i: keys[i])
        return sorted(fresh[i] for i in order[:limit]), sorted(fresh[i] for i in order[limit:])

    def expire(self, now: float) -> List[PersonLeft]:
        """Left events for tracks unseen longer than the leave timeout."""
        return self.tracker.expire(now)
