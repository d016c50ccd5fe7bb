"""Kobuki differential drive: command limits, acceleration limits and exact arc integration."""
import math
from dataclasses import dataclass

from iana_sim.geometry import wrap_angle


@dataclass
class KobukiConfig:
    max_linear_velocity: float = 0.7        # m/s, Kobuki spec
    max_angular_velocity: float = math.pi   # rad/s, Kobuki spec (180 deg/s)
    linear_acceleration: float = 1.0        # m/s^2
    angular_acceleration: float = 5.0       # rad/s^2
    wheel_separation: float = 0.230         # m, Kobuki
    radius: float = 0.18                    # m, body radius (URDF)
    command_timeout: float = 0.6            # s, the Kobuki stops when commands stop arriving


@dataclass
class Pose2D:
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0


def _approach(current, target, max_change):
    return current + max(-max_change, min(max_change, target - current))


class DiffDrive:
    """Body velocities that follow the commanded ones within the Kobuki's speed and acceleration limits."""

    def __init__(self, config):
        self.config = config
        self.v = 0.0   # m/s, actual forward velocity
        self.w = 0.0   # rad/s, actual yaw rate

    def clamp_command(self, v, w):
        """Commanded (v, w) limited to the base's maximum speeds."""
        c = self.config
        return (max(-c.max_linear_velocity, min(c.max_linear_velocity, v)),
                max(-c.max_angular_velocity, min(c.max_angular_velocity, w)))

    def update_velocity(self, v_cmd, w_cmd, dt):
        """Moves the actual velocities towards the (clamped) command for dt seconds."""
        v_cmd, w_cmd = self.clamp_command(v_cmd, w_cmd)
        self.v = _approach(self.v, v_cmd, self.config.linear_acceleration * dt)
        self.w = _approach(self.w, w_cmd, self.config.angular_acceleration * dt)

    def stop(self):
        self.v = 0.0
        self.w = 0.0

    def wheel_displacements(self, dt):
        """Left and right wheel travel [m] over dt at the current velocities."""
        half = 0.5 * self.config.wheel_separation * self.w * dt
        return self.v * dt - half, self.v * dt + half


def integrate_arc(pose, v, w, dt):
    """Pose after driving at constant (v, w) for dt: the exact circular arc (a line when w is 0)."""
    if abs(w) < 1e-9:
        return Pose2D(pose.x + v * dt * math.cos(pose.yaw), pose.y + v * dt * math.sin(pose.yaw), pose.yaw)
    yaw1 = pose.yaw + w * dt
    r = v / w
    return Pose2D(pose.x + r * (math.sin(yaw1) - math.sin(pose.yaw)),
                  pose.y - r * (math.cos(yaw1) - math.cos(pose.yaw)),
                  wrap_angle(yaw1))
