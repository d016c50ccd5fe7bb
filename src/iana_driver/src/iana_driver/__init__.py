"""IANA's explorers (thesis 3.8): random driving and frontier exploration. ROS-free cores plus thin nodes."""
