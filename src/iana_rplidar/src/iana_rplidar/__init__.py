"""IANA RPLidar A1 driver: ROS-free protocol codec, scan assembly, emulator; thin ROS nodes."""
