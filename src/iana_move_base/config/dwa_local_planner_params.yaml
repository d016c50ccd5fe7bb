# DWA local planner (DWAPlannerROS namespace, names as dwa_local_planner). Starting point: turtlebot_navigation.
DWAPlannerROS:
  max_vel_x: 0.5               # [m/s] turtlebot's cap; the Kobuki does 0.7, but 0.5 keeps stopping distance short indoors
  min_vel_x: 0.0               # [m/s] no reversing while driving: the lidar's dead angle is behind the robot (evade_vel_x below)
  max_vel_theta: 2.0           # [rad/s] turtlebot's 5.0 exceeds the Kobuki's 3.14; 2.0 keeps arcs smooth
  min_in_place_vel_theta: 0.4  # [rad/s] turtlebot min_rot_vel: slower in-place turns stall on the Kobuki
  acc_lim_x: 1.0               # [m/s^2] turtlebot / Kobuki
  acc_lim_theta: 2.0           # [rad/s^2] turtlebot
  sim_time: 1.5                # [s] turtlebot 1.0 is too short to see a wall 0.5 m ahead at full speed in time
  sim_granularity: 0.025       # [m] collision check spacing: half a cell
  vx_samples: 6                # turtlebot
  vth_samples: 20              # turtlebot (vtheta_samples)
  # Scores per metre (dwa_local_planner multiplies its biases by the resolution and measures in cells, so
  # turtlebot's 64 / 24 are per metre too). The path bias is halved to 32: IANA's global plan is already
  # smoothed and kept off walls, so DWA may round its corners instead of tracking it tightly.
  path_distance_bias: 32.0
  goal_distance_bias: 24.0
  occdist_scale: 0.02          # per cost unit: a trajectory through cost 150 pays as much as 0.1 m off the path
  forward_point_distance: 0.325  # [m] turtlebot: scoring the goal distance ahead of the robot rewards facing the path
  xy_goal_tolerance: 0.05      # [m] issue target <= 0.10 m (thesis 0.15 plus odometry error measured up to 0.24 m)
  yaw_goal_tolerance: 0.15     # [rad] turtlebot 0.3 (17 deg) is visibly crooked; 0.15 = 8.6 deg
  trans_stopped_vel: 0.05      # [m/s] below this the robot counts as stopped before turning to the goal yaw
  rot_stopped_vel: 0.1         # [rad/s] success is declared only once the in-place turn inside yaw_goal_tolerance is
                               # slower than this (ROS dwa's default): declared while turning, 3 session-7 goals ended 0.19-0.22 rad off
  # Walking people (moving_obstacles tracker below): an arc that meets a mover's predicted disc within sim_time
  # is rejected; the arc's end pays mover_scale per metre of gap below mover_comfort to the mover's lane (where it
  # walks within mover_horizon). The simulator's people, like many real ones, never give way: a robot that only
  # avoids the time-coincident contact slows down in the lane and is walked into (gtest
  # DwaWithPredictionGivesWayToAPersonWalkingTowardsTheRobot); scoring the lane makes it step aside early.
  mover_clearance: 0.10        # [m] margin between the robot's and the person's disc along an arc
  mover_horizon: 4.0           # [s] length of a mover's lane: 3.6 m at 0.9 m/s, about the lidar's tracking range
  mover_comfort: 0.6           # [m] lane gaps below this are penalised
  mover_scale: 200.0           # [1/m] >> path_distance_bias (32): stepping 0.5 m aside is cheap against a lane
  # Yielding: when a walking person's predicted path reaches the standing robot within evade_horizon and no
  # arc avoids them (or the robot is at its goal), the robot takes the motion that keeps the largest gap to them
  # over evade_horizon, backing off at up to evade_vel_x if that is what keeps clear. The people do not give way:
  # standing in a lane meant being walked into (session-3 imvs_office benchmark). Reversing is blind (dead
  # angle): it is used only here, slowly, into cells the local costmap knows to be free (map walls included).
  evade_vel_x: 0.15            # [m/s] 0 disables reversing (the robot then only turns or drives aside)
  evade_horizon: 3.0           # [s] 2.7 m at 0.9 m/s
