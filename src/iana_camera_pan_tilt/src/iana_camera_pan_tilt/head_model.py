"""A software pan/tilt head that behaves like the firmware (no ROS): same limits, same slew in
20 ms servo frames. The simulated_head node uses it when there is neither an Arduino nor the
firmware simulator, so sim and hardware honour one topic contract with the same dynamics."""
import math

FRAME_SEC = 0.02  # the firmware's 50 Hz servo frame
_FRAME_US = 20000


class HeadModel:
    """Args:
        pan, tilt: servo_mapping.AxisMapping (limits in rad).
        slew_rate: rad/s, > 0.
        initial: (pan, tilt) in rad, where the head starts (and its first goal).
    """

    def __init__(self, pan, tilt, slew_rate, initial=(0.0, 0.0)):
        if not (math.isfinite(slew_rate) and slew_rate > 0):
            raise ValueError('slew rate must be positive, got %r' % (slew_rate,))
        self._axes = (pan, tilt)
        self._step = slew_rate * FRAME_SEC
        start = tuple(a.clamp(v)[0] for a, v in zip(self._axes, initial))
        self.current = start
        self.goal = start
        self._us_in_frame = 0  # integer µs, so 25 frames of 0.02 s really make 0.5 s

    def set_goal(self, pan, tilt):
        """Clamps to the limits; NaN/inf raise ValueError. Returns True if anything was clamped."""
        (p, pc), (t, tc) = self._axes[0].clamp(pan), self._axes[1].clamp(tilt)
        self.goal = (p, t)
        return pc or tc

    @property
    def moving(self):
        return self.current != self.goal

    def advance(self, dt):
        """Runs dt seconds: one slew step per completed 20 ms frame, as the firmware does."""
        self._us_in_frame += int(round(max(dt, 0.0) * 1e6))
        while self._us_in_frame >= _FRAME_US:
            self._us_in_frame -= _FRAME_US
            self.current = tuple(c + min(max(g - c, -self._step), self._step)
                                 for c, g in zip(self.current, self.goal))
