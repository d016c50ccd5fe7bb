"""Matching face embeddings against the people IANA knows, and the feature-update rule.

Distances are Euclidean between 128-d dlib embeddings. A person is represented by the mean of their
stored vectors. A track (the same face over several frames) is compared by the mean of its frames'
distances to that person mean; at 0.5 that named 100 % of known tracks correctly and 0 % of strangers
in the open-set benchmark (docs/benchmarks.md), where the distance of the
track's mean embedding named 10.7 % of strangers.

Confidence is defined as in the thesis' code, confidence = 1 - distance / 2 (clipped to 0..1): the
known threshold 0.5 is confidence 0.75, which was also the thesis' "known" level.
"""

from dataclasses import dataclass
from typing import Dict, Iterable, List, Optional, Tuple

import numpy as np

EMBEDDING_SIZE = 128


def confidence_from_distance(distance: float) -> float:
    """1 - distance / 2, clipped to 0..1 (distance 0 -> 1, distance >= 2 -> 0)."""
    return float(min(1.0, max(0.0, 1.0 - distance / 2.0)))


def append_capped(vectors: np.ndarray, new_vectors: np.ndarray, max_count: int) -> np.ndarray:
    """Appends new_vectors and keeps the newest max_count rows (the oldest are forgotten)."""
    stacked = np.vstack([np.reshape(vectors, (-1, EMBEDDING_SIZE)),
                         np.reshape(new_vectors, (-1, EMBEDDING_SIZE))]).astype(np.float32)
    return stacked[-max_count:] if max_count > 0 else stacked[:0]


@dataclass
class KnownPerson:
    """A person of the gallery: database id, name and vectors (n, 128), oldest first."""

    id: int
    name: str
    vectors: np.ndarray

    @property
    def mean(self) -> np.ndarray:
        return np.mean(self.vectors, axis=0)


@dataclass
class Match:
    """Nearest known person of an embedding; person is None when the gallery is empty."""

    person: Optional[KnownPerson]
    distance: float
    second_distance: float

    @property
    def confidence(self) -> float:
        return confidence_from_distance(self.distance)


class Gallery:
    """The known people, matched by the distance to each person's mean vector."""

    def __init__(self, persons: Iterable[KnownPerson] = ()):
        self._persons: Dict[int, KnownPerson] = {}
        self._ids = np.zeros(0, dtype=np.int64)
        self._means = np.zeros((0, EMBEDDING_SIZE), dtype=np.float32)
        # Counts the replace_all calls that brought somebody new or other vectors: tracks decided
        # "unknown" against an older version are re-decided (a person enrolled while in view).
        self.version = 0
        self.replace_all(persons)

    def replace_all(self, persons: Iterable[KnownPerson]) -> None:
        """Replaces the gallery (persons without vectors are kept but never matched)."""
        persons = {p.id: p for p in persons}
        changed = (persons.keys() != self._persons.keys() or any(
            p.name != self._persons[i].name or not np.array_equal(p.vectors, self._persons[i].vectors)
            for i, p in persons.items()))
        self._persons = persons
        self._rebuild()
        if changed:
            self.version += 1

    def put(self, person: KnownPerson) -> None:
        """Adds or replaces one person."""
        self._persons[person.id] = person
        self._rebuild()

    def _rebuild(self) -> None:
        usable = [p for p in self._persons.values() if len(p.vectors)]
        self._ids = np.array([p.id for p in usable], dtype=np.int64)
        self._means = (np.vstack([p.mean for p in usable]).astype(np.float32)
                       if usable else np.zeros((0, EMBEDDING_SIZE), dtype=np.float32))

    def get(self, person_id: int) -> Optional[KnownPerson]:
        return self._persons.get(person_id)

    def __len__(self) -> int:
        return len(self._persons)

    def persons(self) -> List[KnownPerson]:
        return list(self._persons.values())

    def match(self, embedding: np.ndarray) -> Match:
        """The nearest person mean to embedding, with the runner-up distance (inf if none)."""
        if not len(self._ids):
            return Match(None, float("inf"), float("inf"))
        distances = np.linalg.norm(self._means - np.asarray(embedding, dtype=np.float32), axis=1)
        order = np.argsort(distances)
        second = float(distances[order[1]]) if len(order) > 1 else float("inf")
        return Match(self._persons[int(self._ids[order[0]])], float(distances[order[0]]), second)

    def match_track(self, embeddings: np.ndarray) -> Match:
        """The person with the smallest mean distance from the (n, 128) frame embeddings to its mean.

        Averaging distances, not embeddings: the mean of several frames of a stranger drifts towards
        the centre of face space and so towards every stored mean, the mean distance does not
        (benchmark: 10.7 % vs 0.1 % of strangers named at 0.5).
        """
        if not len(self._ids):
            return Match(None, float("inf"), float("inf"))
        frames = np.reshape(np.asarray(embeddings, dtype=np.float32), (-1, EMBEDDING_SIZE))
        distances = np.linalg.norm(frames[:, None, :] - self._means[None, :, :], axis=2).mean(axis=0)
        order = np.argsort(distances)
        second = float(distances[order[1]]) if len(order) > 1 else float("inf")
        return Match(self._persons[int(self._ids[order[0]])], float(distances[order[0]]), second)

    def distance_to(self, person_id: int, embedding: np.ndarray) -> float:
        """Distance from embedding to one person's mean (inf if unknown or without vectors)."""
        person = self._persons.get(person_id)
        if person is None or not len(person.vectors):
            return float("inf")
        return float(np.linalg.norm(person.mean - np.asarray(embedding, dtype=np.float32)))


