# Thesis test room (section 5.2, "Testraum mit Hindernissen und ohne Fensterfront"): L-shaped, corners at different angles, window front covered and obstacles.
# The four settings share this geometry: test_room, test_room_window, test_room_obstacles,
# test_room_window_obstacles.
name: test_room_obstacles
start: [1.0, 1.2, 0.0]
wall_height: 2.6
walls:
  # outer contour from the window front's east end, counter-clockwise; slanted wall (4.5, 3.2)-(4.0, 6.0)
  - points: [[7.4, 0.0], [8.0, 0.0], [8.0, 3.2], [4.5, 3.2], [4.0, 6.0], [0.0, 6.0], [0.0, 0.0], [0.6, 0.0]]
  - points: [[0.6, 0.0], [7.4, 0.0]]   # the window front (6.8 m); covered: an opaque wall
    material: wall
obstacles:
  - {box: [2.2, 2.0, 0.6, 0.6], height: 0.6}    # cardboard box
  - {box: [6.2, 1.6, 0.5, 1.0], height: 1.0}    # cabinet
  - {circle: [1.6, 4.4, 0.25], height: 0.45}   # waste bin (above the 0.39 m lidar beam)
  - {points: [[3.0, 4.6], [3.6, 4.9], [3.3, 5.4]], height: 0.9}   # chair footprint
