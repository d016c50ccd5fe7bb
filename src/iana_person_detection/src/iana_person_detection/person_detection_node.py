"""ROS wrapper of PersonDetectionPipeline: camera images in, faces and person events out.

The image callback processes the frame in rospy's receiving thread (queue 1: frames that arrive
meanwhile are dropped). A worker thread fed with the newest message was tried; at the machine's load
of 19-26 both variants received images 1.2-3.7 s old (benchmark_node_latency.py, docs/benchmarks.md), so
the simpler one was kept. One lock guards the pipeline: the image callback, the leave-check timer and
the gallery timer all touch the tracker. Stored people come from the person data node's get_all_persons service (polled, so people
added while the node runs are recognised), learnt vectors go to update_person_features.
"""

import threading

import numpy as np
import rospy
from iana_msgs.msg import (FaceBoundingBox, FaceBoundingBoxes, FaceVector, KnownPersonEntered,
                           KnownPersonLeft, UnknownPersonEntered, UnknownPersonLeft)
from iana_msgs.srv import GetAllPersons, UpdatePersonFeatures
from sensor_msgs.msg import Image, JointState
from std_msgs.msg import Header

from .face_band import FaceBand, FaceBandConfig, TiltHistory, detectable_distance, min_detected_face_px
from .face_detection import DetectorConfig, ModelError, check_strip_settings, create_detector
from .face_embedding import FaceEmbedder
from .face_matching import Gallery, KnownPerson
from .image_conversion import CameraImage, ImageError, rgb_to_fields
from .person_data_node import person_to_msg
from .person_tracker import TrackerConfig, leave_clock
from .pipeline import PersonDetectionPipeline, PipelineConfig


def read_config() -> PipelineConfig:
    """Reads the node's private parameters once (names as in config/person_detection.yaml)."""
    def p(name, default):
        return rospy.get_param("~" + name, default)
    d, t = DetectorConfig(), TrackerConfig()
    detector = DetectorConfig(
        detector=str(p("detector", d.detector)), scale_factor=float(p("scale_factor", d.scale_factor)),
        start_x=int(p("start_x", d.start_x)), end_x=int(p("end_x", d.end_x)),
        start_y=int(p("start_y", d.start_y)), end_y=int(p("end_y", d.end_y)),
        hog_upsample=int(p("hog_upsample", d.hog_upsample)),
        haar_cascade=str(p("haar_cascade", d.haar_cascade)),
        haar_min_neighbors=int(p("haar_min_neighbors", d.haar_min_neighbors)),
        haar_min_size=int(p("haar_min_size", d.haar_min_size)),
        hog_threads=int(p("detection_threads", d.hog_threads)),
        hog_strip_overlap=int(p("hog_strip_overlap", d.hog_strip_overlap)))
    detector, errors = check_strip_settings(detector)
    for error in errors:
        rospy.logerr(error)
    tracker = TrackerConfig(
        match_threshold=float(p("match_threshold", t.match_threshold)),
        min_track_frames=int(p("min_track_frames", t.min_track_frames)),
        early_known_frames=int(p("early_known_frames", t.early_known_frames)),
        early_known_distance=float(p("early_known_distance", t.early_known_distance)),
        early_unknown_frames=int(p("early_unknown_frames", t.early_unknown_frames)),
        early_unknown_distance=float(p("early_unknown_distance", t.early_unknown_distance)),
        same_track_distance=float(p("same_track_distance", t.same_track_distance)),
        overlap_track_distance=float(p("overlap_track_distance", t.overlap_track_distance)),
        min_track_overlap=float(p("min_track_overlap", t.min_track_overlap)),
        leave_timeout_sec=float(p("leave_timeout_sec", t.leave_timeout_sec)),
        min_confidence_update=float(p("min_confidence_update", t.min_confidence_update)),
        feature_update_interval_sec=float(p("feature_update_interval_sec", t.feature_update_interval_sec)),
        person_max_feature_vector_count=int(p("person_max_feature_vector_count",
                                               t.person_max_feature_vector_count)),
        reembed_interval_sec=float(p("reembed_interval_sec", t.reembed_interval_sec)),
        min_reuse_overlap=float(p("min_reuse_overlap", t.min_reuse_overlap)))
    c = PipelineConfig()
    return PipelineConfig(detector=detector, tracker=tracker,
                          ignore_images_older_than=float(p("ignore_images_older_than", c.ignore_images_older_than)),
                          min_face_size=int(p("min_face_size", c.min_face_size)),
                          full_detection_interval=int(p("full_detection_interval", c.full_detection_interval)),
                          track_search_margin=float(p("track_search_margin", c.track_search_margin)),
                          track_search_face_px=int(p("track_search_face_px", c.track_search_face_px)),
                          track_search_max_age=float(p("track_search_max_age", c.track_search_max_age)),
                          max_embeddings_per_frame=int(p("max_embeddings_per_frame", c.max_embeddings_per_frame)))


