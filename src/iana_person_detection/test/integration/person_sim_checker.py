#!/usr/bin/env python3
"""rostest node for person_sim.test: enrols Kofi Annan, tilts the simulated head up to face height and
waits for KnownPersonEntered (right name), KnownPersonLeft, UnknownPersonEntered, UnknownPersonLeft."""

import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from iana_msgs.msg import (FaceVector, KnownPersonEntered, KnownPersonLeft, PanTilt, UnknownPersonEntered,
                           UnknownPersonLeft)
from iana_msgs.srv import AddPerson

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from photos import lfw_images  # noqa: E402
from iana_person_detection.face_detection import DetectorConfig, create_detector, detect_faces  # noqa: E402
from iana_person_detection.face_embedding import FaceEmbedder  # noqa: E402

TOPICS = {"known/entered": KnownPersonEntered, "known/left": KnownPersonLeft,
          "unknown/entered": UnknownPersonEntered, "unknown/left": UnknownPersonLeft}


class PersonSimTest(unittest.TestCase):
    def setUp(self):
        self.events = []   # (name, msg) in arrival order
        self.cond = threading.Condition()
        for name, kind in TOPICS.items():
            rospy.Subscriber("iana/person_detection/" + name, kind, self.store, callback_args=name)
        # Latched: the simulator may subscribe after this node starts.
        self.head = rospy.Publisher("iana/camera/set_pan_tilt", PanTilt, queue_size=1, latch=True)

    def store(self, msg, name):
        with self.cond:
            self.events.append((name, msg))
            self.cond.notify_all()

    def wait_for(self, name, timeout):
        deadline = time.time() + timeout
        with self.cond:
            while time.time() < deadline:
                for event, msg in self.events:
                    if event == name:
                        return msg
                self.cond.wait(1.0)
        self.fail("no %s event within %.0f s; got %s" % (name, timeout, [e for e, _ in self.events]))

    def test_people_walking_in_and_out_of_view(self):
        # A level camera at robot height sees standing people's faces at the top edge: look up 0.2 rad.
        self.head.publish(PanTilt(pan=0.0, tilt=-0.2))
        config = DetectorConfig(scale_factor=1.0, hog_upsample=1)
        hog, embedder = create_detector(config), FaceEmbedder()
        enrol = [embedder.embed(img, max(detect_faces(hog, img, config), key=lambda b: b.width))
                 for img in lfw_images("Kofi_Annan")[:5]]
        rospy.wait_for_service("add_person", timeout=60)
        stored = rospy.ServiceProxy("add_person", AddPerson)(
            name="Kofi Annan", face_vectors=[FaceVector(vector=v.tolist()) for v in enrol])
        self.assertTrue(stored.success, stored.message)
        known = self.wait_for("known/entered", 120)
        self.assertEqual(known.person.name, "Kofi Annan")
        self.assertEqual(known.header.frame_id, "wide_camera_optical_frame")
        left = self.wait_for("known/left", 90)
        self.assertEqual(left.person.id, stored.person.id)
        unknown = self.wait_for("unknown/entered", 120)
        self.assertGreater(unknown.preview_image.width, 0)
        gone = self.wait_for("unknown/left", 90)
        self.assertEqual(gone.person_id, unknown.person_id)
        with self.cond:
            greeted = [m.person.name for e, m in self.events if e == "known/entered"]
        # A missed detection for longer than the leave timeout may split Kofi's visit in two (each
        # correctly named); the stranger must never be greeted as Kofi.
        self.assertEqual(set(greeted), {"Kofi Annan"})


if __name__ == "__main__":
    rospy.init_node("person_sim_checker")
    rostest.rosrun("iana_person_detection", "person_sim", PersonSimTest)
