# Thesis test room (section 5.2, "Testraum"): L-shaped, corners at different angles, with the window front, no obstacles.
# The four settings share this geometry: test_room, test_room_window, test_room_obstacles,
# test_room_window_obstacles.
name: test_room_window
start: [1.0, 1.2, 0.0]
wall_height: 2.6
walls:
  # outer contour from the window front's east end, counter-clockwise; slanted wall (4.5, 3.2)-(4.0, 6.0)
  - points: [[7.4, 0.0], [8.0, 0.0], [8.0, 3.2], [4.5, 3.2], [4.0, 6.0], [0.0, 6.0], [0.0, 0.0], [0.6, 0.0]]
  - points: [[0.6, 0.0], [7.4, 0.0]]   # the window front (6.8 m); glass: the lidar sees through it
    material: glass
