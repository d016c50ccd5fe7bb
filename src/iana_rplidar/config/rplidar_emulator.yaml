# rplidar_emulator parameters (private). The emulator is a test device, not part of the robot.
device_link: /tmp/iana_rplidar  # symlink to the pty slave
world: test_room                # iana_sim world (built-in name or path) whose walls are scanned
pose: []                        # [x m, y m, yaw rad] of base_footprint; empty = the world's start pose
rate: 5.5                       # Hz, revolutions per second (A1 typical 5.5)
seed: 0                         # noise and jitter seed
noise_fraction: 0.005           # range noise, 1 sigma as a fraction of the range
follow_pose_topic: ''           # PoseStamped relative to the world start (kobuki_emulator/ground_truth/pose); '' = fixed pose
