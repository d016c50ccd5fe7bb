# door_sign_mapper: loaded into the node's private namespace by launch/door_sign_mapper.launch.
labels_path: ''                # JSON, written atomically; '' = $ROS_HOME/iana_door_signs.json. Put it next to the saved map
map_frame: map                 # used until the first map message brings its own frame_id
min_confidence: 0.5            # 0..1; texts below are ignored (same cut as the reader)
tf_timeout_sec: 0.3            # s to wait for map -> zoom_camera_optical_frame at the image stamp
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
fusion:
  association_radius: 0.6      # m; sightings closer to a sign are that sign (doors are >= 0.9 m apart)
  min_sightings: 2             # readings before a sign becomes labels (one misreading is not a label)
  min_line_support: 0.5        # share of a sign's sightings a name line needs to be kept
