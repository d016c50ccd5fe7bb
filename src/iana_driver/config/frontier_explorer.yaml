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
off_map_duration: 5.0            # s of random driving when the robot stands on unknown/occupied cells (about 1 m gets
                                 # it back onto the map; both random-explorer contacts of lab_ipa and houseexpo_4fe5 on
                                 # fdfa01e came 11-13 s into such drives when they lasted random_duration)
max_random_fallbacks: 3          # consecutive fallbacks with frontiers left before the goal fails as STUCK
selection:
  strategy: cost                 # cost | nearest (thesis "closest") | random (thesis "random", size-weighted)
  distance_weight: 1.0           # per m of BFS path
  gain_weight: 0.5               # per m of frontier length: 2 m of frontier are worth 1 m of detour
  heading_weight: 0.3            # per rad of turn: a goal behind costs ~1 m extra
  hysteresis_bonus: 1.0          # the current goal must be beaten by 1 m-equivalent to switch
  same_goal_radius: 0.5          # m: a goal this close to the current one counts as the same
  window_penalty: 10.0           # added to a window frontier's cost (window_* below): rooms within 10 m first;
                                 # the strips behind desks at imvs_office's glass took 130-276 s of 900 s
  start_weight: 0.0              # per m of the goal's distance from the start (0: off). 0.5 finished imvs_office's
                                 # rooms next to the start first (4 of 7 runs had left 1-3 of them for the end, 74-87 %)
                                 # but then ran out of time before the two farthest rooms: 81.2 % (one run, session 5)
  room_bonus: 3.0                # taken off a frontier whose goal lies in the robot's room (door_clearance): a room
                                 # entered is finished before a corridor frontier up to 3 m nearer; imvs_office left
                                 # corners of entered rooms for the end of most session-7 runs. Not for window
                                 # frontiers (with it, one run spent 90 s and 2 bumper presses at a room's south glass)
  window_approach_penalty: 3.0   # per m of a window goal's straight line from the robot that runs within
                                 # glass_approach_distance of the unknown (the glass): window goals one after another
                                 # along imvs_office's south glass took the robot through the desk-to-glass strips and
                                 # into the glass (6 of 9 contacts of one session-8 run); the next one is reached from
                                 # elsewhere instead (0: off)
complete_confirmations: 5       # updates (1 s each) without a frontier before COMPLETE: spans two 2 s SLAM map updates
max_goal_failures: 2             # failures of one goal area (blacklist_radius) before it is given up for the run
max_goal_cost: 99                # move_base global costmap value (0..100): 99 inscribed, 100 lethal; no goal there
goal_search: 0.8                 # m a goal may move away from its frontier to leave move_base's inscribed zone
                                 # or the clearance zones below (a narrow gap's frontier gets a goal beside it)
goal_unknown_clearance: 0.3      # m from a goal to the nearest unknown cell: the 0.18 m body stays on known cells
                                 # (behind glass the unknown begins at the window, which no map holds); 0.6 m (with
                                 # gain_weight 1.5) lost a doorway in houseexpo_4fe5 (77 % instead of 97 %)
window_unknown_clearance: 0.6     # m, the same for a window frontier's goal (the unknown there is the glass, in no map or
                                 # costmap): goals 0.3 m from it put the robot's front against imvs_office's south glass
                                 # (6 of 16 contacts in session 6's three runs); no cell that far within goal_search: the
                                 # window frontier is dropped (outside lies nothing to map)
goal_clearance: 0.35             # m from a goal to the nearest occupied cell: no goals in gaps the robot barely fits
                                 # (0.6 m desk-to-window strip: minutes of oscillating and bumping there)
stuck_timeout: 30.0              # s within stuck_radius while driving to goals -> random escape drive (thesis 3.8.4)
stuck_radius: 0.3                # m: less than one robot diameter of movement counts as standing still
max_escapes: 20                  # escape drives in a row without reaching a goal before STUCK (~15 min of trying:
                                 # in the benchmarks move_base got the robot out of doorways after up to 230 s)
seen_range: 3.0                  # m: a frontier cell seen_views past poses looked at over free cells this close,
                                 # and still unknown, gave no lidar return (glass, drop): no frontier (A1: 6 m)
seen_views: 6                    # poses (0.25 m apart): SLAM needs ~4 beams through a cell to call it free and
                                 # adds a scan per 0.2 m of travel, so one standing pose proves nothing
seen_delay: 4.0                  # s a pose (or a reached goal, before it counts as visited) must be old: two 2 s SLAM
                                 # map updates
trail_spacing: 0.25              # m between remembered poses (about SLAM's 0.2 m keyframe distance)
goal_reached_radius: 0.4         # m: this close to a frontier goal counts as reached; move_base's 5 cm / 0.15 rad
                                 # goal tolerance cost several seconds of creeping and turning per goal
window_margin: 1.2               # m from the bounding box of the occupied cells: a frontier there may look outside
window_radius: 1.5               # m around the frontier's centroid in which the unknown inside that box is counted
window_room_area: 3.0            # m^2: less unknown than this there -> window (glass, desk strip); offline on three
                                 # imvs_office final maps: window front 1.3-2.9 m^2, rooms seen through doors 3.0-3.6
bump_escape_duration: 4.0        # s of random driving (it backs off first) after a bumper press on the way to a goal;
                                 # the goal fails (max_goal_failures in one area: given up). move_base ignores the
                                 # bumper and pushed into imvs_office's glass for 30 s at a time (150-250 s stuck)
look_around_growth: 0.5          # m^2 the map must grow by when a goal chosen within 2 goal_reached_radius is reached;
                                 # less, and it is not visited but answered by a look-around drive (once per place):
                                 # lab_ipa ended "complete" at 8.4 % after 11 s (goal 0.13 m from a standing start)
look_around_duration: 4.0        # s of random driving for it (SLAM adds scans per 0.2 m / 5 deg of motion)
last_look: true                  # before COMPLETE, frontiers the seen-through rule hid get one visit each: a door into
                                 # a room deeper than the A1's 6 m gives no return like glass (houseexpo_4fe5 "complete"
                                 # at 57 %, the west door's frontier cut from 1.85 m to 0.30 m by the rule); then each
                                 # visited frontier that is no window gets one probe: a goal on the cell next to it
                                 # (costmap only, no clearances), reached within probe_reached_radius, then a
                                 # look-around drive (the random explorer goes straight on first: into the doorway)
door_clearance: 0.65             # m: gaps narrower than 1.3 m between occupied cells are doors that split the free space
                                 # into rooms (room_bonus); offline on a session-7 imvs_office map: 10 rooms + the
                                 # corridor (two rooms with wider openings join it); 0.55 joined every room through its door
glass_approach_distance: 0.9     # m from the solid unknown (selection/window_approach_penalty): window goals keep 0.6 m
                                 # (window_unknown_clearance), so a line between two of them along the glass lies within
resume_memory: 600.0             # s: an exploration preempted (the controller reads a door sign) and resumed within
                                 # this time keeps its visited/given-up areas and viewpoints (full-stack run 7: 25
                                 # restarts, each revisiting the window frontiers); 0: always start afresh
probe_reached_radius: 0.15       # m (houseexpo: the west door's frontier was visited from a goal 0.4 m before it)
