"""Head angles from the servo pulses the simulated firmware really produced (no ROS).

Reads the simavr harness's pulse log ("pan|tilt <rise_us> <width_us>" lines) and turns each
width back into a joint angle with the thesis mapping (1.0-2.0 ms = 0-180 deg), so in
hardware-in-the-loop runs the head moves as the servos would, not as the firmware claims.
"""
import os
import time

from iana_camera_pan_tilt.servo_mapping import SERVO_MAX_CDEG


def width_to_cdeg(width_us):
    """Servo centidegrees for a pulse width in µs, clamped to the servo's travel."""
    return min(max((width_us - 1000.0) * 18.0, 0.0), float(SERVO_MAX_CDEG))


class PulseFollower:
    """Args: pan, tilt: servo_mapping.AxisMapping (for the direction of each servo)."""

    def __init__(self, pan, tilt):
        self._axes = {'pan': pan, 'tilt': tilt}
        self.angles = {'pan': None, 'tilt': None}
        self._rise = {'pan': None, 'tilt': None}
        self.bad_lines = 0

    def feed(self, line):
        """Returns True when this line completed a (pan, tilt) pair, i.e. a servo frame."""
        parts = line.split()
        try:
            axis, rise, width = parts[0], float(parts[1]), float(parts[2])
            mapping = self._axes[axis]
        except (IndexError, ValueError, KeyError):
            self.bad_lines += 1
            return False
        self.angles[axis] = mapping.to_joint(width_to_cdeg(width))
        self._rise[axis] = rise
        # The firmware starts both pulses of a frame at the same instant; the frame is complete
        # when the other axis has a pulse with the same rise time.
        other = 'tilt' if axis == 'pan' else 'pan'
        return self._rise[other] == rise


def follow(path, stop, poll_sec=0.005):
    """Yields lines appended to path (waits for it to appear), until stop() is true."""
    while not os.path.exists(path):
        if stop():
            return
        time.sleep(0.05)
    with open(path) as f:
        partial = ''
        while not stop():
            chunk = f.readline()
            if not chunk:
                time.sleep(poll_sec)
                continue
            partial += chunk
            if partial.endswith('\n'):
                yield partial
                partial = ''
