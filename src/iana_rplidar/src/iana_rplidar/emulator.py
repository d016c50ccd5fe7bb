"""An RPLidar A1 on a pseudo-terminal: answers GET_INFO, GET_HEALTH, SCAN/FORCE_SCAN, STOP, RESET byte for
byte and streams 5-byte nodes at about 2000 samples/s, ranges ray cast in an iana_sim world. Faults: garbage
bytes, a stalled motor, a protection stop (health error until RESET), a disconnect. ROS-free.

A pty has no modem lines, so the host's DTR (motor on/off on the real USB adapter) cannot reach the
emulator; the emulated motor runs unless a stall is injected."""
import math
import random
import threading
import time

import numpy as np
from iana_pty_device.pty_device import PtyDevice
from iana_sim.lidar import Lidar, LidarConfig
from iana_sim.world_loader import load_world
from iana_sim.world_state import WorldState

from iana_rplidar import protocol as p

SAMPLE_PERIOD = 1.0 / 2000.0   # s, A1 standard scan sample rate (older units: 2 kHz)
WRITE_PERIOD = 0.01            # s, nodes are written in chunks this often


class RplidarEmulator:
    def __init__(self, link_path, world='test_room', pose=None, rate_hz=5.5, seed=0, noise_fraction=0.005,
                 range_max=12.0, dead_angle_center=math.pi, dead_angle_width=0.0, dropout_probability=0.0):
        """range_max [m]: farther walls give no return; dead_angle_* [rad, base frame]: a sector shadowed by
        the robot's own mount column (iana_sim's lidar model; 0 width = none); dropout_probability: samples
        without a return (dark or shiny spots)."""
        self.link_path = link_path
        self.rng = random.Random(seed)
        self.nprng = np.random.default_rng(seed)
        self.rate_hz = rate_hz
        self.noise_fraction = noise_fraction
        self.range_max = float(range_max)
        self.dropout_probability = float(dropout_probability)
        w = load_world(world)
        self.state = WorldState(w)
        self.start_pose = tuple(w.start)
        self.pose = pose if pose is not None else self.start_pose
        self._pose_changed = False
        self.lidar = Lidar(LidarConfig(num_beams=3600, range_max=self.range_max, dead_angle_center=dead_angle_center,
                                       dead_angle_width=dead_angle_width))
        self.info = p.DeviceInfo(model=0x18, firmware_minor=29, firmware_major=1, hardware=7,
                                 serial=bytes(range(16)))
        self.health = p.Health()
        self.scanning = False
        self.stalled = False
        self._garbage = 0
        self.requests = []
        self.parser = p.RequestParser()
        self.angle = 0.0
        self._ranges = None
        self._chunk_has_start = False
        self.revolution_writes = []   # wall time after each write that carried a start flag (latency benchmark)
        self._lock = threading.Lock()
        self.device = PtyDevice(link_path, WRITE_PERIOD, self._tick, on_reconnect=self._reconnected)

    def truth(self):
        """True ranges [m] indexed by lidar angle in tenths of a degree (0 = no return within range)."""
        x, y, yaw = self.pose
        r = self.lidar.true_ranges(self.state, x, y, yaw)   # by laser-frame angle -pi + k * 0.1 deg
        tenth = np.arange(3600)
        ros_angle = math.pi - np.radians(tenth / 10.0)       # rplidar_ros: ROS angle = pi - lidar angle
        k = np.round((ros_angle + math.pi) / self.lidar.angle_increment).astype(int) % 3600
        out = r[k]
        out[(out >= self.range_max) | self.lidar.dead[k]] = 0.0
        return out

    def set_pose(self, x, y, yaw):
        """New base_footprint pose in the world; the ranges follow from the next revolution on."""
        with self._lock:
            self.pose = (float(x), float(y), float(yaw))
            self._pose_changed = True

    def set_pose_from_start(self, dx, dy, dyaw):
        """Pose given relative to the world's start pose (how an emulated base that starts at its odom
        origin reports it)."""
        x0, y0, a0 = self.start_pose
        c, s = math.cos(a0), math.sin(a0)
        self.set_pose(x0 + c * dx - s * dy, y0 + s * dx + c * dy, a0 + dyaw)

    # ------------------------------------------------------------ faults
    def inject_garbage(self, n):
        with self._lock:
            self._garbage += int(n)

    def stall(self, on=True):
        self.stalled = bool(on)

    def protection_stop(self):
        """Health goes to error and scanning stops until the host sends RESET."""
        self.health = p.Health(p.HEALTH_ERROR, 0x8001)
        self.scanning = False

    def disconnect(self, seconds):
        """The device vanishes (pty closed, link removed) and reappears as a new pty after `seconds`."""
        self.device.disconnect(seconds)

    # ------------------------------------------------------------ protocol
    def handle_request(self, cmd, payload):
        self.requests.append(cmd)
        out = b''
        if cmd == p.CMD_STOP:
            self.scanning = False
        elif cmd == p.CMD_RESET:
            self.scanning = False
            self.health = p.Health()
            out = b'RP LIDAR System.\r\nFirmware Ver 1.29 - rc9, HW Ver 7\r\nModel: 18\r\n'   # boot banner
        elif cmd == p.CMD_GET_INFO:
            out = p.INFO_DESCRIPTOR.encode() + self.info.encode()
        elif cmd == p.CMD_GET_HEALTH:
            out = p.HEALTH_DESCRIPTOR.encode() + self.health.encode()
        elif cmd in (p.CMD_SCAN, p.CMD_FORCE_SCAN) and self.health.status != p.HEALTH_ERROR:
            out = p.SCAN_DESCRIPTOR.encode()
            self.scanning = True
        return out

    def nodes_for(self, dt):
        """Bytes of the nodes measured during dt seconds of rotation."""
        if not self.scanning or self.stalled:
            return b''
        if self._ranges is None:
            self._ranges = self.truth()
        out = bytearray()
        step = 360.0 * self.rate_hz * SAMPLE_PERIOD
        for _ in range(int(round(dt / SAMPLE_PERIOD))):
            if self.angle < step and self._pose_changed:   # a new revolution sees the new pose
                with self._lock:
                    self._pose_changed = False
                self._ranges = self.truth()
            a = self.angle + self.rng.uniform(-0.05, 0.05) * step
            a %= 360.0
            r = float(self._ranges[int(a * 10.0) % 3600])
            if r >= 0.15 and not (self.dropout_probability and self.rng.random() < self.dropout_probability):
                d = r * 1000.0 * (1.0 + self.nprng.normal(0.0, self.noise_fraction))
                q = 47
            else:
                d, q = 0.0, 0
            # the start flag marks the first sample after the angle wrapped through 0
            if self.angle < step:
                self._chunk_has_start = True
            out += p.Node(self.angle < step, q, a, d).encode()
            self.angle = (self.angle + step) % 360.0
        with self._lock:
            if self._garbage:
                junk = bytes(self.rng.randrange(256) for _ in range(self._garbage))
                self._garbage = 0
                out[len(out) // 2:len(out) // 2] = junk
        return bytes(out)

    # ------------------------------------------------------------ pty loop
    def start(self):
        self.device.start()

    def stop(self):
        self.device.stop()

    def _tick(self, port):
        out = b''
        for cmd, payload in self.parser.feed(port.read()):
            out += self.handle_request(cmd, payload)
        self._chunk_has_start = False
        out += self.nodes_for(WRITE_PERIOD)
        if out and port.write(out) and self._chunk_has_start:
            self.revolution_writes = self.revolution_writes[-999:] + [time.time()]

    def _reconnected(self):
        # a replugged A1 has lost its scan state and the host starts over
        self.parser = p.RequestParser()
        self.scanning = False
