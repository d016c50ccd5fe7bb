# SLAM's pose-graph nodes (key scans) at their poses after the latest optimisation (latched).
std_msgs/Header header         # frame_id "map"; stamp of the newest scan used
uint32[] ids                   # node ids, stable while the map lives (a SLAM reset starts again at 0)
time[] stamps                  # scan time of each node
geometry_msgs/Pose[] poses     # m, robot (base_footprint) pose of each node in header.frame_id
