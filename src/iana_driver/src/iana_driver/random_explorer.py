"""Random Explorer (thesis 3.8.2): drive straight on, turn by a random angle when a collision is near.

Units are SI throughout (m, s, rad); the thesis' table gave the angular velocity in m/s and the angular
acceleration in deg/s^2, both slips for rad/s and rad/s^2.
"""
import math
import random
from dataclasses import dataclass

FORWARD = "forward"
ROTATE = "rotate"
BACK_OFF = "back_off"  # a bumper is pressed: reverse a little first, turning in place keeps it pressed
HALTED = "halted"     # a wheel dropped: no motion until both wheels are back on the floor


@dataclass
class RandomExplorerConfig:
    min_linear_velocity: float = 0.1       # m/s below collision_warn_threshold (thesis 4.8.1)
    medium_linear_velocity: float = 0.25   # m/s below collision_info_threshold
    max_linear_velocity: float = 0.5       # m/s otherwise
    min_angular_velocity: float = 0.1      # rad/s at the start and the last 30 deg of a turn
    max_angular_velocity: float = 1.0      # rad/s
    linear_acceleration: float = 0.2       # m/s^2 when speeding up
    linear_deceleration: float = 1.0       # m/s^2 when slowing down (Kobuki limit; see config)
    angular_acceleration: float = 0.2      # rad/s^2
    collision_info_threshold: float = 2.3  # m
    collision_warn_threshold: float = 1.3  # m
    collision_ahead_threshold: float = 0.8  # m
    slow_down_angle: float = math.radians(30.0)  # rad: va() switches to min speed this close to the target
    min_turn_angle: float = math.pi / 6.0  # rad, random turn drawn from [min, max]
    max_turn_angle: float = math.pi        # rad
    # Boxed in (every direction closer than collision_ahead_threshold, e.g. between a chair and two walls):
    # after a full turn without a clear direction, creep out at min speed with this lower threshold for
    # escape_distance. The thesis' machine would turn for ever there.
    escape_ahead_threshold: float = 0.35   # m from the lidar: 0.18 m body + 0.17 m to stop
    escape_distance: float = 0.5           # m
    # A pressed bumper stays pressed while a round robot turns against the wall (seen in the simulator),
    # so the robot first reverses this far at min_linear_velocity (past the bumper's 1 cm release gap).
    back_off_distance: float = 0.05        # m

    def validate(self):
        values = [getattr(self, k) for k in self.__dataclass_fields__]
        if not all(isinstance(v, (int, float)) and math.isfinite(v) and v >= 0 for v in values):
            raise ValueError("random explorer parameters must be finite and >= 0")
        if not (self.collision_ahead_threshold <= self.collision_warn_threshold
                <= self.collision_info_threshold):
            raise ValueError("need collision_ahead <= collision_warn <= collision_info thresholds")
        if not (self.min_linear_velocity <= self.medium_linear_velocity <= self.max_linear_velocity):
            raise ValueError("need min <= medium <= max linear velocity")
        if self.min_angular_velocity > self.max_angular_velocity or self.max_angular_velocity == 0:
            raise ValueError("need 0 < min <= max angular velocity")
        if self.min_turn_angle > self.max_turn_angle:
            raise ValueError("need min_turn_angle <= max_turn_angle")
        if self.linear_acceleration == 0 or self.angular_acceleration == 0 or self.linear_deceleration == 0:
            raise ValueError("accelerations must be > 0")


def forward_velocity(cfg, min_distance):
    """vf(r): target forward speed for the distance to the closest obstacle ahead (m)."""
    if min_distance >= cfg.collision_info_threshold:
        return cfg.max_linear_velocity
    if min_distance >= cfg.collision_warn_threshold:
        return cfg.medium_linear_velocity
    if min_distance >= cfg.collision_ahead_threshold:
        return cfg.min_linear_velocity
    return 0.0


def angular_velocity(cfg, remaining_angle):
    """va(r, a): target turn speed (rad/s, >= 0) for the angle still to turn (rad)."""
    return cfg.min_angular_velocity if abs(remaining_angle) < cfg.slow_down_angle else cfg.max_angular_velocity


def _ramp(current, target, up, down, dt):
    """Move current toward target by at most up*dt (|v| growing) or down*dt (|v| shrinking)."""
    step = (up if abs(target) > abs(current) else down) * dt
    if abs(target - current) <= step:
        return target
    return current + math.copysign(step, target - current)


