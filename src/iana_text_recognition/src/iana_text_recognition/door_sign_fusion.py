"""Fusing repeated sightings of door signs into one sign each, and turning signs into map labels (ROS-free)."""

import dataclasses
import difflib
import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

from . import graph_anchoring
from .lexicon import normalize_spaces

KIND_ROOM_NUMBER = 0  # iana_msgs/MapLabel values
KIND_NAME_LINE = 1
LABELS_PER_SIGN = 16  # label id = sign id * LABELS_PER_SIGN + index: stable while a sign keeps its texts


@dataclass(frozen=True)
class Sighting:
    """One reading of one sign, already placed in the map frame."""

    room_number: str               # '' when only name lines were read
    name_lines: Tuple[str, ...]
    x: float                       # m
    y: float
    z: float
    yaw: float                     # rad, out of the wall
    approach_x: float
    approach_y: float
    approach_yaw: float
    confidence: float              # 0..1
    stamp: float = 0.0             # s
    travel: float = 0.0            # m of odometry travel when it was seen (map_correction)
    view_distance: float = 0.0     # m, camera to sign along the floor (0: unknown, trusted)
    view_angle: float = 0.0        # rad between the sign's normal and the direction to the camera


@dataclass(frozen=True)
class FusionConfig:
    association_radius: float = 0.6  # m; sightings closer than this to a sign are that sign (doors are >= 0.9 m apart)
    min_sightings: int = 2           # a sign becomes a label after this many readings (one misreading is not a label)
    # Its room number needs this many readings of that very number: a sign seen twice, once as `5.2X`, must not be
    # labelled `5.2X` (until then it is a sign without room number, and its viewpoint is offered again).
    min_room_reads: int = 2
    min_line_support: float = 0.5    # a name line must be in this share of the sign's sightings
    # Name lines of a sighting from farther or more obliquely than this do not vote (its room number does): on
    # rendered imvs_office frames lines read exactly from <= 2 m and <= 20 deg, as words or garbage from 3 m or
    # 40 deg, and such votes outnumbered the good ones of a sign passed many times while exploring.
    max_line_distance: float = 2.5   # m, camera to sign along the floor
    max_line_view_angle_deg: float = 30.0
    # A sign's name lines are settled once this many sightings from within the view limits read lines and each
    # kept line was read identically this often. Until then its viewpoint is offered again (sign_viewpoints,
    # max_visits): one good view often reads a line partly ('Sekretariat' alone, a name as 'Bösch'), and a
    # sign passed at a slant keeps no good view at all (full-stack run 4: 5.2A 1/3, 5.2C 0/3 lines).
    settled_line_reads: int = 2
    # A line read identically this often (within the view limits) is kept even below min_line_support: a view
    # that reads fewer lines (detection lost a row) says nothing against the others. Full-stack run 6: 5.2H13 was
    # read whole twice, `Daniel Weiß` alone 3 times and as fragments twice; the share rule kept only that line.
    # 0 = the share rule alone.
    min_line_reads: int = 2
    # Of two kept lines this alike (difflib ratio) only the more often read is a line ('Kuche' / 'Küche').
    variant_similarity: float = 0.8


