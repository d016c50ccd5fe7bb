# Pan/tilt head angles (REP 103: radians; 0/0 = camera looking straight ahead, horizontal).
std_msgs/Header header         # stamp of the command or of the measured state
float64 pan                    # rad, rotation about z (up); positive = camera turns left
float64 tilt                   # rad, rotation about y; positive = camera looks down (REP 103 right-hand rule)
