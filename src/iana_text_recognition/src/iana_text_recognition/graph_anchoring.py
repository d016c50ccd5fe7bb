"""Door signs anchored to SLAM's pose-graph nodes (thesis 7.2), ROS-free.

A sign is seen from where the robot stood, and SLAM's node for that moment is the key scan taken there: its
pose in the map is what the optimiser corrects. So each sign keeps its pose relative to the node nearest in
time to its newest sighting, and when slam/graph_nodes brings that node at a new pose, the sign follows it
rigidly. The relative pose is taken again at every sighting, against the node's pose at that time, so it
always agrees with the map the sighting was placed in.

Node ids are only valid while SLAM's map lives: a reset starts again at 0. A node is recognised by its id
and its stamp together; when the stamp of an anchor's id changes, the anchor is dropped and the sign stays
where it is (until a new sighting anchors it again).
"""

import bisect
import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

from .map_correction import compose, inverse

Pose2 = Tuple[float, float, float]  # x [m], y [m], yaw [rad]

STAMP_TOLERANCE = 1e-6  # s: the same node comes back with the same stamp (float round-trip of ROS time)
MOVE_EPSILON = 1e-4     # m / rad: smaller changes of a node are not a move worth republishing


@dataclass(frozen=True)
class GraphNode:
    id: int
    stamp: float  # s, scan time
    x: float      # m, map frame
    y: float
    yaw: float    # rad


@dataclass(frozen=True)
class Anchor:
    node_id: int
    node_stamp: float
    sign: Pose2       # sign pose in the node's frame
    approach: Pose2   # approach pose (x, y; yaw unused) in the node's frame


class PoseGraphNodes:
    """One message of slam/graph_nodes: nodes by id, and by stamp for the nearest-in-time lookup."""

    def __init__(self, nodes: Sequence[GraphNode]):
        for n in nodes:
            if not all(math.isfinite(v) for v in (n.stamp, n.x, n.y, n.yaw)):
                raise ValueError('graph node %d has a non-finite stamp or pose' % n.id)
        self.by_id: Dict[int, GraphNode] = {n.id: n for n in nodes}
        if len(self.by_id) != len(nodes):
            raise ValueError('graph nodes with repeated ids')
        self._by_time: List[GraphNode] = sorted(nodes, key=lambda n: n.stamp)
        self._stamps = [n.stamp for n in self._by_time]

    def __len__(self) -> int:
        return len(self.by_id)

    def nearest_in_time(self, stamp: float) -> Optional[GraphNode]:
        if not self._by_time:
            return None
        i = bisect.bisect_left(self._stamps, stamp)
        candidates = self._by_time[max(0, i - 1):i + 1]
        return min(candidates, key=lambda n: abs(n.stamp - stamp))

    def same_node(self, anchor: Anchor) -> Optional[GraphNode]:
        node = self.by_id.get(anchor.node_id)
        if node is None or abs(node.stamp - anchor.node_stamp) > STAMP_TOLERANCE:
            return None
        return node


def make_anchor(node: GraphNode, sign: Pose2, approach: Pose2) -> Anchor:
    to_node = inverse((node.x, node.y, node.yaw))
    return Anchor(node.id, node.stamp, compose(to_node, sign), compose(to_node, approach))


def follow(anchor: Anchor, node: GraphNode) -> Tuple[Pose2, Pose2]:
    """The sign's and the approach pose's map poses with the node where it is now."""
    pose = (node.x, node.y, node.yaw)
    return compose(pose, anchor.sign), compose(pose, anchor.approach)


def moved(a: Pose2, b: Pose2) -> bool:
    return math.hypot(a[0] - b[0], a[1] - b[1]) > MOVE_EPSILON or \
        abs(math.atan2(math.sin(a[2] - b[2]), math.cos(a[2] - b[2]))) > MOVE_EPSILON