@dataclass
class FusedSign:
    id: int
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    sin_yaw: float = 0.0
    cos_yaw: float = 0.0
    approach_x: float = 0.0
    approach_y: float = 0.0
    weight: float = 0.0
    sightings: int = 0
    line_sightings: int = 0        # sightings that read any name line: the votes a line's support is counted in
    stamp: float = 0.0
    travel: float = 0.0            # m of odometry travel at the newest sighting: how much a map correction moves it
    room_votes: Dict[str, float] = field(default_factory=dict)
    room_counts: Dict[str, int] = field(default_factory=dict)  # readings of each room number
    min_room_reads: int = 1        # FusionConfig.min_room_reads of the map that holds it (not stored)
    line_votes: Dict[str, float] = field(default_factory=dict)
    line_counts: Dict[str, int] = field(default_factory=dict)
    line_order: Dict[str, float] = field(default_factory=dict)  # mean index on the sign: keeps the top-down order
    anchor: Optional[graph_anchoring.Anchor] = None  # SLAM node it follows; not stored (ids die with the map)

    @property
    def yaw(self) -> float:
        return math.atan2(self.sin_yaw, self.cos_yaw)

    @property
    def approach_yaw(self) -> float:
        return math.atan2(-self.sin_yaw, -self.cos_yaw)

    @property
    def confidence(self) -> float:
        return self.weight / self.sightings if self.sightings else 0.0

    @property
    def room_number(self) -> str:
        """The best-voted room number among those read at least min_room_reads times; '' if none is."""
        rooms = sorted(r for r in self.room_votes if self.room_counts.get(r, 0) >= self.min_room_reads)
        if not rooms:
            return ''
        return max(rooms, key=lambda r: self.room_votes[r])

    def name_lines(self, min_support: float, min_reads: int = 0, variant_similarity: float = 1.0) -> List[str]:
        """Lines read in at least `min_support` of the sightings that read lines at all, or at least `min_reads`
        times (0: no such rule).

        A sighting from afar or at a slant often reads only the big room number: it says nothing against the
        lines. A kept line that is part of a longer kept line ('Dr.' of 'Prof. Dr. Anna Müller', a row read
        before it was joined) is a fragment of it, not a line of its own. Of kept lines at least
        `variant_similarity` alike (< 1.0 to use) only the most often read stays: two readings of one line."""
        kept = [line for line, count in self.line_counts.items()
                if count >= min_support * self.line_sightings or (min_reads > 0 and count >= min_reads)]
        whole = [line for line in kept if not any(line != other and line in other for other in kept)]
        if variant_similarity < 1.0:
            rank = {line: (self.line_counts[line], self.line_votes.get(line, 0.0), line) for line in whole}
            whole = [line for line in whole
                     if not any(other != line and rank[other] > rank[line] and
                                difflib.SequenceMatcher(None, line, other).ratio() >= variant_similarity
                                for other in whole)]
        return sorted(whole, key=lambda line: (self.line_order[line], line))

    def lines_settled(self, min_support: float, reads: int, min_reads: int = 0,
                      variant_similarity: float = 1.0) -> bool:
        """The name lines will not change with more good views: `reads` sightings (within the view limits)
        read lines, and every kept line was read identically at least `reads` times."""
        lines = self.name_lines(min_support, min_reads, variant_similarity)
        return bool(lines) and self.line_sightings >= reads and all(self.line_counts[l] >= reads for l in lines)

    def absorb(self, other: 'FusedSign') -> None:
        """Takes another sign's sightings (the same sign, started twice): weighted pose, summed votes."""
        total = self.weight + other.weight
        if total <= 0.0:
            return
        for name in ('x', 'y', 'z', 'approach_x', 'approach_y'):
            setattr(self, name, (getattr(self, name) * self.weight + getattr(other, name) * other.weight) / total)
        self.sin_yaw += other.sin_yaw
        self.cos_yaw += other.cos_yaw
        self.weight = total
        self.sightings += other.sightings
        self.line_sightings += other.line_sightings
        self.stamp = max(self.stamp, other.stamp)
        self.travel = max(self.travel, other.travel)
        for room, vote in other.room_votes.items():
            self.room_votes[room] = self.room_votes.get(room, 0.0) + vote
            self.room_counts[room] = self.room_counts.get(room, 0) + other.room_counts.get(room, 0)
        for line, count in other.line_counts.items():
            mine = self.line_counts.get(line, 0)
            self.line_order[line] = (self.line_order.get(line, 0.0) * mine + other.line_order[line] * count) / \
                max(1, mine + count)
            self.line_counts[line] = mine + count
            self.line_votes[line] = self.line_votes.get(line, 0.0) + other.line_votes.get(line, 0.0)
        if self.anchor is None:
            self.anchor = other.anchor

    def add(self, s: Sighting) -> None:
        w = max(1e-3, s.confidence)
        total = self.weight + w
        self.x = (self.x * self.weight + s.x * w) / total
        self.y = (self.y * self.weight + s.y * w) / total
        self.z = (self.z * self.weight + s.z * w) / total
        self.approach_x = (self.approach_x * self.weight + s.approach_x * w) / total
        self.approach_y = (self.approach_y * self.weight + s.approach_y * w) / total
        self.sin_yaw += w * math.sin(s.yaw)
        self.cos_yaw += w * math.cos(s.yaw)
        self.weight = total
        self.sightings += 1
        self.line_sightings += 1 if s.name_lines else 0
        self.stamp = max(self.stamp, s.stamp)
        self.travel = max(self.travel, s.travel)
        if s.room_number:
            self.room_votes[s.room_number] = self.room_votes.get(s.room_number, 0.0) + w
            self.room_counts[s.room_number] = self.room_counts.get(s.room_number, 0) + 1
        for index, line in enumerate(s.name_lines):
            count = self.line_counts.get(line, 0)
            self.line_order[line] = (self.line_order.get(line, 0.0) * count + index) / (count + 1)
            self.line_counts[line] = count + 1
            self.line_votes[line] = self.line_votes.get(line, 0.0) + w


