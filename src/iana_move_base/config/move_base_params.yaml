# move_base itself: loop rates, patience, recoveries, safety timeouts.
robot_base_frame: base_footprint
controller_frequency: 10.0   # [Hz] turtlebot 5.0; 10 Hz halves the reaction time to a person stepping in front
planner_frequency: 1.0       # [Hz] re-plan while driving (turtlebot), so new obstacles in the global costmap count
controller_patience: 3.0     # [s] no valid velocity for this long starts the recoveries (turtlebot)
planner_patience: 5.0        # [s] no valid plan for this long starts the recoveries (turtlebot)
oscillation_timeout: 10.0    # [s] less than oscillation_distance of motion in this time counts as stuck (turtlebot)
oscillation_distance: 0.2    # [m] turtlebot
# A goal that cannot be reached even in the map without any sensed obstacle (outside, in a wall, in a closed
# room) is aborted at once with the reason: recoveries only clear sensed obstacles and cannot change that.
abort_if_unreachable_in_map: true
recovery_behavior_enabled: true   # conservative reset, rotate, aggressive reset, rotate (move_base order)
clearing_rotation_allowed: true
conservative_reset_dist: 3.0      # [m] move_base default: keep sensed obstacles within a 3 m square
aggressive_reset_dist: 0.8        # [m] 4 x circumscribed radius (move_base's rule with IANA's 0.2 m)
rotate_recovery:
  max_vel_theta: 1.0              # [rad/s] rotate_recovery default
  min_in_place_vel_theta: 0.4     # [rad/s] rotate_recovery default
  acc_lim_theta: 2.0              # [rad/s^2] as DWA
scan_timeout: 0.5          # [s] 3.5 scans of the 7 Hz RPLidar missing: the robot is blind, stop
scan_abort_timeout: 10.0   # [s] the lidar stayed silent: abort the goal
map_timeout: 30.0          # [s] a goal waits this long for the first map before it is aborted
tf_timeout: 5.0            # [s] no robot pose from TF for this long aborts the goal
# Short-horizon tracking of scan clusters (walking people) for the local planner, see DWAPlannerROS/mover_*.
moving_obstacles:
  enabled: true
  cluster_gap: 0.15          # [m] consecutive echoes closer than this form one cluster
  max_cluster_extent: 0.9    # [m] larger clusters are walls or furniture (a person is 0.4-0.6 m)
  max_range: 5.0             # [m] farther, 1 deg beams are 9 cm apart and bodies break up or merge with walls
  max_speed: 2.0             # [m/s] association gate (a brisk walk is 1.5 m/s)
  history: 0.8               # [s] centroids the velocity is fitted over (6 scans at 7 Hz)
  min_speed: 0.3             # [m/s] slower tracks are static: centroid jitter of boxes seen from a moving robot
  max_missing: 0.5           # [s] a track unseen for longer is dropped
  # [s] ... unless the scan cannot see where it should be (the 40 deg dead angle behind the robot, occlusion):
  # then it is predicted on this long. A person overtaking the robot walks into the dead angle.
  max_coast: 2.0
  # [s] ... and this long while no echo at all lies in its direction (the dead angle; a nearer echo, i.e. an
  # occlusion, keeps max_coast). A walker faster than the robot, in its lane behind it, stays in the dead angle
  # until he catches up: imvs_office (session 7) 7.7 s, forgotten after 2 s, walked into the robot's back.
  max_coast_blind: 6.0
  min_radius: 0.2            # [m] a person seen from one side shows only part of the body
  # [m] an echo this close to a wall or object of the map (the local costmap's map prior) is "on the map"; a
  # cluster with map_fraction of its echoes on the map is never a mover. Seen from a moving robot a door jamb or
  # a wall's end shows a changing part of itself and its centroid wandered at up to 0.5 m/s: the robot waited
  # for and yielded to walls (the people-free test room: 9 waits and 15 yields in 15 goals). 0 disables it. Larger
  # than the localization error (SLAM: <= 0.08 m), smaller than the gap between a wall and a person walking by.
  map_gate: 0.12
  map_fraction: 0.5
  # [s] while every free arc meets a walking person the robot stands and waits (no recoveries: a rotate
  # recovery would turn it in the person's way); after this long the normal patience/recoveries take over.
  wait_timeout: 20.0

bumper:
  mark_distance: 0.03   # [m] beyond robot_radius: a pressed bumper's obstacle is marked at 0.21 m from the centre
  # [m] a contact point within a tracked mover's radius + this is that mover (a person walked into the robot) and is
  # not marked: a person's touch would otherwise close a door or corridor to later goals for keep_time (120 s).
  # The mover's centroid is its visible arc, within its radius of the contact; the side marks are 7 cm off the middle.
  mover_margin: 0.15
  # [m] a contact point with a laser echo this close is not marked either: the bumper layer is for what the lidar
  # cannot see (glass, objects below its plane), and what it sees the obstacle layer has. A person stepping off from
  # a pause is no tracked mover yet; her press on the driving robot left a 120 s mark in front of it that blocked
  # every way out of a walker's lane (imvs_office, session 7). 0 disables the check.
  echo_margin: 0.1
  # [s] a press is marked only while the robot drives forward (odometry > 0.02 m/s, or a forward command within
  # this long: the simulator and the Kobuki stop the wheels at contact). Static things cannot press the front
  # bumpers of a round robot that stands, turns or backs off; a person walking into it can.
  forward_window: 0.5
