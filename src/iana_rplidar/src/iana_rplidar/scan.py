"""Revolutions from nodes, and LaserScan arrays in rplidar_ros's conventions (src/node.cpp publish_scan():
ROS angle = pi - lidar angle, distance 0 -> +inf, intensities = quality; angle compensation bins the nodes
into fixed slots from -pi to +pi). ROS-free."""
import math
from dataclasses import dataclass


class RevolutionAssembler:
    """Collects nodes between start flags. A revolution is handed out only if it began with a start flag
    (the first, partial one after (re)start is dropped), has at least `min_nodes` nodes and its angles span
    at least `min_coverage` degrees: a revolution cut short by a stall, or split by a false start flag in
    corrupt bytes, is dropped, never published as a whole."""

    def __init__(self, min_nodes=100, min_coverage=330.0):
        self.min_nodes = min_nodes
        self.min_coverage = min_coverage
        self.current = []
        self.started = False
        self.dropped = 0

    def reset(self):
        self.current = []
        self.started = False

    @staticmethod
    def _coverage(nodes):
        """Degrees covered: 360 minus the largest gap between consecutive measured angles."""
        angles = sorted(n.angle % 360.0 for n in nodes)
        gaps = [b - a for a, b in zip(angles, angles[1:])] + [angles[0] + 360.0 - angles[-1]]
        return 360.0 - max(gaps)

    def add(self, node):
        done = None
        if node.start:
            if self.started:
                if len(self.current) >= self.min_nodes and self._coverage(self.current) >= self.min_coverage:
                    done = self.current
                else:
                    self.dropped += 1
            self.current = []
            self.started = True
        if self.started:
            self.current.append(node)
        return done


@dataclass
class ScanConfig:
    angle_compensate: bool = True
    inverted: bool = False
    range_min: float = 0.15      # m, rplidar_ros fixed value
    range_max: float = 12.0      # m, A1 Standard mode
    compensate_multiple: int = 1  # slots per degree


@dataclass
class ScanArrays:
    angle_min: float
    angle_max: float
    angle_increment: float
    ranges: list
    intensities: list


def _range(node):
    return float('inf') if node.distance <= 0.0 else node.distance / 1000.0


def to_scan(nodes, config):
    if config.angle_compensate:
        n = 360 * config.compensate_multiple
        ranges = [float('inf')] * n
        intens = [0.0] * n
        for node in nodes:
            j = int(round(node.angle * config.compensate_multiple)) % n
            r = _range(node)
            k = j if config.inverted else n - 1 - j
            if r < ranges[k]:     # two nodes in one slot: keep the nearer
                ranges[k] = r
                intens[k] = float(node.quality)
        return ScanArrays(-math.pi, math.pi, 2.0 * math.pi / (n - 1), ranges, intens)
    ordered = sorted(nodes, key=lambda nd: nd.angle)
    if not config.inverted:
        ordered.reverse()
    ranges = [_range(nd) for nd in ordered]
    intens = [float(nd.quality) for nd in ordered]
    a0 = math.pi - math.radians(ordered[0].angle) if not config.inverted else math.radians(ordered[0].angle) - math.pi
    a1 = math.pi - math.radians(ordered[-1].angle) if not config.inverted else math.radians(ordered[-1].angle) - math.pi
    inc = (a1 - a0) / (len(ordered) - 1) if len(ordered) > 1 else 0.0
    return ScanArrays(a0, a1, inc, ranges, intens)