@dataclass(frozen=True)
class Label:
    id: int
    kind: int
    text: str
    x: float
    y: float
    z: float
    yaw: float
    approach_x: float
    approach_y: float
    approach_yaw: float


class DoorSignMap:
    """All door signs seen so far. Not thread-safe: the node owns it behind one lock."""

    def __init__(self, config: FusionConfig):
        self.config = config
        self.signs: List[FusedSign] = []
        self._next_id = 1
        self.graph: Optional[graph_anchoring.PoseGraphNodes] = None  # SLAM's latest nodes, if it publishes them

    def add(self, sighting: Sighting) -> FusedSign:
        """Adds a sighting to the nearest sign within the association radius, or starts a new sign."""
        best, best_distance = None, self.config.association_radius
        for sign in self.signs:
            distance = math.hypot(sign.x - sighting.x, sign.y - sighting.y)
            if distance <= best_distance:
                best, best_distance = sign, distance
        if best is None:
            best = FusedSign(id=self._next_id, min_room_reads=self.config.min_room_reads)
            self._next_id += 1
            self.signs.append(best)
        if sighting.name_lines and (sighting.view_distance > self.config.max_line_distance or
                                    abs(sighting.view_angle) > math.radians(self.config.max_line_view_angle_deg)):
            sighting = dataclasses.replace(sighting, name_lines=())
        best.add(sighting)
        node = self.graph.nearest_in_time(sighting.stamp) if self.graph is not None else None
        if node is not None:
            best.anchor = graph_anchoring.make_anchor(node, (best.x, best.y, best.yaw),
                                                      (best.approach_x, best.approach_y, 0.0))
        return self.merge_close([best])[0]

    def merge_close(self, signs: List[FusedSign]) -> List[FusedSign]:
        """Merges each of `signs` with any other sign now within the association radius and facing the same way:
        two signs started apart (SLAM had not yet closed the loop, or a sighting was placed off) and moved together
        by map corrections are one sign (full-stack run 7: two labels 5.2H13 5.5 cm apart). The older sign (lower
        id, whose labels the controller may already use) keeps its id. Returns `signs` with merged ones replaced
        by the sign they went into, without duplicates."""
        result = []
        for sign in signs:
            while sign in self.signs:
                other = next((o for o in self.signs if o is not sign and
                              math.hypot(o.x - sign.x, o.y - sign.y) <= self.config.association_radius and
                              math.cos(o.yaw - sign.yaw) > 0.0), None)
                if other is None:
                    break
                keep, gone = (sign, other) if sign.id < other.id else (other, sign)
                keep.absorb(gone)
                self.signs.remove(gone)
                self._reanchor(keep)
                sign = keep
            if sign not in result:
                result.append(sign)
        return result

    def _reanchor(self, sign: FusedSign) -> None:
        """The anchor holds the sign's pose relative to its node: after a merge moved the sign, store it anew."""
        node = self.graph.same_node(sign.anchor) if (self.graph is not None and sign.anchor is not None) else None
        sign.anchor = None if node is None else graph_anchoring.make_anchor(
            node, (sign.x, sign.y, sign.yaw), (sign.approach_x, sign.approach_y, 0.0))

    def update_graph(self, graph: graph_anchoring.PoseGraphNodes) -> List[FusedSign]:
        """Takes SLAM's newest nodes; every anchored sign follows its node. Returns the signs that moved."""
        self.graph = graph
        moved = []
        for sign in self.signs:
            if sign.anchor is None:
                continue
            node = graph.same_node(sign.anchor)
            if node is None:  # SLAM reset: the id is gone or means another scan now
                sign.anchor = None
                continue
            (x, y, yaw), (ax, ay, _) = graph_anchoring.follow(sign.anchor, node)
            if not (graph_anchoring.moved((x, y, yaw), (sign.x, sign.y, sign.yaw)) or
                    graph_anchoring.moved((ax, ay, 0.0), (sign.approach_x, sign.approach_y, 0.0))):
                continue
            sign.x, sign.y, sign.approach_x, sign.approach_y = x, y, ax, ay
            norm = math.hypot(sign.sin_yaw, sign.cos_yaw)
            sign.sin_yaw, sign.cos_yaw = norm * math.sin(yaw), norm * math.cos(yaw)
            moved.append(sign)
        return self.merge_close(moved)

    def correct(self, correction) -> List[FusedSign]:
        """Moves every sign by its share of a map correction (map_correction.Correction); returns the moved ones.

        Signs anchored to a graph node are left to update_graph: the node's move is the exact correction."""
        moved = []
        for sign in self.signs:
            if sign.anchor is not None or correction.share(sign.travel) <= 0.0:
                continue
            sign.x, sign.y, new_yaw = correction.apply(sign.x, sign.y, sign.yaw, sign.travel)
            sign.approach_x, sign.approach_y, _ = correction.apply(sign.approach_x, sign.approach_y, 0.0, sign.travel)
            norm = math.hypot(sign.sin_yaw, sign.cos_yaw)
            sign.sin_yaw, sign.cos_yaw = norm * math.sin(new_yaw), norm * math.cos(new_yaw)
            moved.append(sign)
        return self.merge_close(moved)

    def forget_travel(self) -> None:
        """Signs loaded from disk belong to a map already optimised: no later correction of this run moves them."""
        for sign in self.signs:
            sign.travel = -1.0
            sign.anchor = None

    def confirmed(self) -> List[FusedSign]:
        return [s for s in self.signs if s.sightings >= self.config.min_sightings]

    def lines_of(self, sign: FusedSign) -> List[str]:
        """The sign's name lines by this map's rules (FusionConfig)."""
        return sign.name_lines(self.config.min_line_support, self.config.min_line_reads,
                               self.config.variant_similarity)

    def is_complete(self, sign: FusedSign) -> bool:
        """Room number and some name line: enough to drop the other viewpoints of its door."""
        return bool(sign.room_number and self.lines_of(sign))

    def is_settled(self, sign: FusedSign) -> bool:
        """Confirmed, with a room number and settled name lines: its own viewpoint need not be visited again."""
        return (sign.sightings >= self.config.min_sightings and bool(sign.room_number) and
                sign.lines_settled(self.config.min_line_support, self.config.settled_line_reads,
                                   self.config.min_line_reads, self.config.variant_similarity))

    def labels(self) -> List[Label]:
        labels = []
        for sign in self.confirmed():
            texts = []
            if sign.room_number:
                texts.append((0, KIND_ROOM_NUMBER, sign.room_number))
            for index, line in enumerate(self.lines_of(sign), 1):
                texts.append((index, KIND_NAME_LINE, line))
            for index, kind, text in texts[:LABELS_PER_SIGN]:
                labels.append(Label(sign.id * LABELS_PER_SIGN + index, kind, text, sign.x, sign.y, sign.z, sign.yaw,
                                    sign.approach_x, sign.approach_y, sign.approach_yaw))
        return labels

    # -- persistence as plain data (the store writes it atomically) --------------------------------------
    def to_dict(self) -> dict:
        return {'version': 1, 'next_id': self._next_id, 'signs': [_sign_to_dict(s) for s in self.signs]}

    @classmethod
    def from_dict(cls, data: dict, config: FusionConfig) -> 'DoorSignMap':
        if not isinstance(data, dict) or data.get('version') != 1 or not isinstance(data.get('signs'), list):
            raise ValueError('not a version-1 door-sign file')
        result = cls(config)
        for entry in data['signs']:
            sign = _sign_from_dict(entry)
            sign.min_room_reads = config.min_room_reads
            result.signs.append(sign)
        ids = [s.id for s in result.signs]
        if len(set(ids)) != len(ids) or any(i <= 0 for i in ids):
            raise ValueError('duplicate or invalid sign ids')
        result._next_id = max([int(data.get('next_id', 1))] + [i + 1 for i in ids])
        return result