def identify(gallery: Gallery, track_embeddings: np.ndarray, threshold: float) -> Tuple[Optional[KnownPerson], float]:
    """The known person whose mean frame distance from the track's (n, 128) embeddings is at most
    threshold, else None; with that distance."""
    match = gallery.match_track(track_embeddings)
    if match.person is not None and match.distance <= threshold:
        return match.person, match.distance
    return None, match.distance


@dataclass(frozen=True)
class DecisionRule:
    """When a track of n frames is decided (thesis: known / unknown), see decide_track.

    Every frame costs an embedding (~125 ms CPU): a face needs ~90 ms (full detection) + n x 125 ms
    plus ~70 ms of image transport before the event arrives, so the 0.5 s greeting target allows
    n = 2. The open-set benchmark (docs/benchmarks.md) measured that no stranger's 2-frame mean came
    within 0.525 of a person mean and that only 0.1 % of known tracks' exceeded 0.5: deciding every
    track at 2 frames (0.5) named 99.9 % of 3 600 known tracks and no stranger. The early branches
    only act when min_frames is raised above them.
    """

    threshold: float = 0.5               # mean frame distance for "known" once min_frames are seen
    min_frames: int = 2                  # frames after which the track is always decided
    early_known_frames: int = 2          # 0 disables; known this early if the mean distance is ...
    early_known_distance: float = 0.45   # ... at most this
    early_unknown_frames: int = 2        # 0 disables; unknown this early if the mean distance is ...
    early_unknown_distance: float = 0.55  # ... at least this


def decide_track(gallery: Gallery, track_embeddings: np.ndarray,
                 rule: DecisionRule) -> Tuple[Optional[str], Optional[KnownPerson], float]:
    """Decision for a track's (n, 128) frame embeddings: ("known", person, d), ("unknown", None, d),
    or (None, None, d) while undecided; d is the mean frame distance to the nearest person mean."""
    frames = np.reshape(np.asarray(track_embeddings, dtype=np.float32), (-1, EMBEDDING_SIZE))
    n = len(frames)
    match = gallery.match_track(frames)
    if n >= rule.min_frames:
        if match.person is not None and match.distance <= rule.threshold:
            return "known", match.person, match.distance
        return "unknown", None, match.distance
    if (0 < rule.early_known_frames <= n and match.person is not None
            and match.distance <= min(rule.early_known_distance, rule.threshold)):
        return "known", match.person, match.distance
    if 0 < rule.early_unknown_frames <= n and match.distance >= max(rule.early_unknown_distance, rule.threshold):
        return "unknown", None, match.distance
    return None, None, match.distance


def accepts_update(gallery: Gallery, person_id: int, embedding: np.ndarray, min_confidence: float) -> bool:
    """Feature-update rule (thesis §3.9.2.3): a frame's embedding may join a recognised person's
    vectors only if its confidence to that person's mean reaches min_confidence and that person is
    also its nearest one (so an update can never pull a person towards somebody else)."""
    match = gallery.match(embedding)
    if match.person is None or match.person.id != person_id:
        return False
    return match.confidence >= min_confidence