def read_band(detector: DetectorConfig) -> FaceBand:
    """The face band from the node's private parameters (see config/person_detection.yaml); its far end
    is where faces become smaller than the full detection (detector) finds."""
    d = FaceBandConfig()
    def p(name, default):
        return float(rospy.get_param("~" + name, default))
    hog_min_px = p("face_band_hog_min_px", 72.0)
    min_face_px = (min_detected_face_px(detector.detector, detector.scale_factor, detector.hog_upsample,
                                        detector.haar_min_size, hog_min_px) if hog_min_px > 0 else 0.0)
    return FaceBand(FaceBandConfig(
        camera_height=p("camera_height", d.camera_height), hfov=p("camera_hfov", d.hfov),
        vfov=p("camera_vfov", d.vfov), min_face_height=p("face_min_height", d.min_face_height),
        min_distance=p("face_min_distance", d.min_distance), max_distance=p("face_max_distance", d.max_distance),
        margin=p("face_band_margin", d.margin), face_width=p("face_width", d.face_width),
        min_face_px=min_face_px))


def vectors_to_msg(vectors):
    return [FaceVector(vector=[float(v) for v in row]) for row in np.reshape(vectors, (-1, 128))]


def image_msg(rgb, header) -> Image:
    encoding, height, width, step, data = rgb_to_fields(rgb)
    return Image(header=header, height=height, width=width, encoding=encoding, is_bigendian=0, step=step, data=data)


