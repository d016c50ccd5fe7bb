"""The pan/tilt head: both servos move towards their targets no faster than the slew limit."""
from dataclasses import dataclass


@dataclass
class PanTiltConfig:
    slew_rate: float = 1.75     # rad/s, URDF joint velocity limit (hobby servos at about 0.6 s/180 deg)
    limit: float = 1.5708       # rad, +-90 deg: servo range 0..180 deg (URDF)


class PanTiltHead:
    def __init__(self, config):
        self.config = config
        self.pan = 0.0          # rad, measured
        self.tilt = 0.0         # rad, measured
        self.target_pan = 0.0
        self.target_tilt = 0.0

    def command(self, pan, tilt):
        lim = self.config.limit
        self.target_pan = max(-lim, min(lim, pan))
        self.target_tilt = max(-lim, min(lim, tilt))

    def update(self, dt):
        step = self.config.slew_rate * dt
        self.pan += max(-step, min(step, self.target_pan - self.pan))
        self.tilt += max(-step, min(step, self.target_tilt - self.tilt))