_FLOATS = ('x', 'y', 'z', 'sin_yaw', 'cos_yaw', 'approach_x', 'approach_y', 'weight', 'stamp', 'travel')
_OPTIONAL_FLOATS = {'travel': 0.0}  # files written before map corrections existed


def _sign_to_dict(sign: FusedSign) -> dict:
    data = {name: getattr(sign, name) for name in _FLOATS}
    data.update(id=sign.id, sightings=sign.sightings, line_sightings=sign.line_sightings, room_votes=sign.room_votes, room_counts=sign.room_counts, line_votes=sign.line_votes,
                line_counts=sign.line_counts, line_order=sign.line_order)
    return data


def _sign_from_dict(data: dict) -> FusedSign:
    sign = FusedSign(id=int(data['id']), sightings=int(data['sightings']))
    # Files written before line_sightings existed: every sighting counted (the rule they were made with).
    sign.line_sightings = int(data.get('line_sightings', sign.sightings))
    for name in _FLOATS:
        value = float(data[name]) if name in data else _OPTIONAL_FLOATS[name]  # KeyError: corrupt
        if not math.isfinite(value):
            raise ValueError('non-finite %s in sign %d' % (name, sign.id))
        setattr(sign, name, value)
    sign.room_votes = {str(k): float(v) for k, v in data['room_votes'].items()}
    # Files written before room_counts existed: a vote is a sum of confidences <= 1 each, so it took at least
    # ceil(vote) readings.
    sign.room_counts = {str(k): int(v) for k, v in data.get('room_counts', {}).items()} if 'room_counts' in data else \
        {room: max(1, math.ceil(vote - 1e-9)) for room, vote in sign.room_votes.items()}
    sign.line_votes = {str(k): float(v) for k, v in data['line_votes'].items()}
    sign.line_counts = {str(k): int(v) for k, v in data['line_counts'].items()}
    sign.line_order = {str(k): float(v) for k, v in data['line_order'].items()}
    if set(sign.line_counts) != set(sign.line_order):
        raise ValueError('inconsistent name lines in sign %d' % sign.id)
    return sign


