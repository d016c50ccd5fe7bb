"""ROS wrapper of the door-sign mapper: texts_in_image + camera model + TF + map -> door_signs, map_labels,
sign viewpoints for the controller's ReadSign task, and signs that follow SLAM's corrections: anchored to
its pose-graph nodes (slam/graph_nodes), or, for signs without a node, re-placed when map->odom jumps.

All state (grid, camera model, signs, visited viewpoints, correction tracker) has one owner, this node,
behind one lock; the callbacks are short (a ray march, a door search of tens of ms), so no worker thread.
"""

import os
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import Pose, PoseArray, PoseStamped
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import CameraInfo

from iana_msgs.msg import DoorSign, MapLabel, MapLabels, PoseGraphNodes, TextsInImage

from . import label_store
from .door_sign_fusion import DoorSignMap, FusionConfig, Sighting, group_texts
from .door_sign_geometry import (CameraModel, GeometryConfig, GridMap, cut_by_image_edge, edge_pixels, place_sign,
                                 quaternion_to_matrix, view_angle, yaw_to_quaternion)
from .graph_anchoring import GraphNode, PoseGraphNodes as GraphNodes
from .map_correction import CorrectionConfig, CorrectionTracker
from .mapper_config import checked_config
from .sign_viewpoints import ViewpointConfig, find_viewpoints, pending


def _pose(x, y, z, yaw):
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = x, y, z
    q = yaw_to_quaternion(yaw)
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = q
    return pose


def _grid_from_message(message):
    info = message.info
    if info.width == 0 or info.height == 0 or len(message.data) != info.width * info.height or info.resolution <= 0:
        raise ValueError('map %dx%d with %d cells, resolution %g' % (info.width, info.height, len(message.data),
                                                                    info.resolution))
    q = info.origin.orientation
    yaw = float(np.arctan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)))
    data = np.asarray(message.data, dtype=np.int8).reshape(info.height, info.width)
    return GridMap(data, info.resolution, info.origin.position.x, info.origin.position.y, yaw)


def _yaw(q):
    return float(np.arctan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)))


def _config(cls, values):
    return checked_config(cls, values, lambda text: rospy.logerr('door_sign_mapper: %s' % text))


_TF_ERRORS = (tf2_ros.LookupException, tf2_ros.ExtrapolationException, tf2_ros.ConnectivityException,
              tf2_ros.InvalidArgumentException)


