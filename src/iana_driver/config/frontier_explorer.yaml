# frontier_explorer_node (thesis 3.8.3/3.8.4, extended; see README "Selection cost").
map_frame: map                   # REP 105
base_frame: base_footprint       # robot pose = TF map -> base_footprint (not odom, unlike the thesis code)
update_period: 1.0               # s between frontier searches; SLAM publishes the map every 2 s
map_timeout: 30.0                # s without map or pose before the goal fails with NO_MAP
server_timeout: 10.0             # s to wait for move_base / the random explorer action servers
occupied_threshold: 50           # %: SLAM publishes 0/100/-1; 50 also splits probabilistic maps
robot_radius: 0.25               # m: move_base's 0.22 m inscribed radius + 3 cm, so goals are never in its lethal zone
min_frontier_size: 0.3           # m: below the Kobuki's 0.36 m width a gap shows nothing new
snap_radius: 0.3                 # m: the robot's own cell may be within robot_radius of a wall
progress_timeout: 20.0           # s without 0.2 m of progress -> blacklist (explore_lite: 30 s; move_base's two
                                 # 10 s oscillation recoveries fit, and each failed nook costs less stuck time)
progress_distance: 0.2           # m
blacklist_radius: 0.5            # m: ~ frontier_exploration's blacklist box
random_duration: 15.0            # s of random driving per fallback (thesis code: 30 s; shorter returns sooner)
max_random_fallbacks: 3          # consecutive fallbacks with frontiers left before the goal fails as STUCK
selection:
  strategy: cost                 # cost | nearest (thesis "closest") | random (thesis "random", size-weighted)
  distance_weight: 1.0           # per m of BFS path
  gain_weight: 0.5               # per m of frontier length: 2 m of frontier are worth 1 m of detour
  heading_weight: 0.3            # per rad of turn: a goal behind costs ~1 m extra
  hysteresis_bonus: 1.0          # the current goal must be beaten by 1 m-equivalent to switch
  same_goal_radius: 0.5          # m: a goal this close to the current one counts as the same
complete_confirmations: 5       # updates (1 s each) without a frontier before COMPLETE: spans two 2 s SLAM map updates
max_goal_failures: 2             # failures of one goal area (blacklist_radius) before it is given up for the run
max_goal_cost: 99                # move_base global costmap value (0..100): 99 inscribed, 100 lethal; no goal there
goal_search: 0.2                 # m a goal may move away from its frontier to leave move_base's inscribed zone
stuck_timeout: 30.0              # s within stuck_radius while driving to goals -> random escape drive (thesis 3.8.4)
stuck_radius: 0.3                # m: less than one robot diameter of movement counts as standing still
max_escapes: 20                  # escape drives in a row without reaching a goal before STUCK (~15 min of trying:
                                 # in the benchmarks move_base got the robot out of doorways after up to 230 s)