class RandomExplorer:
    """Forward / Rotate Random state machine; feed it sensor events, call step() at a fixed rate."""

    def __init__(self, config, rng=None):
        config.validate()
        self.cfg = config
        self.rng = rng or random.Random()
        self.state = FORWARD
        self.min_distance = math.inf    # unknown until the collision detector speaks: no obstacle seen
        self.bumpers = set()            # pressed bumper ids
        self.cliffs = set()             # sensor ids over a cliff
        self.drops = set()              # dropped wheel ids
        self.v = 0.0
        self.w = 0.0
        self.turn_target = 0.0          # rad, signed
        self.turned = 0.0               # rad, signed, so far
        self.distance_traveled = 0.0    # m, from the commanded speed
        self.turns = 0                  # number of Rotate Random entries
        self.blocked_rotation = 0.0     # rad turned since the last forward motion
        self.escape_left = 0.0          # m still to creep with escape_ahead_threshold
        self.back_off_left = 0.0        # m still to reverse

    # --- inputs -------------------------------------------------------------------------------------------
    def set_min_distance(self, distance):
        """Distance (m) to the closest obstacle ahead. NaN is rejected (returns False); -inf means touching."""
        if distance is None or math.isnan(distance):
            return False
        self.min_distance = max(0.0, distance)
        return True

    def set_bumper(self, bumper, pressed):
        (self.bumpers.add if pressed else self.bumpers.discard)(bumper)

    def set_cliff(self, sensor, cliff):
        (self.cliffs.add if cliff else self.cliffs.discard)(sensor)

    def set_wheel_drop(self, wheel, dropped):
        (self.drops.add if dropped else self.drops.discard)(wheel)

    # --- predicates of thesis 3.8.2.1.3 -----------------------------------------------------------------------
    def collision_imminent(self):
        """ci(r); with the lower threshold while escaping."""
        limit = self.cfg.escape_ahead_threshold if self.escape_left > 0 else self.cfg.collision_ahead_threshold
        return self.min_distance <= limit

    def collision(self):
        """c(r): any bumper, cliff or wheel-drop flag."""
        return bool(self.bumpers or self.cliffs or self.drops)

    # --- state machine ------------------------------------------------------------------------------------------
    def _start_turn(self):
        angle = self.rng.uniform(self.cfg.min_turn_angle, self.cfg.max_turn_angle)
        self.turn_target = angle if self.rng.random() < 0.5 else -angle
        self.turned = 0.0
        self.state = ROTATE
        self.turns += 1

    def step(self, dt, yaw_change=None):
        """Advance by dt seconds; yaw_change (rad) is the measured turn since the last step (odometry), or
        None to integrate the commanded rate. Returns (linear m/s, angular rad/s)."""
        if not (dt > 0 and math.isfinite(dt)):
            return self.v, self.w
        cfg = self.cfg
        if self.drops:
            # A dropped wheel means the robot is lifted or fell: any motion is unsafe.
            self.state, self.v, self.w = HALTED, 0.0, 0.0
            return self.v, self.w
        if self.state == HALTED:
            self._start_turn()
        if self.state == BACK_OFF:
            if self.back_off_left > 0.0 and not self.cliffs:
                self.v, self.w = -cfg.min_linear_velocity, 0.0
                self.back_off_left -= cfg.min_linear_velocity * dt
                return self.v, self.w
            self.v = 0.0
            self._start_turn()
        if self.state == FORWARD:
            if self.bumpers and not self.cliffs:
                self.v = 0.0
                self.state, self.back_off_left = BACK_OFF, cfg.back_off_distance
                return self.step(dt, yaw_change)
            if self.collision() or self.collision_imminent():
                # Stop at once (the brake, not the ramp): the bumper already touched or the cliff is here.
                self.v = 0.0
                self._start_turn()
            else:
                target = forward_velocity(cfg, self.min_distance)
                if self.escape_left > 0:
                    target = min(cfg.min_linear_velocity, max(target, cfg.min_linear_velocity))
                self.v = _ramp(self.v, target, cfg.linear_acceleration, cfg.linear_deceleration, dt)
                self.w = 0.0
                self.distance_traveled += self.v * dt
                self.escape_left = max(0.0, self.escape_left - self.v * dt)
                if self.v > 0:
                    self.blocked_rotation = 0.0
                return self.v, self.w
        # ROTATE
        turn = yaw_change if yaw_change is not None and math.isfinite(yaw_change) else self.w * dt
        self.turned += turn
        self.blocked_rotation += abs(turn)
        remaining = self.turn_target - self.turned
        if remaining * math.copysign(1.0, self.turn_target) <= 0.0:
            self.w = 0.0
            if self.blocked_rotation >= 2.0 * math.pi and self.escape_left == 0.0 and not self.collision():
                self.escape_left = cfg.escape_distance
            if self.bumpers and not self.cliffs:
                self.state, self.back_off_left = BACK_OFF, cfg.back_off_distance
            elif self.collision() or self.collision_imminent():
                self._start_turn()
            else:
                self.state = FORWARD
            return 0.0, 0.0
        target = math.copysign(angular_velocity(cfg, remaining), self.turn_target)
        if abs(self.w) < cfg.min_angular_velocity or self.w * target < 0:
            self.w = math.copysign(cfg.min_angular_velocity, target)   # va starts at MIN_ANGULAR_VEL
        else:
            # va() drops to MIN_ANGULAR_VEL at once near the target (so the turn ends on time); speeding up ramps.
            self.w = _ramp(self.w, target, cfg.angular_acceleration, math.inf, dt)
        self.v = 0.0
        return self.v, self.w
