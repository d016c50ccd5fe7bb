"""Keeps identities of faces across frames and turns them into entered / left events.

A face seen in a new frame continues the track whose recent mean embedding is nearest (within
same_track_distance); otherwise it starts a pending track. The track's frames are matched against
the gallery (face_matching.decide_track): after min_track_frames sightings, or earlier when the case
is clear (early_* parameters), the track becomes known or unknown and emits "entered". A decided track
that is not seen for leave_timeout_sec emits "left"; a pending track that disappears is dropped
silently, so a face glimpsed for a frame or two greets nobody.

An unknown track is decided again at its next embedding after the gallery has changed (somebody was
enrolled, typically the very person in view after IANA asked for their name): if it now matches a
person by the same rule, the tracker reports the unknown person as left and the known one as entered.
"""

from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from .face_matching import DecisionRule, Gallery, KnownPerson, accepts_update, append_capped, decide_track

PENDING, KNOWN, UNKNOWN = "pending", "known", "unknown"


@dataclass
class TrackerConfig:
    """Tracker parameters (times in seconds of the image stamps)."""

    match_threshold: float = 0.5          # mean frame distance to a person mean, see face_matching
    min_track_frames: int = 2             # frames averaged before deciding known / unknown
    early_known_frames: int = 2           # a clear known face is decided after this many frames (0: never early)
    early_known_distance: float = 0.45    # ... when its mean frame distance is at most this
    early_unknown_frames: int = 2         # a clear stranger is decided after this many frames (0: never early)
    early_unknown_distance: float = 0.55  # ... when the mean distance to everybody is at least this
    same_track_distance: float = 0.6      # a frame continues a track within this distance
    overlap_track_distance: float = 0.75  # ... or within this one if its box overlaps the track's last box
    min_track_overlap: float = 0.3        # intersection over union that counts as "same place"
    association_window: int = 10          # a track is compared by the mean of its last N frames
    leave_timeout_sec: float = 5.0        # decided track unseen this long -> "left"
    max_track_vectors: int = 30           # embeddings kept per track (sent with UnknownPersonEntered)
    min_confidence_update: float = 0.8    # see face_matching.accepts_update
    feature_update_interval_sec: float = 10.0  # at most one learnt vector per person per interval
    person_max_feature_vector_count: int = 30  # mirrors the store's cap in the local gallery
    reembed_interval_sec: float = 0.5     # a decided face that stays in place is re-embedded this often
    min_reuse_overlap: float = 0.5        # IoU with a decided track's last box that skips the embedding


@dataclass
class Track:
    id: int
    first_seen: float
    last_seen: float
    embeddings: List[np.ndarray] = field(default_factory=list)
    state: str = PENDING
    person: Optional[KnownPerson] = None
    last_box: Optional[Tuple[int, int, int, int]] = None
    last_embedded: float = float("-inf")
    distance: float = float("inf")
    gallery_version: int = -1     # gallery version the track's decision was made against

    def recent_mean(self, window: int) -> np.ndarray:
        return np.mean(self.embeddings[-window:], axis=0)

    def mean(self) -> np.ndarray:
        return np.mean(self.embeddings, axis=0)


@dataclass
class PersonEntered:
    """A track was decided; person is None for an unknown person."""

    track_id: int
    person: Optional[KnownPerson]
    stamp: float
    detection_index: int          # which detection of the observed frame triggered it
    face_vectors: np.ndarray      # the track's embeddings so far (n, 128)
    distance: float               # mean frame distance to the nearest person mean


@dataclass
class PersonLeft:
    """A decided track has not been seen for leave_timeout_sec."""

    track_id: int
    person: Optional[KnownPerson]
    last_seen: float


@dataclass
class FeatureUpdate:
    """Vectors to append to a stored person (the store applies the same cap)."""

    person_id: int
    vectors: np.ndarray


