"""Kobuki-like odometry: wheel encoders with slip noise for distance, a gyro with drift for heading."""
import math
from dataclasses import dataclass

from iana_sim.geometry import wrap_angle
from iana_sim.kinematics import Pose2D


@dataclass
class OdometryConfig:
    wheel_slip_std: float = 0.01                 # m per sqrt(m) travelled by each wheel (random slip)
    gyro_drift_per_revolution: float = math.radians(2.0)   # rad of heading error per full turn (thesis 3.2.2)
    gyro_noise_density: float = 0.001            # rad/sqrt(s), white noise on the integrated heading


class OdometryEstimator:
    """Integrates what the Kobuki measures (wheel travel, gyro yaw) into the odom-frame pose it reports.

    The kobuki driver takes heading from the gyro and distance from the encoders; so does this.
    """

    def __init__(self, config, rng, start=Pose2D()):
        self.config = config
        self.rng = rng
        self.pose = Pose2D(start.x, start.y, start.yaw)
        self.v = 0.0     # m/s measured
        self.w = 0.0     # rad/s measured
        # A scale error on the gyro gives a heading error proportional to the angle turned.
        self._gyro_scale_error = config.gyro_drift_per_revolution / (2.0 * math.pi)

    def update(self, left, right, dtheta_true, dt):
        """Adds one step: true wheel travel left/right [m] and true heading change [rad] over dt [s]."""
        c = self.config
        if c.wheel_slip_std > 0.0:
            left += self.rng.normal(0.0, c.wheel_slip_std * math.sqrt(abs(left)))
            right += self.rng.normal(0.0, c.wheel_slip_std * math.sqrt(abs(right)))
        dtheta = dtheta_true * (1.0 + self._gyro_scale_error)
        if c.gyro_noise_density > 0.0:
            dtheta += self.rng.normal(0.0, c.gyro_noise_density * math.sqrt(dt))
        distance = 0.5 * (left + right)
        mid_yaw = self.pose.yaw + 0.5 * dtheta
        self.pose = Pose2D(self.pose.x + distance * math.cos(mid_yaw),
                           self.pose.y + distance * math.sin(mid_yaw),
                           wrap_angle(self.pose.yaw + dtheta))
        if dt > 0.0:
            self.v = distance / dt
            self.w = dtheta / dt
