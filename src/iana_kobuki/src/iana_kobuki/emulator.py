"""A Kobuki on a pseudo-terminal: speaks the serial protocol byte for byte (50 Hz feedback, answers
RequestExtra with hardware/firmware version and unique id), moves with iana_sim's Kobuki kinematics,
and injects faults (corrupt checksums, dropped bytes, a USB disconnect). ROS-free.

Physics comes from iana_sim's DiffDrive (no walls), or, in hardware-in-the-loop runs, from outside: the caller
reads the commanded motion with commanded_velocity() and feeds the true motion back with set_true_pose() (the
simulator then owns walls and contacts); the emulator turns that motion into encoder ticks and the gyro.
Those measurements err like iana_sim's own odometry (iana_sim.odometry.OdometryConfig: wheel slip, a gyro scale
error, gyro noise) when `odometry_noise` is given, so a hardware-in-the-loop run drifts as a simulated one does."""
import math
import os
import pty
import random
import threading
import time
import tty

from iana_sim.kinematics import DiffDrive, KobukiConfig, Pose2D, integrate_arc
from iana_sim.odometry import OdometryConfig

from iana_kobuki import protocol as p
from iana_kobuki.odometry import TICK_TO_RAD, WHEEL_RADIUS

FEEDBACK_PERIOD = 0.02   # s, 50 Hz (kobuki_documentation: sensor data rate)
FIRMWARE = p.Version(1, 2, 0)   # one of kobuki_driver's "recommended" versions
HARDWARE = p.Version(1, 0, 4)


