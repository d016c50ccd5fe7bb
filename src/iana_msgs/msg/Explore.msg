# User command: explore the unknown parts of the map with the frontier explorer until a deadline.
time until                     # wall/ROS time at which exploring stops; 0 = until no frontier is left
