#!/usr/bin/env python3
"""rostest node: enrols a person through add_person, publishes real photos as camera frames and
checks the four person events (and that bad images do not stop the detector)."""

import os
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from iana_msgs.msg import (FaceBoundingBoxes, FaceVector, KnownPersonEntered, KnownPersonLeft,
                           UnknownPersonEntered, UnknownPersonLeft)
from iana_msgs.srv import AddPerson, GetAllPersons, UpdatePersonFeatures
from sensor_msgs.msg import Image

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
from photos import frame_with, lfw_images  # noqa: E402
from iana_person_detection.face_detection import DetectorConfig, create_detector, detect_faces  # noqa: E402
from iana_person_detection.face_embedding import FaceEmbedder  # noqa: E402


def to_msg(rgb, stamp):
    msg = Image(height=rgb.shape[0], width=rgb.shape[1], encoding="bgr8", step=rgb.shape[1] * 3,
                data=np.ascontiguousarray(rgb[:, :, ::-1]).tobytes())
    msg.header.stamp = stamp
    msg.header.frame_id = "wide_camera_optical_frame"
    return msg


class PersonEventsTest(unittest.TestCase):
    def setUp(self):
        self.received = {}
        self.cond = threading.Condition()
        for topic, kind in (("iana/person_detection/known/entered", KnownPersonEntered),
                            ("iana/person_detection/known/left", KnownPersonLeft),
                            ("iana/person_detection/unknown/entered", UnknownPersonEntered),
                            ("iana/person_detection/unknown/left", UnknownPersonLeft),
                            ("iana/faces_detected", FaceBoundingBoxes)):
            rospy.Subscriber(topic, kind, self.store, callback_args=topic)
        self.pub = rospy.Publisher("wide_camera/image_raw", Image, queue_size=1)

    def store(self, msg, topic):
        with self.cond:
            self.received.setdefault(topic, []).append(msg)
            self.cond.notify_all()

    def publish_until(self, frames, topic, timeout, predicate=lambda m: True):
        """Publishes frames in a loop (4 Hz) until a message on topic satisfies predicate."""
        deadline = time.time() + timeout
        k = 0
        while time.time() < deadline and not rospy.is_shutdown():
            with self.cond:
                hits = [m for m in self.received.get(topic, []) if predicate(m)]
            if hits:
                return hits[0]
            if frames:
                self.pub.publish(to_msg(frames[k % len(frames)], rospy.Time.now()))
                k += 1
            time.sleep(0.25)
        self.fail("no message on %s within %.0f s" % (topic, timeout))

    def test_known_and_unknown_people_enter_and_leave(self):
        kofi, nancy = lfw_images("Kofi_Annan"), lfw_images("Nancy_Pelosi")
        config = DetectorConfig(scale_factor=1.0, hog_upsample=1)
        hog, embedder = create_detector(config), FaceEmbedder()
        enrol = [embedder.embed(img, max(detect_faces(hog, img, config), key=lambda b: b.width))
                 for img in kofi[:5]]
        rospy.wait_for_service("add_person", timeout=60)
        add = rospy.ServiceProxy("add_person", AddPerson)
        bad = add(name="Kofi Annan", face_vectors=[])
        self.assertFalse(bad.success)
        stored = add(name="Kofi Annan", face_vectors=[FaceVector(vector=v.tolist()) for v in enrol])
        self.assertTrue(stored.success, stored.message)
        update = rospy.ServiceProxy("update_person_features", UpdatePersonFeatures)
        unknown_id = update(person_id=stored.person.id + 1000, face_vectors=[FaceVector(vector=enrol[0].tolist())])
        self.assertFalse(unknown_id.success)
        self.assertIn("unknown person_id", unknown_id.message)
        nan = update(person_id=stored.person.id, face_vectors=[FaceVector(vector=[float("nan")] * 128)])
        self.assertFalse(nan.success)
        [person] = rospy.ServiceProxy("get_all_persons", GetAllPersons)().persons
        self.assertEqual((person.name, len(person.face_vectors)), ("Kofi Annan", 5))   # nothing partial
        while self.pub.get_num_connections() == 0 and not rospy.is_shutdown():
            time.sleep(0.1)
        # Bad input first: the detector must log and keep going.
        self.pub.publish(Image(height=0, width=0, encoding="rgb8", step=0, data=b""))
        self.pub.publish(Image(height=2, width=2, encoding="32FC1", step=8, data=bytes(16)))
        time.sleep(3.0)   # > gallery_refresh_period_sec: the new person is loaded
        kofi_frames = [frame_with(img, 400, 100, seed=k) for k, img in enumerate(kofi[5:])]
        known = self.publish_until(kofi_frames, "iana/person_detection/known/entered", 90)
        self.assertEqual(known.person.name, "Kofi Annan")
        self.assertEqual(known.person.id, stored.person.id)
        self.assertGreater(known.preview_image.width, 0)
        self.assertEqual(known.header.frame_id, "wide_camera_optical_frame")
        faces = self.received["iana/faces_detected"][-1]
        self.assertEqual((faces.image_width, faces.image_height), (1280, 720))
        nancy_frames = [frame_with(img, 500, 150, seed=10 + k) for k, img in enumerate(nancy[:5])]
        unknown = self.publish_until(nancy_frames, "iana/person_detection/unknown/entered", 90)
        # A clear stranger is decided after early_unknown_frames (2 in the config), others after 5.
        self.assertGreaterEqual(len(unknown.face_vectors), 2)
        self.assertGreater(unknown.preview_image.height, 0)
        self.publish_until([], "iana/person_detection/known/left", 30,
                           lambda m: m.person.id == stored.person.id)
        empty = [frame_with(None, 0, 0, seed=99)]
        self.publish_until(empty, "iana/person_detection/unknown/left", 30,
                           lambda m: m.person_id == unknown.person_id)
        with self.cond:
            self.assertEqual(len(self.received["iana/person_detection/known/entered"]), 1)
        # Enrolled while in view (IANA asks a stranger's name): the open unknown track is re-decided
        # when the gallery changes, without the person having to leave and come back.
        chirac = lfw_images("Jacques_Chirac")
        chirac_frames = [frame_with(img, 450, 120, seed=20 + k) for k, img in enumerate(chirac[3:])]
        stranger = self.publish_until(chirac_frames, "iana/person_detection/unknown/entered", 90,
                                      lambda m: m.person_id != unknown.person_id)
        enrol = [embedder.embed(img, max(detect_faces(hog, img, config), key=lambda b: b.width))
                 for img in chirac[:3]]
        added = add(name="Jacques Chirac", face_vectors=[FaceVector(vector=v.tolist()) for v in enrol])
        self.assertTrue(added.success, added.message)
        named = self.publish_until(chirac_frames, "iana/person_detection/known/entered", 60,
                                   lambda m: m.person.id == added.person.id)
        self.assertEqual(named.person.name, "Jacques Chirac")
        # The stranger's track is reported gone (a known track would leave on known/left).
        self.publish_until([], "iana/person_detection/unknown/left", 5,
                           lambda m: m.person_id == stranger.person_id)


if __name__ == "__main__":
    rospy.init_node("person_events_checker")
    rostest.rosrun("iana_person_detection", "person_events", PersonEventsTest)
