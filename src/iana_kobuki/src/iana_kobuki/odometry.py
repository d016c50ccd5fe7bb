"""Odometry from the Kobuki's encoders and gyro, computed the way kobuki_driver/kobuki_node do
(DiffDrive::update(), Odometry::update(); notes §2.2): wrap-safe tick deltas, forward kinematics,
position integrated along the previous heading, heading overwritten by the gyro."""
import math
from dataclasses import dataclass

TICK_TO_RAD = 0.002436916871363930187454   # kobuki_driver diff_drive.cpp
WHEEL_RADIUS = 0.035                       # m
WHEEL_BASE = 0.230                         # m


def wrap_angle(a):
    return math.atan2(math.sin(a), math.cos(a))


def delta_u16(new, old):
    """Signed difference of two u16 counters (the (short) cast of kobuki_driver)."""
    d = (new - old) & 0xFFFF
    return d - 0x10000 if d >= 0x8000 else d


@dataclass
class OdomState:
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0
    v: float = 0.0           # m/s
    w: float = 0.0           # rad/s
    left_angle: float = 0.0  # rad, accumulated wheel joint positions
    right_angle: float = 0.0


class KobukiOdometry:
    def __init__(self, use_imu_heading=True):
        self.use_imu_heading = use_imu_heading
        self.state = OdomState()
        self._last = None            # (left ticks, right ticks, time stamp ms)
        self._heading_offset = None  # rad, first gyro reading (re-taken on reset)

    def reset(self):
        self.state = OdomState()
        self._heading_offset = None
        # keep the encoder baseline: the next packet continues from the current counters

    def rebaseline(self):
        """Keeps the pose but takes the next packet as the new encoder baseline (after a reconnect the
        counters may have restarted). The heading offset is kept: the pose continues where it was."""
        self._last = None

    def update(self, core, inertial=None):
        """Integrates one feedback packet (CoreSensors, Inertial or None); returns the state."""
        s = self.state
        heading = None
        if inertial is not None:
            raw = math.radians(inertial.angle * 0.01)
            if self._heading_offset is None:
                self._heading_offset = raw
            heading = wrap_angle(raw - self._heading_offset)
        if self._last is None:
            self._last = (core.left_encoder, core.right_encoder, core.time_stamp)
            if heading is not None and self.use_imu_heading:
                s.yaw = heading
            return s
        dl = TICK_TO_RAD * delta_u16(core.left_encoder, self._last[0])
        dr = TICK_TO_RAD * delta_u16(core.right_encoder, self._last[1])
        dt_ms = delta_u16(core.time_stamp, self._last[2])
        self._last = (core.left_encoder, core.right_encoder, core.time_stamp)
        ds = WHEEL_RADIUS * (dl + dr) / 2.0
        dth = WHEEL_RADIUS * (dr - dl) / WHEEL_BASE
        s.x += ds * math.cos(s.yaw)
        s.y += ds * math.sin(s.yaw)
        s.left_angle += dl
        s.right_angle += dr
        if heading is not None and self.use_imu_heading:
            s.yaw = heading
        else:
            s.yaw = wrap_angle(s.yaw + dth)
        if dt_ms > 0:
            dt = dt_ms / 1000.0
            s.v = ds / dt
            s.w = dth / dt
        if inertial is not None and self.use_imu_heading:
            s.w = math.radians(inertial.angle_rate * 0.01)
        return s
