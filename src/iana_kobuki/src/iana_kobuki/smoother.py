"""Velocity smoothing and the command timeout, ROS-free.

Limits default to kobuki_driver's own acceleration limiter (modules/acceleration_limiter.hpp:
0.5 m/s^2 and 3.5 rad/s^2 up, 0.6 m/s^2 and 4.2 rad/s^2 down; notes §2.1) and the Kobuki's top speeds
(0.7 m/s, 180 deg/s; kobuki_documentation specifications.rst)."""
import math
from dataclasses import dataclass


@dataclass
class SmootherConfig:
    max_linear: float = 0.7            # m/s
    max_angular: float = math.pi       # rad/s
    accel_linear: float = 0.5          # m/s^2
    decel_linear: float = 0.6          # m/s^2
    accel_angular: float = 3.5         # rad/s^2
    decel_angular: float = 4.2         # rad/s^2
    limit_acceleration: bool = True    # False: only the speed limits (kobuki_node's acceleration_limiter: false)


def _step(current, target, accel, decel, dt):
    # speeding up means moving away from zero in the current direction; anything else is braking
    speeding_up = abs(target) > abs(current) and current * target >= 0.0
    limit = (accel if speeding_up else decel) * dt
    return current + max(-limit, min(limit, target - current))


class VelocitySmoother:
    def __init__(self, config=None):
        self.config = config or SmootherConfig()
        self.v = 0.0
        self.w = 0.0

    def reset(self):
        self.v = self.w = 0.0

    def step(self, v_target, w_target, dt):
        """Moves the output towards the clamped target for dt seconds; returns (v, w)."""
        c = self.config
        dt = max(0.0, min(dt, 0.5))   # a stalled loop must not turn into one full-size jump
        v_target = max(-c.max_linear, min(c.max_linear, v_target))
        w_target = max(-c.max_angular, min(c.max_angular, w_target))
        if not c.limit_acceleration:
            self.v, self.w = v_target, w_target
            return self.v, self.w
        self.v = _step(self.v, v_target, c.accel_linear, c.decel_linear, dt)
        self.w = _step(self.w, w_target, c.accel_angular, c.decel_angular, dt)
        return self.v, self.w


class CommandWatchdog:
    """The last valid velocity command, replaced by (0, 0) once none arrived for `timeout` s
    (kobuki_node's cmd_vel_timeout, 0.6 s)."""

    def __init__(self, timeout=0.6):
        self.timeout = timeout
        self._cmd = (0.0, 0.0)
        self._stamp = None

    def set(self, v, w, now):
        """Stores a command; returns False (and stops) for non-finite input."""
        if not (math.isfinite(v) and math.isfinite(w)):
            self._cmd, self._stamp = (0.0, 0.0), now
            return False
        self._cmd, self._stamp = (v, w), now
        return True

    def timed_out(self, now):
        return self._stamp is None or now - self._stamp > self.timeout

    def command(self, now):
        return (0.0, 0.0) if self.timed_out(now) else self._cmd
