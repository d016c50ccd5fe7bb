# kobuki_node parameters (private). Defaults follow kobuki_node's param/base.yaml and kobuki_driver.
device_port: /dev/kobuki        # serial device of the Kobuki's FTDI converter (udev symlink)
odom_frame: odom                # REP 105
base_frame: base_footprint      # REP 105; the URDF hangs base_link below it
publish_tf: true                # this node is the only publisher of odom -> base_footprint with sim:=false
use_imu_heading: true           # heading from the factory-calibrated gyro, as kobuki_node does by default
cmd_vel_timeout: 0.6            # s, kobuki_node's default: stop when velocity commands stop arriving
feedback_timeout: 0.5           # s, no valid feedback (50 Hz) for this long = link lost, reopen the port
reconnect_period: 1.0           # s, between attempts to reopen a vanished device
max_linear_velocity: 0.7        # m/s, Kobuki specification
max_angular_velocity: 3.1416    # rad/s, Kobuki specification (180 deg/s)
acceleration_limiter: false     # kobuki_node's default (kobuki_ros.cpp; notes hardware-protocols.md): off. move_base's
                                # DWA plans with acc_lim_x 1.0 m/s^2, as fast as the simulated base accelerates;
                                # true applies kobuki_driver's limits below, a slower ramp than the planner assumes
linear_acceleration: 0.5        # m/s^2, kobuki_driver's acceleration limiter
linear_deceleration: 0.6        # m/s^2, same source; braking may be a little harder than speeding up
angular_acceleration: 3.5       # rad/s^2, same source
angular_deceleration: 4.2       # rad/s^2, same source
pose_variance: [0.1, 0.1, 0.05] # m^2, m^2, rad^2: kobuki_node's odom covariance (x, y, yaw with gyro)
