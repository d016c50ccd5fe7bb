#!/usr/bin/env python3
"""Benchmark: latency of the running person_detection node, camera image stamp -> entered event received.

Needs the two nodes running with the shipped configuration and an empty database, e.g.

  export ROS_MASTER_URI=http://localhost:12311 ROS_HOSTNAME=localhost
  roslaunch iana_person_detection person_detection.launch database_path:=/tmp/bench_persons.db &
  python3 scripts/benchmark_node_latency.py --cache /tmp/lfw.npz --trials 15

It enrols the same 18 LFW people as benchmark_latency.py (5 cached embeddings each, through add_person)
and plays a 10 Hz camera on wide_camera/image_raw (bgr8 1280x720, header stamp = publication time):
per trial an empty view for 0.2-0.4 s, then one photo (an enrolled person's unseen photo, or one of the
9 strangers) drifting in the upper band, face ~105 px, until the entered event arrives; a known person
then stays 2 s more (the tracked phase), and the view is empty until the "left" event. Printed per trial:
the latency (event receipt - stamp of the first frame showing the face), where it went (stamp of the
first processed frame with the face, of the deciding frame, frames the node processed in between, the
deciding frame's processing + transport) and the node's CPU time (from /proc, 10 ms ticks).
"""

import argparse
import os
import sys
import threading
import time

import numpy as np
import rosgraph
import rospy
from iana_msgs.msg import (FaceBoundingBoxes, FaceVector, KnownPersonEntered, KnownPersonLeft,
                           UnknownPersonEntered, UnknownPersonLeft)
from iana_msgs.srv import AddPerson
from sensor_msgs.msg import Image, JointState
from std_msgs.msg import Header

try:
    from xmlrpc.client import ServerProxy
except ImportError:  # pragma: no cover
    from xmlrpclib import ServerProxy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_latency import PERIOD, load, scene, split_gallery  # noqa: E402

TICK = os.sysconf("SC_CLK_TCK")


def node_cpu(pid):
    """User + system CPU seconds of a process."""
    fields = open("/proc/%d/stat" % pid).read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / float(TICK)


def node_pid(name):
    api = rosgraph.Master(rospy.get_name()).lookupNode(name)
    code, _, pid = ServerProxy(api).getPid(rospy.get_name())
    if code != 1:
        raise RuntimeError("cannot get the pid of %s" % name)
    return int(pid)


def to_msg(rgb):
    msg = Image(height=rgb.shape[0], width=rgb.shape[1], encoding="bgr8", step=rgb.shape[1] * 3,
                data=np.ascontiguousarray(rgb[:, :, ::-1]).tobytes())
    msg.header.frame_id = "wide_camera_optical_frame"
    return msg


class Camera(threading.Thread):
    """Publishes the current frame list at 10 Hz; the last frame repeats when the list runs out."""

    def __init__(self, pub, empty):
        super().__init__(daemon=True)
        self.pub, self.lock = pub, threading.Lock()
        self.frames, self.index, self.face_from, self.first_face_stamp = [empty], 0, None, None
        self.published = 0

    def play(self, frames, face_from=None):
        with self.lock:
            self.frames, self.index, self.face_from, self.first_face_stamp = frames, 0, face_from, None

    def run(self):
        start = time.time()
        k = 0
        while not rospy.is_shutdown():
            k += 1
            delay = start + k * PERIOD - time.time()
            if delay > 0:
                time.sleep(delay)
            with self.lock:
                msg = self.frames[min(self.index, len(self.frames) - 1)]
                showing_face = self.face_from is not None and self.index >= self.face_from
                self.index += 1
                msg.header.stamp = rospy.Time.now()
                if showing_face and self.first_face_stamp is None:
                    self.first_face_stamp = msg.header.stamp.to_sec()
                self.pub.publish(msg)
                self.published += 1


