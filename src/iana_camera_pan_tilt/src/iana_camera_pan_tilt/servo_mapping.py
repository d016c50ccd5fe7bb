"""REP 103 joint angles (rad) <-> servo angles on the wire (centidegrees, 9000 = centre).

Positive pan turns the camera left (about +z), positive tilt pitches it down (about +y); a
servo's own sense of rotation depends on how it is mounted, hence `direction`.
"""
import math
from dataclasses import dataclass

SERVO_CENTER_CDEG = 9000
SERVO_MAX_CDEG = 18000


@dataclass(frozen=True)
class AxisMapping:
    """One head axis. Angles in rad; direction is +1 or -1 (servo angle grows with the joint angle or not)."""
    min_rad: float
    max_rad: float
    direction: int = 1

    def __post_init__(self):
        if self.direction not in (1, -1):
            raise ValueError('direction must be +1 or -1, got %r' % (self.direction,))
        if not (math.isfinite(self.min_rad) and math.isfinite(self.max_rad) and self.min_rad <= self.max_rad):
            raise ValueError('bad limits %r..%r' % (self.min_rad, self.max_rad))
        if max(abs(self.min_rad), abs(self.max_rad)) > math.pi / 2 + 1e-3:  # yaml says 1.5708
            raise ValueError('limits beyond the servo travel of +-pi/2')

    def clamp(self, rad):
        """Returns (clamped angle, True if it had to be clamped). Raises ValueError for NaN/inf."""
        if not math.isfinite(rad):
            raise ValueError('angle is %r' % (rad,))
        c = min(max(rad, self.min_rad), self.max_rad)
        return c, c != rad

    def to_servo(self, rad):
        """Servo centidegrees for a joint angle that is already within the limits."""
        cdeg = SERVO_CENTER_CDEG + self.direction * math.degrees(rad) * 100.0
        return int(min(max(round(cdeg), 0), SERVO_MAX_CDEG))

    def to_joint(self, cdeg):
        return math.radians((cdeg - SERVO_CENTER_CDEG) / 100.0) * self.direction

    def servo_limits(self):
        """(min, max) in servo centidegrees, for the firmware's own clamp."""
        a, b = self.to_servo(self.min_rad), self.to_servo(self.max_rad)
        return min(a, b), max(a, b)


def slew_to_servo(rad_per_s):
    """Speed limit in centidegrees per second, at least 1."""
    if not (math.isfinite(rad_per_s) and rad_per_s > 0):
        raise ValueError('slew rate must be positive, got %r' % (rad_per_s,))
    return max(1, min(65535, int(round(math.degrees(rad_per_s) * 100.0))))