def group_texts(texts: Sequence[Tuple[int, str, Tuple[int, int, int, int], float]]):
    """Splits one image's texts into signs: each room number with the name lines closest to it.

    texts: (kind, text, (x_min, y_min, x_max, y_max), confidence). Returns a list of
    (room_number, [name lines top-down], union box, mean confidence). Name lines without any room number
    in the image form one sign of their own.
    """
    rooms = [t for t in texts if t[0] == KIND_ROOM_NUMBER and t[1]]
    lines = [t for t in texts if t[0] == KIND_NAME_LINE and t[1]]
    groups = [[room] for room in rooms]
    orphans = []
    for line in lines:
        if not groups:
            orphans.append(line)
            continue
        lx, ly = _centre(line[2])
        nearest = min(groups, key=lambda g: math.hypot(_centre(g[0][2])[0] - lx, _centre(g[0][2])[1] - ly))
        nearest.append(line)
    if orphans:
        groups.append(orphans)
    result = []
    for group in groups:
        room = group[0][1] if group[0][0] == KIND_ROOM_NUMBER else ''
        names = [normalize_spaces(t[1]) for t in sorted(group, key=lambda t: t[2][1]) if t[0] == KIND_NAME_LINE]
        box = (min(t[2][0] for t in group), min(t[2][1] for t in group),
               max(t[2][2] for t in group), max(t[2][3] for t in group))
        confidence = sum(t[3] for t in group) / len(group)
        result.append((room, names, box, confidence))
    return result


def _centre(box):
    return (box[0] + box[2]) / 2.0, (box[1] + box[3]) / 2.0


def find_label(labels: Sequence[Label], query: str) -> Optional[Label]:
    """The label a GoToLabel text means: case- and whitespace-insensitive, umlauts folded as a fallback."""
    from .lexicon import fold
    wanted = ' '.join(query.split()).lower()
    for label in labels:
        if ' '.join(label.text.split()).lower() == wanted:
            return label
    folded = fold(query)
    for label in labels:
        if fold(label.text) == folded:
            return label
    return None
