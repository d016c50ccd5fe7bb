#!/usr/bin/env python3
"""Benchmark: the running person_detection node's output rate with a fast 1280x720 camera.

Needs the nodes running with the shipped configuration (an empty database is fine), e.g.

  export ROS_MASTER_URI=http://localhost:12311 ROS_HOSTNAME=localhost
  roslaunch -p 12311 iana_person_detection person_detection.launch database_path:=/tmp/bench_persons.db &
  python3 scripts/benchmark_node_rate.py --rate 20 --tilt -0.35 --scene empty --seconds 30
  (meanwhile, from outside: rostopic hz iana/faces_detected)

It publishes bgr8 1280x720 frames on wide_camera/image_raw at --rate (header stamp = publication time)
and joint_states with tilt_joint = --tilt at 20 Hz, so that the node's face band is used. Scenes: `empty`
(a noisy wall) or `people` (LFW photos placed by the wide camera's geometry, as benchmark_face_band.py:
1-2 people 0.8-2.5 m away, each layout held for --hold s and drifting a few px per frame, then 1 s empty,
so people keep entering, being embedded, tracked and leaving). Printed: frames published, iana/faces_detected
messages received and their rate, gaps, latency (image stamp -> receipt), the node's CPU time per output
message (from /proc) and per thread, the load average before and after.
"""

import argparse
import os
import sys
import threading
import time

import numpy as np
import rospy
from iana_msgs.msg import FaceBoundingBoxes
from sensor_msgs.msg import Image, JointState
from std_msgs.msg import Header

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_face_band import make_frames  # noqa: E402
from benchmark_node_latency import node_cpu, node_pid  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from iana_person_detection.face_band import FaceBandConfig  # noqa: E402

W, H = 1280, 720
TICK = os.sysconf("SC_CLK_TCK")


def to_msg(rgb):
    msg = Image(height=H, width=W, encoding="bgr8", step=W * 3, data=np.ascontiguousarray(rgb[:, :, ::-1]).tobytes())
    msg.header.frame_id = "wide_camera_optical_frame"
    return msg


def thread_cpu(pid):
    """CPU seconds per thread id of a process."""
    out = {}
    for tid in os.listdir("/proc/%d/task" % pid):
        try:
            fields = open("/proc/%d/task/%s/stat" % (pid, tid)).read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        out[tid] = (int(fields[11]) + int(fields[12])) / float(TICK)
    return out


def segments(args, rng):
    """Lists of messages: each list is played ping-pong for args.hold s (people) or looped (empty)."""
    wall = [to_msg(rng.normal(120, 12, size=(H, W, 3)).clip(0, 255).astype(np.uint8)) for _ in range(4)]
    if args.scene == "empty":
        return wall, []
    layouts = make_frames(args.lfw, args.layouts, args.seed, FaceBandConfig(), (args.tilt,), (0.8, 2.5))
    people = []
    for frame, _, faces in layouts:
        drift = [np.roll(frame, 2 * k, axis=1) for k in range(args.drift_frames)]
        people.append([to_msg(f) for f in drift])
    return wall, people