class KobukiEmulator:
    def __init__(self, link_path, seed=0, gyro_noise_deg=0.05, battery_dv=160, odometry_noise=None):
        self.link_path = link_path
        self.rng = random.Random(seed)
        self.gyro_noise_deg = gyro_noise_deg
        # None: exact encoders and an exact integrated gyro (plus gyro_noise_deg on each reading)
        self.noise = odometry_noise or OdometryConfig(0.0, 0.0, 0.0)
        self._gyro_scale = self.noise.gyro_drift_per_revolution / (2.0 * math.pi)
        self.gyro_yaw = 0.0                  # rad, heading as the gyro integrates it (drifts with the noise)
        self.battery = battery_dv
        self.drive = DiffDrive(KobukiConfig())
        self.pose = Pose2D()
        self.wheel_cmd = (0.0, 0.0)          # m/s left, right
        self.ticks = [0.0, 0.0]              # exact wheel travel in ticks (float, wraps on encode)
        self.clock_ms = self.rng.randrange(65536)
        self.bumper = self.wheel_drop = self.cliff = 0
        self.finder = p.PacketFinder()
        self.commands_received = 0
        self.gp_out = None
        self._pending_extra = 0
        self._corrupt = 0
        self._drop = 0
        self._offline_until = 0.0
        self._lock = threading.Lock()
        self._master = self._slave = None
        self._running = False
        self._thread = None
        self.external = False   # True: set_true_pose() moves the base, step() only advances the clock
        self._gyro_rate = 0.0

    # ------------------------------------------------------------ pty
    def _open(self):
        self._master, self._slave = pty.openpty()
        tty.setraw(self._slave)   # no echo, no newline translation: a raw serial line
        os.set_blocking(self._master, False)
        tmp = self.link_path + '.tmp'
        if os.path.lexists(tmp):
            os.unlink(tmp)
        os.symlink(os.ttyname(self._slave), tmp)
        os.replace(tmp, self.link_path)

    def _close(self):
        if os.path.lexists(self.link_path):
            os.unlink(self.link_path)
        for fd in (self._master, self._slave):
            if fd is not None:
                os.close(fd)
        self._master = self._slave = None

    # ------------------------------------------------------------ faults
    def corrupt_checksums(self, n):
        """The next n feedback frames go out with a wrong checksum."""
        with self._lock:
            self._corrupt += int(n)

    def drop_bytes(self, n):
        """The next n outgoing bytes are lost."""
        with self._lock:
            self._drop += int(n)

    def disconnect(self, seconds):
        """The device vanishes (pty closed, link removed) and reappears as a new pty after `seconds`."""
        with self._lock:
            self._offline_until = time.monotonic() + float(seconds)

    # ------------------------------------------------------------ physics and protocol
    def handle_payload(self, payload):
        cmd = p.decode_command(payload)
        self.commands_received += 1
        if cmd.base_control is not None:
            self.wheel_cmd = p.base_control_to_wheels(*cmd.base_control)
        if cmd.request_extra is not None:
            self._pending_extra |= cmd.request_extra
        if cmd.gp_out is not None:
            self.gp_out = cmd.gp_out

    def _measure(self, left, right, dyaw, dt):
        """Adds true wheel travel [m] and heading change [rad] over dt [s] to the encoders and the gyro, with
        iana_sim's odometry errors (slip per sqrt(m) of travel, gyro scale error, white gyro noise)."""
        n = self.noise
        if n.wheel_slip_std > 0.0:
            left += self.rng.gauss(0.0, n.wheel_slip_std * math.sqrt(abs(left)))
            right += self.rng.gauss(0.0, n.wheel_slip_std * math.sqrt(abs(right)))
        gyro = dyaw * (1.0 + self._gyro_scale)
        if n.gyro_noise_density > 0.0 and dt:
            gyro += self.rng.gauss(0.0, n.gyro_noise_density * math.sqrt(dt))
        per_tick = TICK_TO_RAD * WHEEL_RADIUS
        self.ticks[0] += left / per_tick
        self.ticks[1] += right / per_tick
        self.gyro_yaw = math.atan2(math.sin(self.gyro_yaw + gyro), math.cos(self.gyro_yaw + gyro))
        return gyro

    def commanded_velocity(self):
        """(v [m/s], w [rad/s]) of the last BaseControl, for an external physics engine."""
        left, right = self.wheel_cmd
        return (left + right) / 2.0, (right - left) / self.drive.config.wheel_separation

    def set_true_pose(self, x, y, yaw, dt=None):
        """External physics: the base's true pose (relative to where it started). The motion since the last
        pose becomes wheel travel: the arc's length along the mean heading, and the heading change spread
        over the wheel separation."""
        with self._lock:
            self.external = True
            p0 = self.pose
            dyaw = math.atan2(math.sin(yaw - p0.yaw), math.cos(yaw - p0.yaw))
            mid = p0.yaw + dyaw / 2.0
            ds = (x - p0.x) * math.cos(mid) + (y - p0.y) * math.sin(mid)
            half = self.drive.config.wheel_separation / 2.0
            gyro = self._measure(ds - dyaw * half, ds + dyaw * half, dyaw, dt or FEEDBACK_PERIOD)
            if dt:
                self._gyro_rate = gyro / dt
            self.pose = Pose2D(x, y, yaw)

    def step(self, dt):
        """Advances the base by dt seconds under the last BaseControl (no firmware watchdog: whether
        the real firmware has one is undocumented)."""
        if self.external:
            self.clock_ms = (self.clock_ms + int(round(dt * 1000))) & 0xFFFF
            return
        left, right = self.wheel_cmd
        b = self.drive.config.wheel_separation
        self.drive.update_velocity((left + right) / 2.0, (right - left) / b, dt)
        dl, dr = self.drive.wheel_displacements(dt)
        yaw0 = self.pose.yaw
        self.pose = integrate_arc(self.pose, self.drive.v, self.drive.w, dt)
        dyaw = math.atan2(math.sin(self.pose.yaw - yaw0), math.cos(self.pose.yaw - yaw0))
        self._measure(dl, dr, dyaw, dt)
        self.clock_ms = (self.clock_ms + int(round(dt * 1000))) & 0xFFFF

    def feedback_frame(self):
        with self._lock:
            gyro_yaw, ticks = self.gyro_yaw, tuple(self.ticks)
            rate = self._gyro_rate if self.external else self.drive.w * (1.0 + self._gyro_scale)
        core = p.CoreSensors(
            time_stamp=self.clock_ms, bumper=self.bumper, wheel_drop=self.wheel_drop, cliff=self.cliff,
            left_encoder=int(math.floor(ticks[0])) & 0xFFFF,
            right_encoder=int(math.floor(ticks[1])) & 0xFFFF,
            left_pwm=int(max(-100, min(100, 100 * self.wheel_cmd[0] / 0.7))),
            right_pwm=int(max(-100, min(100, 100 * self.wheel_cmd[1] / 0.7))),
            battery=self.battery)
        yaw_deg = math.degrees(gyro_yaw) + self.rng.gauss(0.0, self.gyro_noise_deg)
        yaw_cdeg = ((yaw_deg * 100.0 + 18000.0) % 36000.0) - 18000.0
        payload = (core.encode() + p.Inertial(int(round(yaw_cdeg)), int(round(math.degrees(rate) * 100))).encode()
                   + p.Cliff(2000, 2000, 2000).encode() + p.Current(5, 5).encode())
        extra = self._pending_extra
        self._pending_extra = 0
        # version before unique id: kobuki_driver builds its version info when it parses the id
        if extra & p.REQUEST_HW_VERSION:
            payload += HARDWARE.encode(p.FB_HW_VERSION)
        if extra & p.REQUEST_FW_VERSION:
            payload += FIRMWARE.encode(p.FB_FW_VERSION)
        if extra & p.REQUEST_UDID:
            payload += p.UniqueId((0x1234, 0x5678, 0x9ABC)).encode()
        out = bytearray(p.frame(payload))
        with self._lock:
            if self._corrupt > 0:
                self._corrupt -= 1
                out[-1] ^= 0x5A
            if self._drop > 0:
                n = min(self._drop, len(out))
                self._drop -= n
                del out[:n]
        return bytes(out)

    # ------------------------------------------------------------ loop
    def start(self):
        self._open()
        self._running = True
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def stop(self):
        self._running = False
        if self._thread:
            self._thread.join(2.0)
        self._close()

    def _run(self):
        next_t = time.monotonic()
        while self._running:
            now = time.monotonic()
            if now < next_t:
                time.sleep(next_t - now)
            next_t += FEEDBACK_PERIOD
            if next_t < time.monotonic() - 1.0:   # fell far behind (suspended): do not burst
                next_t = time.monotonic()
            with self._lock:
                offline = time.monotonic() < self._offline_until
            if offline:
                if self._master is not None:
                    self._close()
                self.step(FEEDBACK_PERIOD)
                continue
            if self._master is None:
                self._open()
                self.finder = p.PacketFinder()
            self._read_commands()
            self.step(FEEDBACK_PERIOD)
            try:
                os.write(self._master, self.feedback_frame())
            except (BlockingIOError, OSError):
                pass   # nobody reading: the output buffer is full, the frame is lost like on a wire

    def _read_commands(self):
        while True:
            try:
                data = os.read(self._master, 4096)
            except (BlockingIOError, OSError):
                return
            if not data:
                return
            for payload in self.finder.feed(data):
                self.handle_payload(payload)
