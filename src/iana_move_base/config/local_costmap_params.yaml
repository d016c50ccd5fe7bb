# Local costmap: a window that moves with the robot in the odom frame, obstacles from the current scans only;
# DWA scores its trajectories on it.
local_costmap:
  global_frame: odom         # REP 105: continuous, so obstacles do not jump when SLAM corrects map -> odom
  static_map: false
  # The map's walls (global costmap's static layer, through map -> odom) are copied into the window: the lidar
  # misses glass, and a thin wall seen edge-on from a doorway has no echo while the rays along it clear it (a
  # door-jamb contact in imvs_office, gtest PriorKeepsMapWallsTheLidarDoesNotSee). The robot's own disc is kept
  # free, so a localization error cannot trap it inside a wall.
  static_prior: true
  rolling_window: true
  track_unknown_space: false # unseen cells count as free: the 360 deg lidar sees every direction each scan
  width: 4.0                 # [m] turtlebot: 4 m x 4 m, twice the 1.5 s x 0.5 m/s DWA horizon plus margin
  height: 4.0                # [m]
  resolution: 0.05           # [m/cell] same as the map
  publish_frequency: 2.0     # [Hz] OccupancyGrid on move_base/local_costmap/costmap (turtlebot)
