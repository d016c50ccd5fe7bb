"""Joining wrapped name lines (thesis section 3.13.3): lines on FHNW signs are left-aligned, and a wrapped
continuation sits closer under its line than the next entry does."""

from dataclasses import dataclass, replace
from typing import List

import numpy as np

from .text_detector import Box


@dataclass(frozen=True)
class Line:
    box: Box
    text: str
    confidence: float


def union(a: Box, b: Box) -> Box:
    return Box(min(a.x_min, b.x_min), min(a.y_min, b.y_min), max(a.x_max, b.x_max), max(a.y_max, b.y_max))


def join_wrapped_lines(lines: List[Line], max_squared_distance_px2: float) -> List[Line]:
    """Appends a line to the one above when its top-left corner is near that line's bottom-left corner.

    Each line keeps at most one successor and one predecessor (the nearest), as the thesis assumes.
    """
    candidates = []
    for i, upper in enumerate(lines):
        for j, lower in enumerate(lines):
            if i == j or lower.box.y_min < upper.box.y_min:
                continue
            dx = lower.box.x_min - upper.box.x_min
            dy = lower.box.y_min - upper.box.y_max
            distance = dx * dx + dy * dy
            if distance < max_squared_distance_px2:
                candidates.append((distance, i, j))
    successor, predecessor = {}, {}
    for _, i, j in sorted(candidates):
        if i in successor or j in predecessor:
            continue
        successor[i] = j
        predecessor[j] = i
    joined = []
    for head in range(len(lines)):
        if head in predecessor:
            continue
        line, k, weight = lines[head], head, len(lines[head].text)
        confidence_sum = line.confidence * weight
        while k in successor:
            k = successor[k]
            nxt = lines[k]
            confidence_sum += nxt.confidence * len(nxt.text)
            weight += len(nxt.text)
            line = replace(line, box=union(line.box, nxt.box), text=(line.text + ' ' + nxt.text).strip())
        joined.append(replace(line, confidence=confidence_sum / weight if weight else line.confidence))
    joined.sort(key=lambda l: (l.box.y_min, l.box.x_min))
    return joined


def merge_same_line_boxes(boxes: List[Box], max_gap_ratio: float) -> List[Box]:
    """Merges boxes that share a text line and are separated by less than max_gap_ratio * line height.

    The thesis' closing kernel fuses words only up to its width; a wider word gap (or a larger scale) would
    otherwise split one name line into several crops.
    """
    boxes = sorted(boxes, key=lambda b: b.x_min)
    merged = True
    while merged:
        merged = False
        out = []
        for box in boxes:
            for k, other in enumerate(out):
                overlap = min(box.y_max, other.y_max) - max(box.y_min, other.y_min)
                height = min(box.height, other.height)
                gap = max(box.x_min, other.x_min) - min(box.x_max, other.x_max)
                similar = max(box.height, other.height) <= 1.6 * height
                if height > 0 and overlap >= 0.6 * height and similar and gap <= max_gap_ratio * height:
                    out[k] = union(box, other)
                    merged = True
                    break
            else:
                out.append(box)
        boxes = out
    return sorted(boxes, key=lambda b: (b.y_min, b.x_min))


def split_stacked_lines(boxes: List[Box], binary: np.ndarray, max_height_ratio: float) -> List[Box]:
    """Splits boxes taller than max_height_ratio x the median box height at their emptiest pixel row.

    Tightly wrapped rows (descenders almost touching the next row's capitals) fuse under the thesis'
    vertical closing; the ink profile still shows the gap between them.
    """
    if len(boxes) < 2:
        return boxes
    typical = float(np.median([b.height for b in boxes]))
    out = []
    pending = list(boxes)
    while pending:
        box = pending.pop()
        if box.height <= max_height_ratio * typical:
            out.append(box)
            continue
        profile = np.count_nonzero(binary[box.y_min:box.y_max, box.x_min:box.x_max], axis=1)
        low, high = int(0.25 * box.height), int(0.75 * box.height)
        row = low + int(np.argmin(profile[low:high]))
        if profile[row] > 0.1 * profile.max():
            out.append(box)
            continue
        pending.append(Box(box.x_min, box.y_min, box.x_max, box.y_min + row))
        pending.append(Box(box.x_min, box.y_min + row + 1, box.x_max, box.y_max))
    return sorted(out, key=lambda b: (b.y_min, b.x_min))
