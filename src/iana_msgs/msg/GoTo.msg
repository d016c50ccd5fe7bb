# User command: drive to a pose.
geometry_msgs/PoseStamped target_pose   # goal pose; header.frame_id usually "map" (m, quaternion)