class Receiver:
    def __init__(self):
        self.lock = threading.Lock()
        self.rows = []   # (receipt, stamp, faces)
        rospy.Subscriber("iana/faces_detected", FaceBoundingBoxes, self.store, queue_size=50)

    def store(self, msg):
        now = rospy.Time.now().to_sec()
        with self.lock:
            self.rows.append((now, msg.header.stamp.to_sec(), len(msg.faces)))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lfw", default="/work/shared/datasets/faces/lfw")
    parser.add_argument("--rate", type=float, default=20.0, help="Hz of the camera")
    parser.add_argument("--tilt", type=float, default=-0.35, help="rad, tilt_joint in joint_states")
    parser.add_argument("--scene", choices=("empty", "people"), default="empty")
    parser.add_argument("--seconds", type=float, default=30.0, help="measured window")
    parser.add_argument("--warmup", type=float, default=8.0, help="s before the window (gallery load, first frames)")
    parser.add_argument("--hold", type=float, default=4.0, help="s a people layout stays in view")
    parser.add_argument("--layouts", type=int, default=8)
    parser.add_argument("--drift-frames", type=int, default=8)
    parser.add_argument("--seed", type=int, default=21)
    parser.add_argument("--node", default="/person_detection")
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("benchmark_node_rate")
    rng = np.random.default_rng(args.seed)
    wall, people = segments(args, rng)
    pub = rospy.Publisher("wide_camera/image_raw", Image, queue_size=1)
    joints = rospy.Publisher("joint_states", JointState, queue_size=5)
    receiver = Receiver()
    while pub.get_num_connections() == 0 and not rospy.is_shutdown():
        time.sleep(0.1)
    pid = node_pid(args.node)

    def publish_tilt(_event):
        joints.publish(JointState(header=Header(stamp=rospy.Time.now()), name=["pan_joint", "tilt_joint"],
                                  position=[0.0, args.tilt]))
    rospy.Timer(rospy.Duration(0.05), publish_tilt)

    def frame_at(t):
        """The message to show t s after the start."""
        if not people:
            return wall[int(t * args.rate) % len(wall)]
        cycle = args.hold + 1.0
        k, phase = int(t // cycle), t % cycle
        if phase >= args.hold:
            return wall[int(t * args.rate) % len(wall)]
        frames = people[k % len(people)]
        n = int(phase * args.rate)
        period = 2 * len(frames) - 2
        n %= period
        return frames[n if n < len(frames) else period - n]

    start = time.time()
    published, window = 0, None
    cpu0 = threads0 = None
    period = 1.0 / args.rate
    while not rospy.is_shutdown():
        k = published + 1
        delay = start + k * period - time.time()
        if delay > 0:
            time.sleep(delay)
        t = time.time() - start
        if window is None and t >= args.warmup:
            window = (rospy.Time.now().to_sec(), published)
            cpu0, threads0 = node_cpu(pid), thread_cpu(pid)
            load_before = " ".join(open("/proc/loadavg").read().split()[:3])
        if t >= args.warmup + args.seconds:
            break
        msg = frame_at(t)
        msg.header.stamp = rospy.Time.now()
        pub.publish(msg)
        published += 1
    end = rospy.Time.now().to_sec()
    cpu1, threads1 = node_cpu(pid), thread_cpu(pid)
    time.sleep(1.0)   # the last frames' results
    if window is None:
        raise SystemExit("interrupted before the measured window")
    with receiver.lock:
        rows = [r for r in receiver.rows if window[0] <= r[1] < end]
    sent = published - window[1]
    duration = end - window[0]
    print("load average before: %s, after: %s" % (load_before, " ".join(open("/proc/loadavg").read().split()[:3])))
    print("scene %s, tilt %.2f rad, camera %.1f Hz: %d frames published in %.1f s (%.1f Hz)"
          % (args.scene, args.tilt, args.rate, sent, duration, sent / duration))
    if not rows:
        print("no iana/faces_detected message received")
        return
    latency = np.array([r[0] - r[1] for r in rows])
    gaps = np.diff(np.sort(np.array([r[1] for r in rows])))
    spent = cpu1 - cpu0
    print("iana/faces_detected: %d messages = %.2f Hz over the window (%.0f %% of the frames); with faces: %d"
          % (len(rows), len(rows) / duration, 100.0 * len(rows) / max(sent, 1), sum(r[2] > 0 for r in rows)))
    print("stamp gaps between outputs: median %.3f s, 95 %% %.3f s, max %.3f s"
          % (np.median(gaps), np.percentile(gaps, 95), gaps.max()) if len(gaps) else "one output only")
    print("latency image stamp -> receipt: median %.3f s, 95 %% %.3f s, max %.3f s"
          % (np.median(latency), np.percentile(latency, 95), latency.max()))
    print("node CPU: %.2f s in %.1f s = %.0f %% of one core, %.1f ms per output message"
          % (spent, duration, 100.0 * spent / duration, 1000.0 * spent / len(rows)))
    busy = sorted(((threads1.get(tid, 0.0) - threads0.get(tid, 0.0), tid) for tid in threads1), reverse=True)
    print("node CPU per thread (s): %s" % ", ".join("%s %.2f" % (tid, s) for s, tid in busy if s > 0.05))


if __name__ == "__main__":
    main()