class PersonTracker:
    """Associates per-frame face embeddings into tracks and emits events; not thread-safe."""

    def __init__(self, config: TrackerConfig, gallery: Gallery, gallery_ready: bool = True):
        self.config = config
        self.gallery = gallery
        # Until the stored people are loaded, nobody is decided: otherwise everyone would be "unknown".
        self.gallery_ready = gallery_ready
        self._tracks: Dict[int, Track] = {}
        self._next_id = 1
        self._last_update: Dict[int, float] = {}
        self._pending_updates: List[FeatureUpdate] = []
        self._relabelled: List[PersonLeft] = []

    @property
    def tracks(self) -> List[Track]:
        return list(self._tracks.values())

    def observe(self, stamp: float, embeddings: Sequence[np.ndarray],
                boxes: Optional[Sequence] = None) -> Tuple[List[int], List[PersonEntered]]:
        """Adds one frame's face embeddings (and their boxes, objects with x_min..y_max, if known).

        Returns:
            the track id of every embedding (same order) and the entered events this frame caused.
        """
        boxes = list(boxes) if boxes is not None else [None] * len(embeddings)
        assigned = self._associate(embeddings, boxes)
        track_ids: List[int] = []
        events: List[PersonEntered] = []
        for index, embedding in enumerate(embeddings):
            track = assigned.get(index)
            if track is None:
                track = Track(self._next_id, stamp, stamp)
                self._next_id += 1
                self._tracks[track.id] = track
            track.last_seen = max(track.last_seen, stamp)
            if boxes[index] is not None:
                b = boxes[index]
                track.last_box = (b.x_min, b.y_min, b.x_max, b.y_max)
            track.last_embedded = stamp
            track.embeddings.append(np.asarray(embedding, dtype=np.float32))
            del track.embeddings[:-self.config.max_track_vectors]
            track_ids.append(track.id)
            if track.state == PENDING:
                event = self._maybe_decide(track, stamp, index)
                if event is not None:
                    events.append(event)
            elif track.state == UNKNOWN and track.gallery_version != self.gallery.version:
                event = self._maybe_redecide(track, stamp, index)
                if event is not None:
                    events.append(event)
            elif track.state == KNOWN:
                self._maybe_learn(track, embedding, stamp)
        return track_ids, events

    def claim_without_embedding(self, stamp: float, boxes: Sequence) -> List[Optional[int]]:
        """For each box, the id of a decided track it continues without a new embedding, else None.

        A box qualifies when it overlaps one decided track's last box by min_reuse_overlap and that
        track was embedded less than reembed_interval_sec ago: a known face standing still is then
        not re-embedded every frame (133 ms each). Claimed tracks are marked seen at stamp.
        """
        claims: List[Optional[int]] = []
        used = set()
        for box in boxes:
            best, best_iou = None, self.config.min_reuse_overlap
            for track in self._tracks.values():
                if track.state == PENDING or track.id in used:
                    continue
                if stamp - track.last_embedded >= self.config.reembed_interval_sec:
                    continue
                overlap = _iou(box, track.last_box)
                if overlap >= best_iou:
                    best, best_iou = track, overlap
            if best is not None:
                used.add(best.id)
                best.last_seen = max(best.last_seen, stamp)
                best.last_box = (box.x_min, box.y_min, box.x_max, box.y_max)
            claims.append(best.id if best is not None else None)
        return claims

    def embedding_priority(self, boxes: Sequence) -> List[Tuple[int, int]]:
        """Sort keys (lower first) for boxes that need an embedding, when not all fit in one frame.

        A box in the place of a pending track comes first (its next embedding may decide it, so one
        person is greeted at 2 frames instead of two people at 4), then a face in no track's place,
        then a decided track due for re-embedding; within a kind the larger (nearer) face first.
        """
        keys = []
        for box in boxes:
            here = [t for t in self._tracks.values() if _iou(box, t.last_box) >= self.config.min_track_overlap]
            kind = 0 if any(t.state == PENDING for t in here) else (2 if here else 1)
            keys.append((kind, -(box.x_max - box.x_min) * (box.y_max - box.y_min)))
        return keys

    def hold_without_embedding(self, stamp: float, boxes: Sequence) -> List[int]:
        """Marks the track in each deferred box's place as seen at stamp (no embedding this frame).

        The track (any state) whose last box overlaps by min_reuse_overlap keeps being searched
        around and does not time out while it waits for an embedding; returns its id, 0 where no
        track is in that place (the face is found again by the next full detection).
        """
        ids = []
        used = set()
        for box in boxes:
            best, best_iou = None, self.config.min_reuse_overlap
            for track in self._tracks.values():
                overlap = _iou(box, track.last_box)
                if track.id not in used and overlap >= best_iou:
                    best, best_iou = track, overlap
            if best is None:
                ids.append(0)
                continue
            used.add(best.id)
            best.last_seen = max(best.last_seen, stamp)
            best.last_box = (box.x_min, box.y_min, box.x_max, box.y_max)
            ids.append(best.id)
        return ids

    def recent_boxes(self, stamp: float, max_age: float) -> List[Tuple[int, int, int, int]]:
        """Last boxes (x0, y0, x1, y1) of the tracks seen at most max_age before stamp."""
        return [t.last_box for t in self._tracks.values()
                if t.last_box is not None and stamp - t.last_seen <= max_age]

    def expire(self, now: float) -> List[PersonLeft]:
        """Removes tracks unseen for leave_timeout_sec; returns "left" for the decided ones."""
        events = []
        for track_id in [t.id for t in self._tracks.values()
                         if now - t.last_seen > self.config.leave_timeout_sec]:
            track = self._tracks.pop(track_id)
            if track.state != PENDING:
                events.append(PersonLeft(track.id, track.person, track.last_seen))
        return events

    def take_relabelled(self) -> List[PersonLeft]:
        """"Left" events of unknown tracks that were named since the last call (see _maybe_redecide)."""
        events, self._relabelled = self._relabelled, []
        return events

    def take_feature_updates(self) -> List[FeatureUpdate]:
        """The learnt vectors since the last call (to be written to the store)."""
        updates, self._pending_updates = self._pending_updates, []
        return updates

    def _associate(self, embeddings: Sequence[np.ndarray], boxes: Sequence) -> Dict[int, Track]:
        """Greedy one-to-one assignment by embedding distance. A face in the same place as a track's
        last box may differ more (turned head, motion blur) and still continue it."""
        tracks = list(self._tracks.values())
        if not tracks or not len(embeddings):
            return {}
        means = np.vstack([t.recent_mean(self.config.association_window) for t in tracks])
        pairs = []
        for index, embedding in enumerate(embeddings):
            distances = np.linalg.norm(means - np.asarray(embedding, dtype=np.float32), axis=1)
            for k, d in enumerate(distances):
                near = d < self.config.same_track_distance
                overlapping = (d < self.config.overlap_track_distance and
                               _iou(boxes[index], tracks[k].last_box) >= self.config.min_track_overlap)
                if near or overlapping:
                    pairs.append((float(d), index, k))
        assigned: Dict[int, Track] = {}
        used_tracks = set()
        for _, index, k in sorted(pairs):
            if index not in assigned and k not in used_tracks:
                assigned[index] = tracks[k]
                used_tracks.add(k)
        return assigned

    def _maybe_decide(self, track: Track, stamp: float, index: int) -> Optional[PersonEntered]:
        if not self.gallery_ready:
            return None
        state, person, distance = decide_track(self.gallery, np.vstack(track.embeddings), self._rule())
        if state is None:
            track.distance = distance
            return None
        track.state = KNOWN if state == "known" else UNKNOWN
        track.person = person
        track.distance = distance
        track.gallery_version = self.gallery.version
        if person is not None:
            # The decision itself counts as the first update opportunity, not as an update.
            self._last_update.setdefault(person.id, stamp)
        return PersonEntered(track.id, person, stamp, index, np.vstack(track.embeddings), distance)

    def _rule(self) -> DecisionRule:
        c = self.config
        return DecisionRule(c.match_threshold, c.min_track_frames, c.early_known_frames,
                            c.early_known_distance, c.early_unknown_frames, c.early_unknown_distance)

    def _maybe_redecide(self, track: Track, stamp: float, index: int) -> Optional[PersonEntered]:
        """An unknown track against a changed gallery: named by the same rule as a pending track (over
        all its frames, up to max_track_vectors), otherwise it stays unknown until the next change."""
        track.gallery_version = self.gallery.version
        state, person, distance = decide_track(self.gallery, np.vstack(track.embeddings), self._rule())
        if state != "known":
            return None
        self._relabelled.append(PersonLeft(track.id, None, stamp))
        track.state, track.person, track.distance = KNOWN, person, distance
        self._last_update.setdefault(person.id, stamp)
        return PersonEntered(track.id, person, stamp, index, np.vstack(track.embeddings), distance)

    def _maybe_learn(self, track: Track, embedding: np.ndarray, stamp: float) -> None:
        person_id = track.person.id
        last = self._last_update.get(person_id)
        if last is not None and stamp - last < self.config.feature_update_interval_sec:
            return
        if not accepts_update(self.gallery, person_id, embedding, self.config.min_confidence_update):
            return
        person = self.gallery.get(person_id)
        if person is None:   # removed from the store since the track was decided
            return
        self._last_update[person_id] = stamp
        vector = np.asarray(embedding, dtype=np.float32).reshape(1, -1)
        updated = KnownPerson(person.id, person.name, append_capped(
            person.vectors, vector, self.config.person_max_feature_vector_count))
        self.gallery.put(updated)
        track.person = updated
        self._pending_updates.append(FeatureUpdate(person_id, vector))


