"""ROS message <-> core conversion (message classes only; no roscore)."""
import math

import pytest
from geometry_msgs.msg import PoseStamped, Transform
from iana_msgs.msg import MapLabel, MapLabels, Task, TaskList
from nav_msgs.msg import OccupancyGrid, Path
import genpy

from iana_user_io import msg_conversion as mc
from iana_user_io.grid import Pose2D


def grid_msg(width=4, height=3, resolution=0.5, frame="map"):
    msg = OccupancyGrid()
    msg.header.frame_id = frame
    msg.info.width, msg.info.height, msg.info.resolution = width, height, resolution
    msg.info.origin.position.x = -1.0
    msg.info.origin.orientation.z, msg.info.origin.orientation.w = math.sin(0.25), math.cos(0.25)
    msg.data = [0] * (width * height)
    return msg


def test_grid_conversion_keeps_geometry_and_frame():
    msg = grid_msg(frame="/map")
    msg.data[5] = 100
    grid = mc.grid_from_occupancy(msg, "fallback")
    assert (grid.width, grid.height, grid.resolution, grid.frame_id) == (4, 3, 0.5, "map")
    assert grid.origin.yaw == pytest.approx(0.5)
    assert grid.data[5] == 100
    assert mc.grid_from_occupancy(grid_msg(frame=""), "fallback").frame_id == "fallback"


@pytest.mark.parametrize("change,reason", [
    (lambda m: setattr(m.info, "width", 0), "empty"),
    (lambda m: setattr(m.info, "resolution", float("nan")), "resolution"),
    (lambda m: setattr(m, "data", [0] * 5), "cells"),
    (lambda m: setattr(m.info.origin.position, "x", float("inf")), "origin"),
])
def test_invalid_grids_are_named(change, reason):
    msg = grid_msg()
    assert mc.grid_is_valid(msg) is None
    change(msg)
    assert reason in mc.grid_is_valid(msg)


def make_path(n):
    path = Path()
    for i in range(n):
        pose = PoseStamped()
        pose.pose.position.x, pose.pose.position.y = i * 0.1, 0.0
        pose.pose.orientation.w = 1.0
        path.poses.append(pose)
    return path


def test_path_is_decimated_keeping_the_goal_and_transformed():
    points, goal = mc.path_points(make_path(1001), max_points=100)
    assert len(points) <= 101
    assert points[0] == [0.0, 0.0] and points[-1] == [100.0, 0.0]
    assert goal.x == pytest.approx(100.0)
    points, goal = mc.path_points(make_path(3), 100, to_map=Pose2D(1.0, 2.0, math.pi / 2))
    assert points[-1] == pytest.approx([1.0, 2.2])
    assert goal.yaw == pytest.approx(math.pi / 2)
    assert mc.path_points(Path(), 100) == ([], None)
    nan_path = make_path(2)
    nan_path.poses[1].pose.position.x = float("nan")
    assert len(mc.path_points(nan_path, 100)[0]) == 1


def test_tasks_and_labels():
    tasks = mc.tasks_from_list(TaskList(tasks=[
        Task(id=3, type="GoTo", description="d", state=Task.INTERRUPTED, created=genpy.Time(5)),
        Task(id=4, type="X", state=99)]))
    assert tasks[0] == {"id": 3, "type": "GoTo", "description": "d", "state": "interrupted",
                        "created": 5.0}
    assert tasks[1]["state"] == "unknown"
    good = MapLabel(id=1, kind=MapLabel.KIND_NAME_LINE, text="Prof. Muster")
    good.pose.position.x = 2.0
    bad = MapLabel(id=2, text="nowhere")
    bad.pose.position.x = float("nan")
    labels = mc.labels_from_msg(MapLabels(labels=[good, bad]))
    assert labels == [{"id": 1, "kind": "name_line", "text": "Prof. Muster", "x": 2.0, "y": 0.0}]


def test_goal_pose_and_transform():
    target = PoseStamped()
    mc.fill_pose_stamped(target, "map", 1.0, 2.0, math.pi / 2, genpy.Time(3))
    q = target.pose.orientation
    assert (target.header.frame_id, target.pose.position.x) == ("map", 1.0)
    assert (q.z, q.w) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))
    t = Transform()
    t.translation.x, t.rotation.z, t.rotation.w = 1.5, 1.0, 0.0
    assert mc.pose2d_from_transform(t).yaw == pytest.approx(math.pi)
