"""A Kobuki on a pseudo-terminal: speaks the serial protocol byte for byte (50 Hz feedback, answers
RequestExtra with hardware/firmware version and unique id), moves with iana_sim's Kobuki kinematics,
and injects faults (corrupt checksums, dropped bytes, a USB disconnect). ROS-free.

Physics comes from iana_sim's DiffDrive (no walls), or, in hardware-in-the-loop runs, from outside: the caller
reads the commanded motion with commanded_velocity() and feeds the true motion back with set_true_pose() (the
simulator then owns walls and contacts); the emulator turns that motion into encoder ticks and the gyro.
Those measurements err like iana_sim's own odometry (iana_sim.odometry.OdometryConfig: wheel slip, a gyro scale
error, gyro noise) when `odometry_noise` is given, so a hardware-in-the-loop run drifts as a simulated one does."""
import math
import random
import threading

from iana_sim.kinematics import DiffDrive, KobukiConfig, Pose2D, integrate_arc
from iana_pty_device.pty_device import PtyDevice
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
        self._truth_ms = float(self.clock_ms)   # external physics: the clock at the newest true pose
        self.bumper = self.wheel_drop = self.cliff = 0
        self.finder = p.PacketFinder()
        self.commands_received = 0
        self.gp_out = None
        self._pending_extra = 0
        self._corrupt = 0
        self._drop = 0
        self._lock = threading.Lock()
        # unplugged, the base still moves (and its clock runs) under the last command
        self.device = PtyDevice(link_path, FEEDBACK_PERIOD, self._tick,
                                offline_tick=lambda: self.step(FEEDBACK_PERIOD), on_reconnect=self._reconnected)
        self.external = False   # True: set_true_pose() moves the base, step() only advances the clock
        self._gyro_rate = 0.0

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
        self.device.disconnect(seconds)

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
                self._truth_ms += 1000.0 * dt
            self.pose = Pose2D(x, y, yaw)

    def step(self, dt):
        """Advances the base by dt seconds under the last BaseControl (no firmware watchdog: whether
        the real firmware has one is undocumented)."""
        if self.external:
            # The firmware stamps each packet with the time its encoders were read. Here they hold the motion up
            # to the newest true pose, which arrives asynchronously (a frame may carry 0, 1 or 2 simulator steps):
            # stamped with the tick's 20 ms instead, the driver's velocity spiked to 2x and 0 (move_base's DWA
            # then sampled speeds above its max_vel_x). So the packet carries the clock of that pose.
            with self._lock:
                self.clock_ms = int(round(self._truth_ms)) & 0xFFFF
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
        self.device.start()

    def stop(self):
        self.device.stop()

    def _tick(self, port):
        for payload in self.finder.feed(port.read()):
            self.handle_payload(payload)
        self.step(FEEDBACK_PERIOD)
        port.write(self.feedback_frame())

    def _reconnected(self):
        self.finder = p.PacketFinder()
