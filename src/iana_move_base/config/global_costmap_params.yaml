# Global costmap: the SLAM map plus what the lidar sees now, in the map frame; the global planner uses it.
global_costmap:
  global_frame: map          # REP 105: SLAM's fixed frame
  static_map: true           # size, origin and resolution come from the map topic
  rolling_window: false
  track_unknown_space: true  # unknown stays unknown (255), so frontier goals can be told from free space
  publish_frequency: 0.5     # [Hz] OccupancyGrid on move_base/global_costmap/costmap (turtlebot); for rviz only
