# random_explorer_node (thesis 3.8.2, defaults of 4.8.1; SI units: the thesis' m/s and deg/s^2 for the
# angular terms were slips for rad/s and rad/s^2).
rate: 10.0                       # Hz; the thesis' loop rate, 2.5x the collision detector's 7 Hz lidar
min_linear_velocity: 0.1         # m/s below collision_warn_threshold
medium_linear_velocity: 0.25     # m/s below collision_info_threshold
max_linear_velocity: 0.5         # m/s in open space (Kobuki allows 0.7)
min_angular_velocity: 0.1        # rad/s at the start and in the last slow_down_angle of a turn
max_angular_velocity: 1.0        # rad/s
linear_acceleration: 0.2         # m/s^2 when speeding up: smooth start (thesis)
linear_deceleration: 1.0         # m/s^2 when slowing down: the Kobuki's limit, so the thresholds hold
angular_acceleration: 0.2        # rad/s^2
collision_info_threshold: 2.3    # m: slow to medium speed
collision_warn_threshold: 1.3    # m: slow to min speed
collision_ahead_threshold: 0.8   # m: stop and turn (RPLidar-tuned in the thesis; > 0.15 m range_min)
slow_down_angle: 0.5236          # rad (30 deg): va() switches to min_angular_velocity
min_turn_angle: 0.5236           # rad (30 deg): random turn drawn from [min, max] (thesis code)
max_turn_angle: 3.1416           # rad (180 deg)
halt_abort_time: 5.0             # s with a dropped wheel before the goal is aborted as STUCK
escape_ahead_threshold: 0.35     # m: boxed in after a full turn -> creep with this threshold (0.18 m body + 0.17 m)
escape_distance: 0.5             # m crept before the normal threshold applies again
back_off_distance: 0.05          # m reversed at min speed when a bumper is pressed (turning keeps it pressed)