class Events:
    def __init__(self):
        self.cond = threading.Condition()
        self.log = []     # (receipt time, topic, msg)
        self.faces = []   # (receipt time, stamp, number of faces)
        for topic, kind in (("iana/person_detection/known/entered", KnownPersonEntered),
                            ("iana/person_detection/known/left", KnownPersonLeft),
                            ("iana/person_detection/unknown/entered", UnknownPersonEntered),
                            ("iana/person_detection/unknown/left", UnknownPersonLeft)):
            rospy.Subscriber(topic, kind, self.store, callback_args=topic)
        rospy.Subscriber("iana/faces_detected", FaceBoundingBoxes, self.store_faces)

    def store(self, msg, topic):
        now = rospy.Time.now().to_sec()
        with self.cond:
            self.log.append((now, topic, msg))
            self.cond.notify_all()

    def store_faces(self, msg):
        now = rospy.Time.now().to_sec()
        with self.cond:
            self.faces.append((now, msg.header.stamp.to_sec(), len(msg.faces)))

    def wait(self, start, topics, timeout):
        """The first event on one of topics received after start, or None."""
        deadline = time.time() + timeout
        with self.cond:
            while time.time() < deadline and not rospy.is_shutdown():
                for entry in self.log:
                    if entry[0] >= start and entry[1] in topics:
                        return entry
                self.cond.wait(0.05)
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lfw", default="/work/shared/datasets/faces/lfw")
    parser.add_argument("--cache", required=True, help="embeddings written by lfw_embeddings.py")
    parser.add_argument("--trials", type=int, default=15, help="known and as many unknown trials")
    parser.add_argument("--seed", type=int, default=5)
    parser.add_argument("--node", default="/person_detection")
    parser.add_argument("--hold", type=float, default=2.0, help="s a known face stays after its event")
    parser.add_argument("--tilt", type=float, default=None,
                        help="rad; publish joint_states with this tilt_joint at 20 Hz (the node's face band; "
                             "-0.15 keeps every face of these scenes, photos at y 60-450)")
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("benchmark_node_latency")
    by_person, known, unknown, rng = split_gallery(args.lfw, args.seed)
    cache = np.load(args.cache)
    index = {p: i for i, p in enumerate(cache["paths"])}
    rospy.wait_for_service("add_person", timeout=60)
    add = rospy.ServiceProxy("add_person", AddPerson)
    probes = {}
    for person in known:
        usable = [rel for rel in by_person[person] if cache["found_hog"][index[rel.replace("images/", "")]]]
        vectors = [cache["embeddings"][index[rel.replace("images/", "")]] for rel in usable[:5]]
        probes[person] = usable[5:]
        reply = add(name=person, face_vectors=[FaceVector(vector=[float(x) for x in v]) for v in vectors])
        if not reply.success:
            raise SystemExit("add_person failed: %s (use an empty database)" % reply.message)
    background = rng.normal(120, 12, size=(720, 1280, 3)).clip(0, 255).astype(np.uint8)
    trials = []
    for k in range(args.trials):
        person = known[k % len(known)]
        trials.append((person, load(args.lfw, probes[person][int(rng.integers(len(probes[person])))])))
        person = unknown[k % len(unknown)]
        trials.append((None, load(args.lfw, by_person[person][int(rng.integers(len(by_person[person])))])))
    events = Events()
    pub = rospy.Publisher("wide_camera/image_raw", Image, queue_size=1)
    empty = to_msg(background)
    camera = Camera(pub, empty)
    while pub.get_num_connections() == 0 and not rospy.is_shutdown():
        time.sleep(0.1)
    pid = node_pid(args.node)
    if args.tilt is not None:
        joints = rospy.Publisher("joint_states", JointState, queue_size=5)

        def publish_tilt(_event):
            joints.publish(JointState(header=Header(stamp=rospy.Time.now()), name=["pan_joint", "tilt_joint"],
                                      position=[0.0, args.tilt]))
        rospy.Timer(rospy.Duration(0.05), publish_tilt)
    camera.start()
    time.sleep(7.0)   # > gallery_refresh_period_sec (5 s): the enrolled people are loaded
    print("load average before: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))
    print("| trial | truth | event | latency s | first processed face frame +s | deciding frame +s "
          "| frames processed | deciding frame -> receipt s | node CPU s |")
    print("|---|---|---|---|---|---|---|---|---|")
    rows = []
    idle_cpu, idle_frames, held_cpu, held_frames = 0.0, 0, 0.0, 0
    for number, (truth, photo) in enumerate(trials):
        if rospy.is_shutdown():   # SIGINT / SIGTERM: rospy's handler only flags the shutdown
            break
        face_from = 2 + int(rng.integers(0, 3))
        frames = [to_msg(f) for f in scene(background, photo, face_from + 40, face_from, rng)]
        start = rospy.Time.now().to_sec()
        camera.play(frames, face_from)
        while camera.first_face_stamp is None and not rospy.is_shutdown():
            time.sleep(0.01)
        first = camera.first_face_stamp
        if first is None:
            break
        cpu_face = node_cpu(pid)
        entry = events.wait(start, ("iana/person_detection/known/entered", "iana/person_detection/unknown/entered"), 10.0)
        cpu_event = node_cpu(pid)
        if entry is None:
            rows.append((truth, "none", float("inf")))
            print("| %d | %s | none within 10 s | - | - | - | - | - | - |" % (number, truth or "stranger"))
            camera.play([empty])
            time.sleep(6.0)
            continue
        received, topic, msg = entry
        is_known = topic == "iana/person_detection/known/entered"
        name = msg.person.name if is_known else None
        decided = msg.header.stamp.to_sec()
        with events.cond:
            seen = [f for f in events.faces if f[1] >= first - 1e-6 and f[1] <= decided + 1e-6]
        with_face = [f for f in seen if f[2] > 0]
        first_found = (with_face[0][1] - first) if with_face else float("nan")
        label = name if is_known else "unknown (%d vectors)" % len(msg.face_vectors)
        rows.append((truth, name, received - first))
        print("| %d | %s | %s | %.3f | %.2f | %.2f | %d | %.3f | %.2f |" % (
            number, truth or "stranger", label, received - first, first_found, decided - first, len(seen),
            received - decided, cpu_event - cpu_face))
        sys.stdout.flush()
        if truth is not None and args.hold > 0:
            with events.cond:
                n0 = len(events.faces)
            c0 = node_cpu(pid)
            time.sleep(args.hold)
            with events.cond:
                held_frames += len(events.faces) - n0
            held_cpu += node_cpu(pid) - c0
        leave_start = rospy.Time.now().to_sec()
        camera.play([empty])
        # Past track_search_max_age every empty frame is a full detection: the idle figure.
        time.sleep(1.0)
        with events.cond:
            n0 = len(events.faces)
        c0 = node_cpu(pid)
        left = events.wait(leave_start, ("iana/person_detection/known/left", "iana/person_detection/unknown/left"), 15.0)
        with events.cond:
            idle_frames += len(events.faces) - n0
        idle_cpu += node_cpu(pid) - c0
        if left is None:
            print("  (no left event within 15 s)")
        time.sleep(0.3)
    print("load average after: %s" % " ".join(open("/proc/loadavg").read().split()[:3]))
    for label, want_known in (("known", True), ("strangers", False)):
        part = [r for r in rows if (r[0] is not None) == want_known]
        if not part:
            continue
        latencies = np.array([r[2] for r in part])
        correct = sum(1 for r in part if (r[1] == r[0]) if want_known) if want_known else \
            sum(1 for r in part if r[1] is None)
        print("%s: median %.3f s, max %.3f s, <= 0.5 s: %d / %d, correct: %d / %d; sorted: %s" % (
            label, np.median(latencies), latencies.max(), int(np.sum(latencies <= 0.5)), len(part), correct,
            len(part), " ".join("%.2f" % v for v in sorted(latencies))))
    if idle_frames:
        print("empty view: node CPU %.1f ms per processed frame (%d frames) = %.1f fps CPU-bound" % (
            1000 * idle_cpu / idle_frames, idle_frames, idle_frames / idle_cpu if idle_cpu else float("inf")))
    if held_frames:
        print("known person tracked (after the event): node CPU %.1f ms per processed frame (%d frames) = "
              "%.1f fps CPU-bound" % (1000 * held_cpu / held_frames, held_frames,
                                      held_frames / held_cpu if held_cpu else float("inf")))
    print("camera frames published: %d" % camera.published)


if __name__ == "__main__":
    main()
