# door_sign_mapper: loaded into the node's private namespace by launch/door_sign_mapper.launch.
labels_path: ''                # JSON, written atomically; '' = $ROS_HOME/iana_door_signs.json. Put it next to the saved map
map_frame: map                 # used until the first map message brings its own frame_id
min_confidence: 0.5            # 0..1; texts below are ignored (same cut as the reader)
tf_timeout_sec: 0.3            # s to wait for map -> zoom_camera_optical_frame at the image stamp
image_edge_margin_px: 4.0      # px; a room number this close to the image's left/right edge may be cut (`5.2H` of 5.2H12):
                               #   not placed. Runs 5-7: 11 of 27 room numbers read there wrong, 21 of 451 elsewhere
geometry:
  occupied_threshold: 65       # percent; cells at or above are walls (map_server's 0.65)
  max_range: 5.0               # m along the floor; farther signs are unreadable with the zoom lens
  step_ratio: 0.25             # ray-march step / cell size, so no one-cell wall is skipped
  wall_fit_radius: 0.35        # m; wall cells within it give the wall's direction (normal of the sign)
  min_wall_cells: 4            # fewer: no reliable wall direction, the sighting is dropped
  min_sign_height: 0.5         # m; a ray meeting the wall lower or higher hit something else
  max_sign_height: 2.5         # m
  approach_distance: 1.0       # m in front of the sign: zoom-camera reading distance (thesis: 2 m at 5.7.1)
  min_approach_distance: 0.5   # m; closer would put the robot against the wall
  robot_radius: 0.2            # m; Kobuki 0.18 m + margin: the approach pose must be free this far around
  max_edge_depth_step: 0.4     # m; rays through the room number's left/right edges must meet the wall this close to the
                               #   centre's hit: a plate on a far wall cut by a door jamb is dropped (run 6's `5.2I`)
  min_wall_span: 1.2           # m; the hit must lie on a straight wall run this long (signs hang 0.35 m beside a door on
                               #   walls of metres): run 7 placed `5.2H12` on the corridor printer's 0.8 m face; 0 = off
  wall_band: 0.1               # m either side of the fitted wall line in which a wall cell continues the run
  max_wall_gap: 0.2            # m of the wall line seen free that a run bridges (a lost cell); doors are >= 0.7 m.
                               #   Unknown cells continue a run (the wall behind furniture is never seen)
fusion:
  association_radius: 0.6      # m; sightings closer to a sign are that sign (doors are >= 0.9 m apart)
  min_sightings: 2             # readings before a sign becomes labels (one misreading is not a label)
  min_room_reads: 2            # readings of the same room number before the sign carries it (one misreading is no room)
  min_line_support: 0.5        # share of a sign's sightings a name line needs to be kept
  max_line_distance: 2.5       # m camera to sign; farther sightings vote with their room number only (lines come out as
                               #   words or garbage from 3 m on the rendered imvs_office frames, exact up to 2 m)
  max_line_view_angle_deg: 30.0  # deg off the sign's normal; same reason (exact at 20 deg, lost at 40 deg)
  settled_line_reads: 2        # a sign's lines are settled when this many sightings within those limits read lines and
                               #   each kept line was read alike this often; until then its own viewpoint is offered again
                               #   (viewpoints/max_visits): one good view often reads a line partly or not at all
  min_line_reads: 2            # a line read alike this often (within the limits) is kept below min_line_support: a view that
                               #   lost a row says nothing against it (run 6: 5.2H13 read whole twice, one line alone 3x)
  variant_similarity: 0.8      # difflib ratio; of two kept lines this alike only the more often read stays ('Kuche'/'Küche')
odom_frame: odom               # REP 105; map -> odom is SLAM's correction, watched for loop-closure jumps
base_frame: base_footprint     # odometry travel (odom -> base_footprint) tells how much a jump moves each sign
correction_rate_hz: 5.0        # Hz; samples of map -> odom (slam_node publishes it at 30 Hz); 0 = never re-place signs
correction:
  jump_translation: 0.05       # m between two samples: more is a loop closure (scan tracking moves mm per sample)
  jump_rotation: 0.02          # rad (1.1 deg) between two samples, same reason
viewpoint_interval_sec: 2.0    # s; door search on the map at most this often (slam_node rebuilds the map every 2 s)
viewpoints:
  occupied_threshold: 65       # percent; walls, as for the ray
  free_threshold: 25           # percent; known free below (map_server's 0.25)
  min_wall_length: 0.3         # m; shorter occupied runs are furniture or noise, not the wall beside a door
  max_wall_thickness: 0.45     # m; thicker blocks are furniture or clutter
  door_min_width: 0.7          # m; narrower gaps are no doors (DIN 18101 doors are 0.76 m and wider)
  door_max_width: 1.3          # m; wider gaps are corridor junctions
  min_free_gap_share: 0.5      # share of the gap known free: an unknown gap is a wall not seen yet
  sign_offset: 0.35            # m from the jamb to the sign centre along the wall (FHNW signs hang beside the door)
  reading_distance: 1.5        # m wall to base_footprint: the zoom camera (pitched 20 deg up) sees a 1.40 m sign from 1.1 m; OCR reads 1-2 m
  min_reading_distance: 1.2    # m; tried (in steps of one cell) when the preferred distance is blocked
  max_reading_distance: 2.0    # m
  robot_radius: 0.25           # m; Kobuki 0.18 m + margin to the nearest wall cell
  corridor_probe: 8.0          # m; free run measured along the wall on each side: the longer one is the corridor
  both_sides: false            # true: also the room side of each door
  done_radius: 0.5             # m; viewpoints this close to a visited one, or aiming this close to a read sign, are dropped
  max_visits: 3                # visits of a viewpoint whose sign is not settled (read once: a misreading or one frame in the
                               #   dwell time is no label; lines read once or partly); 1 = never again; the controller reads a
                               #   viewpoint at most sign_max_reads (3) times. Each retry costs a detour of ~10-40 s
  retry_after_sec: 10.0        # s after a visit before it is offered again: the controller re-reads a viewpoint only after it
                               #   has left the list, and the exploration gets on meanwhile
  door_front_depth: 0.8        # m; a gap with something across half its width or more within this depth of the wall face, on
                               #   either side, is no door: run 7 made 3 detours (~120 s) to a cabinet hiding a partition; 0 = off