class PersonDetectionNode:
    def __init__(self):
        self.config = read_config()
        self.model_dir = rospy.get_param("~model_dir", "") or None
        self.lock = threading.Lock()
        self.gallery = Gallery()
        self.pipeline = None
        self.gallery_loaded = False
        self.camera_timeout = float(rospy.get_param("~camera_timeout_sec", 5.0))
        self.last_stamp = None        # stamp of the newest processed image
        self.last_processed = None    # ROS time when it was processed
        self.camera_silent = False
        self.band = read_band(self.config.detector) if rospy.get_param("~face_band", True) else None
        self.tilts = TiltHistory(str(rospy.get_param("~tilt_joint", "tilt_joint")),
                                 float(rospy.get_param("~tilt_window_sec", 0.3)),
                                 float(rospy.get_param("~joint_state_timeout_sec", 1.0)))
        self.band_active = None       # for logging changes of the band's state only
        if self.band is not None:
            rospy.loginfo("face band: faces >= %.0f px (%.2f m away at most) are searched by the full detection",
                          self.band.config.min_face_px, detectable_distance(self.band.config, 1280))
        self._load_models()
        self.faces_pub = rospy.Publisher("iana/faces_detected", FaceBoundingBoxes, queue_size=5)
        self.known_entered_pub = rospy.Publisher("iana/person_detection/known/entered", KnownPersonEntered, queue_size=10)
        self.unknown_entered_pub = rospy.Publisher("iana/person_detection/unknown/entered", UnknownPersonEntered, queue_size=10)
        self.known_left_pub = rospy.Publisher("iana/person_detection/known/left", KnownPersonLeft, queue_size=10)
        self.unknown_left_pub = rospy.Publisher("iana/person_detection/unknown/left", UnknownPersonLeft, queue_size=10)
        self.get_all = rospy.ServiceProxy("get_all_persons", GetAllPersons)
        self.update_features = rospy.ServiceProxy("update_person_features", UpdatePersonFeatures)
        # queue 1 + a large buffer: otherwise rospy keeps stale 1280x720 frames in its socket buffer.
        if self.band is not None:
            rospy.Subscriber("joint_states", JointState, self.handle_joint_states, queue_size=20)
        rospy.Subscriber("wide_camera/image_raw", Image, self.handle_image, queue_size=1, buff_size=2 ** 25)
        rospy.Timer(rospy.Duration(0.25), self.check_left)
        period = float(rospy.get_param("~gallery_refresh_period_sec", 5.0))
        rospy.Timer(rospy.Duration(1.0), self.refresh_gallery, oneshot=True)
        rospy.Timer(rospy.Duration(period), self.refresh_gallery)

    def _load_models(self):
        try:
            detector = create_detector(self.config.detector)
            embedder = FaceEmbedder(self.model_dir)
        except (ModelError, ValueError, RuntimeError) as error:
            rospy.logerr("person detection disabled: %s", error)
            return
        self.pipeline = PersonDetectionPipeline(self.config, self.gallery, detector, embedder,
                                                gallery_ready=self.gallery_loaded)
        rospy.loginfo("person detection ready (detector %s, scale %.2f, %d detection thread(s))",
                      self.config.detector.detector, self.config.detector.scale_factor,
                      self.config.detector.hog_threads if self.config.detector.detector == "hog" else 1)

    def handle_joint_states(self, msg: JointState):
        if len(msg.name) != len(msg.position):
            rospy.logwarn_throttle(10.0, "joint_states with %d names and %d positions ignored"
                                   % (len(msg.name), len(msg.position)))
            return
        stamp = msg.header.stamp.to_sec() or rospy.Time.now().to_sec()
        with self.lock:
            self.tilts.add(stamp, msg.name, msg.position)

    def _max_face_row(self, stamp: float, width: int, height: int):
        """Row bound of the face band for this image, None (whole ROI) without a recent tilt."""
        if self.band is None:
            return None
        with self.lock:
            tilt = self.tilts.tilt_for(stamp)
        active = tilt is not None
        if active != self.band_active:
            self.band_active = active
            if active:
                rospy.loginfo("face band on: full detection above row %d at tilt %.3f rad",
                              self.band.max_row(tilt, width, height), tilt)
            else:
                rospy.loginfo("no recent %s in joint_states: full detection searches the whole ROI",
                              self.tilts.joint)
        return self.band.max_row(tilt, width, height)

    def handle_image(self, msg: Image):
        if self.pipeline is None:
            rospy.logerr_throttle(10.0, "person detection has no models; image ignored (see the first error)")
            return
        try:
            # Read in place: only the band's grey pixels (and the RGB image in embedding frames) are converted.
            data = msg.data if isinstance(msg.data, (bytes, bytearray)) else bytes(msg.data)
            rgb = CameraImage(msg.encoding, msg.height, msg.width, msg.step, data)
        except (ImageError, ValueError) as error:
            rospy.logerr_throttle(5.0, "wide camera image rejected: %s" % error)
            return
        now = rospy.Time.now().to_sec()
        stamp = msg.header.stamp.to_sec() or now
        max_face_row = self._max_face_row(stamp, rgb.shape[1], rgb.shape[0])
        with self.lock:
            try:
                result = self.pipeline.process(rgb, stamp, now, max_face_row)
            except (RuntimeError, ValueError) as error:
                rospy.logerr_throttle(5.0, "person detection failed on an image: %s" % error)
                return
        if result.skipped:
            rospy.logwarn_throttle(10.0, "image skipped: %s" % result.skipped)
            return
        with self.lock:
            self.last_stamp = max(stamp, self.last_stamp or stamp)
            self.last_processed = rospy.Time.now().to_sec()
        self.faces_pub.publish(FaceBoundingBoxes(
            header=msg.header, image_width=msg.width, image_height=msg.height,
            faces=[FaceBoundingBox(x_min=b.x_min, y_min=b.y_min, x_max=b.x_max, y_max=b.y_max,
                                   confidence=b.score, person_id=tid)
                   for b, tid in zip(result.faces, result.track_ids)]))
        for event in result.relabelled:
            # Enrolled while in view: the stranger is gone, the named person enters (below).
            rospy.loginfo("unknown person left: track %d is now recognised", event.track_id)
            self.unknown_left_pub.publish(UnknownPersonLeft(header=msg.header, person_id=event.track_id))
        for event in result.entered:
            preview = image_msg(result.previews[event.track_id], msg.header)
            if event.person is not None:
                rospy.loginfo("known person entered: %s (id %d, distance %.3f)",
                              event.person.name, event.person.id, event.distance)
                self.known_entered_pub.publish(KnownPersonEntered(
                    header=msg.header, person=person_to_msg(event.person), preview_image=preview))
            else:
                rospy.loginfo("unknown person entered: track %d (nearest distance %.3f)",
                              event.track_id, event.distance)
                self.unknown_entered_pub.publish(UnknownPersonEntered(
                    header=msg.header, person_id=event.track_id, preview_image=preview,
                    face_vectors=vectors_to_msg(event.face_vectors)))

    def check_left(self, _event):
        now = rospy.Time.now().to_sec()
        if self.pipeline is None or now <= 0.0:
            return
        with self.lock:
            reference, silent = leave_clock(now, self.last_processed, self.last_stamp, self.camera_timeout)
            if silent and not self.camera_silent:
                rospy.logerr("no wide camera image processed for %.1f s; people in view will be reported as left",
                             now - self.last_processed)
            self.camera_silent = silent
            left = self.pipeline.expire(reference)
        for event in left:
            header = Header(stamp=rospy.Time.from_sec(event.last_seen))
            if event.person is not None:
                rospy.loginfo("known person left: %s (id %d)", event.person.name, event.person.id)
                self.known_left_pub.publish(KnownPersonLeft(header=header, person=person_to_msg(event.person)))
            else:
                rospy.loginfo("unknown person left: track %d", event.track_id)
                self.unknown_left_pub.publish(UnknownPersonLeft(header=header, person_id=event.track_id))

    def refresh_gallery(self, _event):
        """Writes learnt vectors, then reloads every stored person."""
        if self.pipeline is None:
            self._load_models()
            if self.pipeline is None:
                return
        with self.lock:
            updates = self.pipeline.tracker.take_feature_updates()
        try:
            for update in updates:
                response = self.update_features(person_id=update.person_id,
                                                face_vectors=vectors_to_msg(update.vectors))
                if not response.success:
                    rospy.logwarn("feature update of person %d refused: %s", update.person_id, response.message)
            persons = self.get_all().persons
        except (rospy.ServiceException, rospy.ROSException) as error:
            rospy.logwarn_throttle(30.0, "person data service unavailable (%s); faces are not decided yet" % error)
            return
        gallery = [KnownPerson(p.id, p.name, np.array([fv.vector for fv in p.face_vectors], dtype=np.float32)
                               .reshape(-1, 128)) for p in persons]
        with self.lock:
            self.gallery.replace_all(gallery)
            self.pipeline.tracker.gallery_ready = True
        if not self.gallery_loaded:
            rospy.loginfo("loaded %d known persons", len(gallery))
        self.gallery_loaded = True


def main():
    rospy.init_node("person_detection")
    PersonDetectionNode()
    rospy.spin()
