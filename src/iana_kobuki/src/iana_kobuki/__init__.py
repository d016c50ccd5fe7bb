"""IANA's Kobuki base driver: ROS-free protocol codec, odometry, smoother, emulator; thin ROS nodes."""