def _iou(box, last_box) -> float:
    """Intersection over union of a box object and an (x0, y0, x1, y1) tuple; 0 if either is missing."""
    if box is None or last_box is None:
        return 0.0
    x0, y0 = max(box.x_min, last_box[0]), max(box.y_min, last_box[1])
    x1, y1 = min(box.x_max, last_box[2]), min(box.y_max, last_box[3])
    inter = max(0, x1 - x0) * max(0, y1 - y0)
    union = ((box.x_max - box.x_min) * (box.y_max - box.y_min) +
             (last_box[2] - last_box[0]) * (last_box[3] - last_box[1]) - inter)
    return inter / union if union > 0 else 0.0


def leave_clock(now: float, last_processed: Optional[float], last_stamp: Optional[float],
                camera_timeout: float) -> Tuple[float, bool]:
    """The time to expire tracks against, and whether the camera counts as stopped.

    While images are processed (the last one less than camera_timeout ago, by the clock), time is the
    newest processed image stamp: a slow machine that processes one frame every 2 s must not report
    people as left between two frames that both show them. When images stop, the clock takes over so
    that people in view are still reported as left.

    Args:
        now: current time [s]; last_processed: clock time the newest image was processed [s] or None;
        last_stamp: that image's stamp [s] or None; camera_timeout: [s].
    """
    if last_processed is None or last_stamp is None:
        return now, False
    if now - last_processed <= camera_timeout:
        return last_stamp, False
    return now, True
