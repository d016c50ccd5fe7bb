"""ROS wrapper of the door-sign mapper: texts_in_image + camera model + TF + map -> door_signs, map_labels.

All state (grid, camera model, signs) has one owner, this node, behind one lock; the callbacks are short
(a ray march of a few hundred cells), so no worker thread is needed.
"""

import os
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import Pose
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import CameraInfo

from iana_msgs.msg import DoorSign, MapLabel, MapLabels, TextsInImage

from . import label_store
from .door_sign_fusion import DoorSignMap, FusionConfig, Sighting, group_texts
from .door_sign_geometry import (CameraModel, GeometryConfig, GridMap, place_sign, quaternion_to_matrix,
                                 yaw_to_quaternion)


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


class DoorSignMapperNode:
    def __init__(self):
        p = rospy.get_param('~', {})
        self.geometry = GeometryConfig(**{k: type(getattr(GeometryConfig(), k))(v) for k, v in p.get('geometry', {}).items()})
        self.fusion = FusionConfig(**{k: type(getattr(FusionConfig(), k))(v) for k, v in p.get('fusion', {}).items()})
        self.min_confidence = float(p.get('min_confidence', 0.5))
        self.tf_timeout = rospy.Duration(float(p.get('tf_timeout_sec', 0.3)))
        default_path = os.path.join(os.environ.get('ROS_HOME', os.path.expanduser('~/.ros')), 'iana_door_signs.json')
        self.path = os.path.expandvars(p.get('labels_path', '') or default_path)
        self.lock = threading.Lock()
        self.grid = None      # guarded by lock
        self.camera = None    # guarded by lock
        self.map_frame = p.get('map_frame', 'map')
        self.signs = self._load()
        self.buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.sign_publisher = rospy.Publisher('door_signs', DoorSign, queue_size=10)
        self.label_publisher = rospy.Publisher('map_labels', MapLabels, queue_size=1, latch=True)
        rospy.Subscriber('map', OccupancyGrid, self.on_map, queue_size=1)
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

    def on_camera_info(self, message):
        k = message.K
        if k[0] <= 0 or k[4] <= 0:
            rospy.logerr_throttle(10, 'door_sign_mapper: camera_info without focal length (K=%s)' % (list(k),))
            return
        with self.lock:
            self.camera = CameraModel(k[0], k[4], k[2], k[5], tuple(message.D))

    def on_texts(self, message):
        groups = group_texts([(t.kind, t.text, (t.x_min, t.y_min, t.x_max, t.y_max), t.confidence)
                              for t in message.texts if t.confidence >= self.min_confidence])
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
        except (tf2_ros.LookupException, tf2_ros.ExtrapolationException, tf2_ros.ConnectivityException,
                tf2_ros.InvalidArgumentException) as error:
            rospy.logwarn_throttle(10, 'door_sign_mapper: no transform %s -> %s at the image stamp: %s'
                                   % (map_frame, message.header.frame_id, error))
            return
        t, q = transform.transform.translation, transform.transform.rotation
        rotation = quaternion_to_matrix(q.x, q.y, q.z, q.w)
        position = np.array([t.x, t.y, t.z])
        changed = []
        for room, lines, box, confidence in groups:
            ray = rotation @ camera.ray((box[0] + box[2]) / 2.0, (box[1] + box[3]) / 2.0)
            placement = place_sign(grid, position, ray, self.geometry)
            if placement is None:
                rospy.logdebug('door_sign_mapper: %r: no wall along the ray', room or lines)
                continue
            sighting = Sighting(room, tuple(lines), placement.x, placement.y, placement.z, placement.yaw,
                                placement.approach_x, placement.approach_y, placement.approach_yaw, confidence,
                                message.header.stamp.to_sec())
            with self.lock:
                changed.append(self.signs.add(sighting))
        if changed:
            self.after_change(changed)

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
        message.name_lines = sign.name_lines(self.fusion.min_line_support)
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
    DoorSignMapperNode()
    rospy.spin()
