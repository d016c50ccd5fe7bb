# User command: drive around randomly (thesis' Random Explorer) until a deadline.
time until                     # ROS time at which random driving stops; 0 = until cancelled
