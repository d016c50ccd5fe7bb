# collision_detector: distance to the closest obstacle ahead (thesis 3.7, RPLidar variant).

# [rad] full opening of the frontal sector, centred on base_link +x. pi/4 = the thesis' 45 deg: at 0.45 m
# it spans +-0.19 m, just the Kobuki's width (radius 0.18 m), so walls beside the robot do not count.
sector_width: 0.785398

# Frame the sector is centred in (REP 105 body frame).
base_frame: base_link

# [rad] yaw of the scan frame in base_frame. Left unset on purpose: the node then reads it once from TF
# (the URDF mounts the lidar at pi). Set it only for a sensor without a TF frame.
# sensor_yaw: 3.14159265

# [beams] limited-FOV depth sensors only (Kinect One / ZED, thesis 3.7.2): when this many sector beams read
# below range_min the object is inside the sensor's blind zone and 0 m is published. 0 = off, right for
# the 360 deg lidar, whose short readings are dropouts.
too_close_min_count: 0
