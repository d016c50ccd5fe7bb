# Shared by the global and the local costmap (loaded into both namespaces by launch/move_base.launch).
# Values start from turtlebot_navigation (Kobuki) and the thesis (section 4.3.1.2); deviations are argued.

robot_base_frame: base_footprint   # REP 105 base frame; its TF to the costmap frame is the robot pose
transform_tolerance: 0.3           # [s] older TF makes a scan useless for marking (costmap_2d default)

# [m] Kobuki body radius (URDF base_link cylinder). turtlebot used 0.20 with the comment "kobuki: 0.18".
robot_radius: 0.18
# [m] added to robot_radius for the inscribed radius (0.22 m). It covers the grid: a robot anywhere in a cell
# whose centre is 0.22 m from an obstacle point is still 0.22 - 0.025*sqrt(2) = 0.185 m from it.
footprint_padding: 0.04
# [m] echoes and map-prior walls closer than this to the robot's centre are dropped: the robot's own plates
# (the A1's range_min is 0.15 m) and a localization error must not put an obstacle inside the robot. It was the
# whole robot_radius: a door jamb the body had reached then vanished from the local costmap, and yield/escape
# arcs could sweep on into it. Now an obstacle 0.16-0.22 m away stays, and DWA only lets the robot move away.
footprint_clearing_radius: 0.16

obstacle_layer:
  enabled: true
  obstacle_range: 2.5    # [m] echoes closer than this mark obstacles (turtlebot); farther ones are too sparse at 1 deg
  raytrace_range: 3.0    # [m] free space is cleared along each beam up to this distance (turtlebot)
  # A beam without echo (+inf: nothing within 6 m) clears the whole raytrace_range; without this, people who
  # walked away in an open hall would stay in the costmap forever (ros-planning/navigation#808).
  inf_is_valid: true

inflation_layer:
  # Thesis: inflation_radius 0.25, cost_scaling_factor 10. With an inscribed radius of 0.20-0.22 m that leaves
  # 3-5 cm of cost gradient: the planner has no reason to keep off walls and hugs them, and DWA's obstacle
  # term sees nothing until the robot almost touches. IANA instead uses:
  # [m] cost reaches 0 at 0.55 m from an obstacle: a 1 m door (0.5 m to each jamb) is still cheap in the
  # middle, while corridors and rooms get a gradient that centres the path.
  inflation_radius: 0.55
  # [1/m] cost = 252 exp(-5 (d - 0.22)): 169 at 0.30 m, 80 at 0.45 m, 48 at 0.55 m (turtlebot's 5.0).
  cost_scaling_factor: 5.0

# Obstacles the bumpers felt (mobile_base/events/bumper): glass and objects below the lidar plane, which the
# scan never shows and whose marks its ray-traced clearing would erase at once (imvs_office's glass: the robot
# pushed on against it for minutes). Marked just outside the body across the pressed bumper's arc; kept through
# the recoveries' clearing; gone with move_base/clear_costmaps.
bumper_layer:
  enabled: true
  keep_time: 120.0   # [s] then forgotten: a person who bumped the robot must not block the place for good

static_layer:
  map_topic: map             # nav_msgs/OccupancyGrid from SLAM (latched)
  lethal_cost_threshold: 65  # [% occupancy] map_server's occupied_thresh 0.65
