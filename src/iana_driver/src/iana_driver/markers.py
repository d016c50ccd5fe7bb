"""Exploration state as visualization_msgs for the UI and rviz (ROS message building only, no rospy)."""
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray


def exploration_markers(frame, stamp, grid, frontiers, goal, blacklist_points):
    arr = MarkerArray()
    clear = Marker(action=Marker.DELETEALL)
    clear.header.frame_id, clear.header.stamp = frame, stamp
    arr.markers.append(clear)
    cells = Marker(type=Marker.CUBE_LIST, ns="frontiers", id=0, action=Marker.ADD)
    cells.scale.x = cells.scale.y = grid.resolution if grid else 0.05
    cells.scale.z = 0.02
    cells.color = ColorRGBA(0.1, 0.4, 1.0, 0.8)
    goals = Marker(type=Marker.SPHERE_LIST, ns="frontier_goals", id=0, action=Marker.ADD)
    goals.scale.x = goals.scale.y = goals.scale.z = 0.15
    goals.color = ColorRGBA(0.1, 0.8, 1.0, 0.9)
    for f in frontiers:
        for r, c in f.cells:
            x, y = grid.to_world(r, c)
            cells.points.append(Point(x, y, 0.0))
        goals.points.append(Point(f.goal[0], f.goal[1], 0.05))
    banned = Marker(type=Marker.SPHERE_LIST, ns="blacklist", id=0, action=Marker.ADD)
    banned.scale.x = banned.scale.y = banned.scale.z = 0.2
    banned.color = ColorRGBA(0.9, 0.1, 0.1, 0.9)
    for x, y in blacklist_points:
        banned.points.append(Point(x, y, 0.05))
    chosen = Marker(type=Marker.CYLINDER, ns="goal", id=0, action=Marker.ADD if goal else Marker.DELETE)
    chosen.scale.x = chosen.scale.y = 0.3
    chosen.scale.z = 0.3
    chosen.color = ColorRGBA(0.1, 0.9, 0.2, 0.9)
    chosen.pose.orientation.w = 1.0
    if goal:
        chosen.pose.position.x, chosen.pose.position.y, chosen.pose.position.z = goal[0], goal[1], 0.15
    for m in (cells, goals, banned, chosen):
        m.header.frame_id, m.header.stamp = frame, stamp
        if m.action == Marker.ADD and m.type != Marker.CYLINDER and not m.points:
            continue      # an empty list marker makes rviz complain
        arr.markers.append(m)
    return arr