class DoorSignMapperNode:
    def __init__(self):
        p = rospy.get_param('~', {})
        self.geometry = _config(GeometryConfig, p.get('geometry', {}))
        self.fusion = _config(FusionConfig, p.get('fusion', {}))
        self.viewpoint_config = _config(ViewpointConfig, p.get('viewpoints', {}))
        self.tracker = CorrectionTracker(_config(CorrectionConfig, p.get('correction', {})))
        self.odom_frame = p.get('odom_frame', 'odom')
        self.base_frame = p.get('base_frame', 'base_footprint')
        self.viewpoint_interval = float(p.get('viewpoint_interval_sec', 2.0))
        self.min_confidence = float(p.get('min_confidence', 0.5))
        self.edge_margin = float(p.get('image_edge_margin_px', 4.0))
        if not np.isfinite(self.edge_margin):
            rospy.logerr('door_sign_mapper: image_edge_margin_px must be finite; using 4')
            self.edge_margin = 4.0
        self.tf_timeout = rospy.Duration(float(p.get('tf_timeout_sec', 0.3)))
        default_path = os.path.join(os.environ.get('ROS_HOME', os.path.expanduser('~/.ros')), 'iana_door_signs.json')
        self.path = os.path.expandvars(p.get('labels_path', '') or default_path)
        self.lock = threading.Lock()
        self.grid = None      # guarded by lock
        self.camera = None    # guarded by lock
        self.map_frame = p.get('map_frame', 'map')
        self.signs = self._load()
        self.signs.forget_travel()
        self.doors = []         # guarded by lock: every door's viewpoints in the current map
        self.visited = []       # guarded by lock: (x, y, time [s]) of visited viewpoints, map frame
        self.published_viewpoints = None
        self.last_viewpoint_search = None
        self.buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.sign_publisher = rospy.Publisher('door_signs', DoorSign, queue_size=10)
        self.label_publisher = rospy.Publisher('map_labels', MapLabels, queue_size=1, latch=True)
        self.viewpoint_publisher = rospy.Publisher('iana/text_recognition/sign_viewpoints', PoseArray, queue_size=1,
                                                   latch=True)
        rospy.Subscriber('map', OccupancyGrid, self.on_map, queue_size=1)
        rospy.Subscriber('slam/graph_nodes', PoseGraphNodes, self.on_graph_nodes, queue_size=1)
        rospy.Subscriber('iana/text_recognition/sign_viewpoint_visited', PoseStamped, self.on_visited, queue_size=10)
        rate = float(p.get('correction_rate_hz', 5.0))
        if rate > 0:
            rospy.Timer(rospy.Duration(1.0 / rate), self.on_correction_timer)
        rospy.Subscriber('zoom_camera/camera_info', CameraInfo, self.on_camera_info, queue_size=1)
        rospy.Subscriber('texts_in_image', TextsInImage, self.on_texts, queue_size=5)
        self.publish_labels()
        rospy.loginfo('door_sign_mapper: %d stored signs from %s', len(self.signs.signs), self.path)

    def _load(self):
        try:
            stored = label_store.load(self.path, self.fusion)
        except (ValueError, OSError) as error:
            rospy.logerr('door_sign_mapper: %s; starting with no signs', error)
            stored = None
        return stored if stored is not None else DoorSignMap(self.fusion)

    def on_map(self, message):
        try:
            grid = _grid_from_message(message)
        except ValueError as error:
            rospy.logerr_throttle(10, 'door_sign_mapper: ignoring malformed map: %s' % error)
            return
        with self.lock:
            self.grid = grid
            if message.header.frame_id:
                self.map_frame = message.header.frame_id
        now = rospy.get_time()
        if self.last_viewpoint_search is None or now - self.last_viewpoint_search >= self.viewpoint_interval \
                or now < self.last_viewpoint_search:
            self.last_viewpoint_search = now
            doors = find_viewpoints(grid, self.viewpoint_config)
            with self.lock:
                self.doors = doors
            self.publish_viewpoints()

    def on_graph_nodes(self, message):
        try:
            if not (len(message.ids) == len(message.stamps) == len(message.poses)):
                raise ValueError('%d ids, %d stamps, %d poses' % (len(message.ids), len(message.stamps),
                                                                  len(message.poses)))
            with self.lock:
                map_frame = self.map_frame
            if message.header.frame_id and message.header.frame_id != map_frame:
                raise ValueError('nodes in frame %r, labels in %r' % (message.header.frame_id, map_frame))
            graph = GraphNodes([GraphNode(int(i), s.to_sec(), p.position.x, p.position.y, _yaw(p.orientation))
                                for i, s, p in zip(message.ids, message.stamps, message.poses)])
        except ValueError as error:
            rospy.logerr_throttle(10, 'door_sign_mapper: ignoring slam/graph_nodes: %s' % error)
            return
        with self.lock:
            first = self.signs.graph is None
            moved = self.signs.update_graph(graph)
        if first:
            rospy.loginfo('door_sign_mapper: SLAM publishes its graph (%d nodes): signs follow their nodes', len(graph))
        if moved:
            rospy.loginfo('door_sign_mapper: %d signs moved with their graph nodes', len(moved))
            self.after_change(moved)
            self.publish_viewpoints()

    def on_visited(self, message):
        p = message.pose.position
        if not all(np.isfinite(v) for v in (p.x, p.y, p.z)):
            rospy.logerr('door_sign_mapper: ignoring visited viewpoint with non-finite position')
            return
        with self.lock:
            map_frame = self.map_frame
        frame = message.header.frame_id or map_frame
        if frame != map_frame:
            try:
                t = self.buffer.lookup_transform(map_frame, frame, rospy.Time(0), self.tf_timeout)
            except _TF_ERRORS as error:
                rospy.logerr('door_sign_mapper: visited viewpoint in %r, no transform to %r: %s'
                             % (frame, map_frame, error))
                return
            q = t.transform.rotation
            r = quaternion_to_matrix(q.x, q.y, q.z, q.w)
            x, y, _ = r @ np.array([p.x, p.y, p.z]) + np.array([t.transform.translation.x, t.transform.translation.y,
                                                                 t.transform.translation.z])
        else:
            x, y = p.x, p.y
        with self.lock:
            self.visited.append((float(x), float(y), rospy.get_time()))
        self.publish_viewpoints()

    def publish_viewpoints(self):
        with self.lock:
            signs, unfinished = [], []
            for s in self.signs.signs:
                if s.sightings >= self.fusion.min_sightings:
                    signs.append((s.x, s.y, s.yaw, self.signs.is_complete(s)))
                if not self.signs.is_settled(s):
                    unfinished.append((s.x, s.y, s.yaw))
            todo = pending(self.doors, self.visited, signs, self.viewpoint_config, rospy.get_time(), unfinished)
            frame = self.map_frame
        key = [(round(v.x, 2), round(v.y, 2), round(v.yaw, 2)) for v in todo]
        if key == self.published_viewpoints:
            return
        self.published_viewpoints = key
        out = PoseArray()
        out.header.frame_id = frame
        out.header.stamp = rospy.Time.now()
        out.poses = [_pose(v.x, v.y, 0.0, v.yaw) for v in todo]
        self.viewpoint_publisher.publish(out)

    def on_correction_timer(self, _event):
        with self.lock:
            map_frame = self.map_frame
        try:
            odom_base = self.buffer.lookup_transform(self.odom_frame, self.base_frame, rospy.Time(0))
            map_odom = self.buffer.lookup_transform(map_frame, self.odom_frame, rospy.Time(0))
        except _TF_ERRORS as error:
            rospy.logdebug('door_sign_mapper: no %s -> %s -> %s yet: %s', map_frame, self.odom_frame, self.base_frame,
                           error)
            return
        try:
            with self.lock:
                t = odom_base.transform
                self.tracker.add_odometry((t.translation.x, t.translation.y, _yaw(t.rotation)))
                t = map_odom.transform
                correction = self.tracker.add_map_odom((t.translation.x, t.translation.y, _yaw(t.rotation)))
                moved = self.signs.correct(correction) if correction is not None else []
        except ValueError as error:
            rospy.logerr_throttle(10, 'door_sign_mapper: %s' % error)
            return
        if correction is not None:
            rospy.loginfo('door_sign_mapper: map->odom jumped by (%.3f m, %.3f m, %.2f deg): %d signs moved',
                          correction.tx, correction.ty, np.degrees(correction.theta), len(moved))
        if moved:
            self.after_change(moved)
            self.publish_viewpoints()

    def on_camera_info(self, message):
        k = message.K
        if k[0] <= 0 or k[4] <= 0:
            rospy.logerr_throttle(10, 'door_sign_mapper: camera_info without focal length (K=%s)' % (list(k),))
            return
        with self.lock:
            self.camera = CameraModel(k[0], k[4], k[2], k[5], tuple(message.D))

    def on_texts(self, message):
        texts = [(t.kind, t.text, (t.x_min, t.y_min, t.x_max, t.y_max), t.confidence)
                 for t in message.texts if t.confidence >= self.min_confidence]
        groups = group_texts(texts)
        if not groups:
            return
        with self.lock:
            grid, camera, map_frame = self.grid, self.camera, self.map_frame
        if grid is None or camera is None:
            rospy.logwarn_throttle(10, 'door_sign_mapper: waiting for map and zoom_camera/camera_info')
            return
        try:
            transform = self.buffer.lookup_transform(map_frame, message.header.frame_id, message.header.stamp,
                                                     self.tf_timeout)
        except _TF_ERRORS as error:
            rospy.logwarn_throttle(10, 'door_sign_mapper: no transform %s -> %s at the image stamp: %s'
                                   % (map_frame, message.header.frame_id, error))
            return
        t, q = transform.transform.translation, transform.transform.rotation
        rotation = quaternion_to_matrix(q.x, q.y, q.z, q.w)
        position = np.array([t.x, t.y, t.z])
        changed = []
        for room, lines, box, confidence in groups:
            if cut_by_image_edge(texts, room, box, message.image_width, self.edge_margin):
                rospy.logdebug('door_sign_mapper: %r at the image edge: the plate may be cut', room or lines)
                continue
            ray = rotation @ camera.ray((box[0] + box[2]) / 2.0, (box[1] + box[3]) / 2.0)
            edges = [rotation @ camera.ray(u, v) for u, v in edge_pixels(texts, room, box)]
            placement = place_sign(grid, position, ray, self.geometry, edges)
            if placement is None:
                rospy.logdebug('door_sign_mapper: %r: no wall along the ray, or the text is cut by an edge',
                               room or lines)
                continue
            with self.lock:
                sighting = Sighting(room, tuple(lines), placement.x, placement.y, placement.z, placement.yaw,
                                    placement.approach_x, placement.approach_y, placement.approach_yaw, confidence,
                                    message.header.stamp.to_sec(), self.tracker.travel, placement.distance,
                                    view_angle(placement, position[0], position[1]))
                changed.append(self.signs.add(sighting))
        if changed:
            self.after_change(changed)
            self.publish_viewpoints()

    def after_change(self, changed):
        with self.lock:
            confirmed = {s.id for s in self.signs.confirmed()}
            for sign in changed:
                if sign.id in confirmed:
                    self.sign_publisher.publish(self.sign_message(sign))
            try:
                label_store.save(self.signs, self.path)
            except OSError as error:
                rospy.logerr_throttle(30, 'door_sign_mapper: cannot save %s: %s' % (self.path, error))
        self.publish_labels()

    def sign_message(self, sign):
        message = DoorSign()
        message.header.frame_id = self.map_frame
        message.header.stamp = rospy.Time.from_sec(sign.stamp) if sign.stamp > 0 else rospy.Time.now()
        message.id = sign.id
        message.pose = _pose(sign.x, sign.y, sign.z, sign.yaw)
        message.room_number = sign.room_number
        message.name_lines = self.signs.lines_of(sign)
        message.sightings = sign.sightings
        message.confidence = float(min(1.0, sign.confidence))
        return message

    def publish_labels(self):
        with self.lock:
            labels = self.signs.labels()
            frame = self.map_frame
        out = MapLabels()
        out.header.frame_id = frame
        out.header.stamp = rospy.Time.now()
        for label in labels:
            item = MapLabel()
            item.id, item.kind, item.text = label.id, label.kind, label.text
            item.pose = _pose(label.x, label.y, label.z, label.yaw)
            item.approach_pose = _pose(label.approach_x, label.approach_y, 0.0, label.approach_yaw)
            out.labels.append(item)
        self.label_publisher.publish(out)


def main():
    rospy.init_node('door_sign_mapper')
    try:
        DoorSignMapperNode()
    except ValueError as error:
        rospy.logfatal('door_sign_mapper: %s' % error)
        raise SystemExit(1)
    rospy.spin()
