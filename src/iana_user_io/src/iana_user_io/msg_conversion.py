"""The only translator between ROS messages and the UI core's plain types (imports no rospy)."""
import math
from typing import List, Optional, Tuple

import numpy as np

from iana_user_io.grid import Grid, Pose2D, compose, quaternion_from_yaw, yaw_from_quaternion
from iana_user_io.protocol import LABEL_KINDS, TASK_STATES


def pose2d_from_pose(pose) -> Pose2D:
    """geometry_msgs/Pose -> Pose2D (the planar part)."""
    q = pose.orientation
    return Pose2D(pose.position.x, pose.position.y, yaw_from_quaternion(q.x, q.y, q.z, q.w))


def pose2d_from_transform(transform) -> Pose2D:
    """geometry_msgs/Transform -> Pose2D."""
    q = transform.rotation
    return Pose2D(transform.translation.x, transform.translation.y,
                  yaw_from_quaternion(q.x, q.y, q.z, q.w))


def grid_from_occupancy(msg, default_frame: str) -> Grid:
    """nav_msgs/OccupancyGrid -> Grid; the frame comes from the header (default if empty)."""
    info = msg.info
    data = np.asarray(msg.data, dtype=np.int8)
    return Grid(width=int(info.width), height=int(info.height), resolution=float(info.resolution),
                origin=pose2d_from_pose(info.origin), data=data,
                frame_id=msg.header.frame_id.lstrip("/") or default_frame)


def grid_is_valid(msg) -> Optional[str]:
    """Why an OccupancyGrid cannot be shown, or None if it can."""
    info = msg.info
    if info.width == 0 or info.height == 0:
        return "empty map"
    if not (math.isfinite(info.resolution) and info.resolution > 0):
        return "resolution %r" % info.resolution
    if len(msg.data) != info.width * info.height:
        return "%d cells for %dx%d" % (len(msg.data), info.width, info.height)
    o = info.origin
    values = (o.position.x, o.position.y, o.orientation.x, o.orientation.y, o.orientation.z,
              o.orientation.w)
    if not all(math.isfinite(v) for v in values):
        return "non-finite origin"
    return None


def path_points(msg, max_points: int, to_map: Optional[Pose2D] = None
                ) -> Tuple[List[List[float]], Optional[Pose2D]]:
    """nav_msgs/Path -> ([[x, y], ...] with at most max_points, goal pose), optionally transformed.

    Args:
        to_map: pose of the path's frame in the map frame (None = already in the map frame).
    """
    poses = [pose2d_from_pose(stamped.pose) for stamped in msg.poses]
    poses = [p for p in poses if math.isfinite(p.x) and math.isfinite(p.y) and math.isfinite(p.yaw)]
    if to_map is not None:
        poses = [compose(to_map, p) for p in poses]
    if not poses:
        return [], None
    stride = max(1, math.ceil(len(poses) / max(2, max_points)))
    kept = poses[::stride]
    if kept[-1] is not poses[-1]:
        kept.append(poses[-1])
    return [[round(p.x, 3), round(p.y, 3)] for p in kept], poses[-1]


def tasks_from_list(msg) -> List[dict]:
    """iana_msgs/TaskList -> protocol task dicts."""
    tasks = []
    for task in msg.tasks:
        state = TASK_STATES[task.state] if task.state < len(TASK_STATES) else "unknown"
        tasks.append({"id": int(task.id), "type": task.type, "description": task.description,
                      "state": state, "created": task.created.to_sec()})
    return tasks


def labels_from_msg(msg) -> List[dict]:
    """iana_msgs/MapLabels -> protocol label dicts (position = where the sign is)."""
    labels = []
    for label in msg.labels:
        kind = LABEL_KINDS[label.kind] if label.kind < len(LABEL_KINDS) else "other"
        x, y = label.pose.position.x, label.pose.position.y
        if not (math.isfinite(x) and math.isfinite(y)):
            continue
        labels.append({"id": int(label.id), "kind": kind, "text": label.text, "x": x, "y": y})
    return labels


def fill_pose_stamped(target, frame_id: str, x: float, y: float, yaw: float, stamp) -> None:
    """Writes a planar goal [m, rad] into a geometry_msgs/PoseStamped."""
    target.header.frame_id = frame_id
    target.header.stamp = stamp
    target.pose.position.x, target.pose.position.y, target.pose.position.z = x, y, 0.0
    q = target.pose.orientation
    q.x, q.y, q.z, q.w = quaternion_from_yaw(yaw)
