"""People walking closed loops of waypoints with pauses; their pose is a pure function of time."""
import math


class PersonTrack:
    """Where a PersonSpec is at time t: pause at each waypoint, then walk straight to the next one."""

    def __init__(self, spec):
        self.spec = spec
        self._phases = []   # (start_time, duration, kind, data)
        t = 0.0
        points = spec.path
        for i, wp in enumerate(points):
            nxt = points[(i + 1) % len(points)]
            heading = math.atan2(nxt.y - wp.y, nxt.x - wp.x) if (nxt.x, nxt.y) != (wp.x, wp.y) else 0.0
            pause_yaw = wp.yaw if wp.yaw is not None else heading
            if wp.pause > 0.0 or len(points) == 1:
                duration = wp.pause if wp.pause > 0.0 else math.inf
                self._phases.append((t, duration, 'pause', (wp.x, wp.y, pause_yaw)))
                t += duration
            length = math.hypot(nxt.x - wp.x, nxt.y - wp.y)
            if length > 0.0:
                self._phases.append((t, length / spec.speed, 'walk', (wp.x, wp.y, nxt.x, nxt.y, heading)))
                t += length / spec.speed
        self.cycle = t

    def pose(self, t):
        """(x, y, facing_yaw, walking) at time t [s]."""
        if not math.isfinite(self.cycle) or self.cycle <= 0.0:
            x, y, yaw = self._phases[0][3][:3] if self._phases else (self.spec.path[0].x, self.spec.path[0].y, 0.0)
            return x, y, yaw, False
        t = t % self.cycle
        for start, duration, kind, data in self._phases:
            if t < start + duration:
                if kind == 'pause':
                    return data[0], data[1], data[2], False
                s = (t - start) / duration
                x0, y0, x1, y1, heading = data
                return x0 + s * (x1 - x0), y0 + s * (y1 - y0), heading, True
        last = self._phases[-1][3]
        return (last[2], last[3], last[4], True) if self._phases[-1][2] == 'walk' else (last[0], last[1], last[2], False)
