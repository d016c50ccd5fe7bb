# slam_node parameters (loaded by launch/slam.launch). The same SLAM defaults are used by
# slam_offline on the benchmark logs; see docs/benchmarks.md.
mode: mapping                 # mapping | localization (localization needs map_file)
map_frame: map                # REP 105
odom_frame: odom
base_frame: base_footprint    # architecture.md: odometry publishes odom -> base_footprint
tf_publish_rate: 30.0         # Hz; map -> odom from a timer, independent of scan matching (>= 20 required)
transform_tolerance: 0.1      # s; map -> odom is stamped this far ahead, as gmapping/amcl do
map_update_interval: 2.0      # s; rebuilding the map costs O(nodes); 2 s keeps CPU low on big maps
tf_wait_timeout: 0.1          # s; how long a scan waits for odom -> base TF at its stamp
tf_max_lag: 0.2               # s; after that wait, odometry up to this much older/newer is used instead of dropping
time_jump_tolerance: 1.0      # s; a scan older than the last by more resets SLAM (bag loop)
max_queued_scans: 3           # scans waiting for the matcher; older ones are dropped if it falls behind
# map_save_prefix defaults to $ROS_HOME/iana_map (writes iana_map.pgm + iana_map.yaml)

# Scan preprocessing
min_range: 0.1                # m; closer returns are the robot itself
max_range: 30.0               # m; farther returns are sparse and noisy (RPLidar A1 reaches 12 m)
voxel_size: 0.05              # m; one point per voxel bounds the matcher cost

# Mapping
resolution: 0.05              # m per cell of the submaps and the published map
map_hit_probability: 0.7      # P(occupied | return in the cell), in (0.5, 1); only the published map, never matching
map_miss_probability: 0.4     # P(occupied | beam passed through), in (0, 0.5). 0.3 (a cell is a wall only where returns
                              # outnumber pass-throughs) mapped 0.5 % more of imvs_office but lost 13 % of its true wall
                              # cells (docs/benchmarks.md, session 7); bad values: logged error and these defaults
no_return_ray_length: 3.0     # m a beam without a return (+inf or >= range_max: glass, a room deeper than the lidar's
                              # 6 m) clears the map's cells, clipped to the convex hull of the occupied cells so no free
                              # space appears outside the walls seen; GMapping's maxUrange / Cartographer's
                              # missing_data_ray_length (5 m) do the same without the clip. 0 = off. imvs_office offline:
                              # 93.5 -> 96.5 % truth free mapped free (the facade band behind the south glass)
no_return_hull_margin: 0.5    # m: those rays stop this far inside the hull (edges moved inwards), so a band along the
                              # outermost walls stays as the returns left it: move_base plans only over known cells and
                              # routed the robot through a 0.55 m desk-to-glass strip into the glass with 0.025 m
                              # (imvs_office, session 7). Offline: 95.7 % (0.3 m: 96.3 %, 0.7 m: 95.2 %)
keyframe_distance: 0.2        # m of travel before a scan becomes a graph node
keyframe_angle: 0.087         # rad (5 deg) of rotation before a scan becomes a graph node
submap_nodes: 25              # nodes per half submap (each submap holds 2x, two overlap)
loop_max_distance: 12.0       # m; submaps whose centre is farther are not searched for closures
loop_linear_window: 3.0       # m half-width of the loop-closure search
loop_angular_window: 0.35     # rad (20 deg) half-width of the loop-closure search
loop_min_score: 0.60          # mean match value a closure needs; lower admits look-alike places

# Localization
relocalize_linear_window: 2.0   # m half-width searched around a slam/relocalize guess
relocalize_angular_window: 0.6  # rad (35 deg) half-width
relocalize_min_score: 0.5       # below this the guess is kept and a warning logged
tracking_min_score: 0.35        # below this a scan is not trusted and odometry carries the pose
