# rplidar_emulator parameters (private). The emulator is a test device, not part of the robot.
device_link: /tmp/iana_rplidar  # symlink to the pty slave
world: test_room                # iana_sim world (built-in name or path) whose walls are scanned
pose: []                        # [x m, y m, yaw rad] of base_footprint; empty = the world's start pose
rate: 5.5                       # Hz, revolutions per second (A1 typical 5.5)
seed: 0                         # noise and jitter seed
noise_fraction: 0.005           # range noise, 1 sigma as a fraction of the range
follow_pose_topic: ''           # PoseStamped relative to the world start (kobuki_emulator/ground_truth/pose); '' = fixed pose
# The sensor model of iana_sim's lidar (simulator.yaml lidar:), so that the emulated path sees what the
# simulated one sees; the driver's own range_max (12 m, A1M8) only cuts the LaserScan.
range_max: 6.0                  # m, iana_sim's A1 range (white targets); farther walls give no return
dead_angle_center: 3.1416       # rad in the base frame: behind the robot, where the mount column stands
dead_angle_width: 0.698         # rad (40 deg) shadowed by that column: no return there
dropout_probability: 0.005      # fraction of samples without a return (dark or shiny spots)
