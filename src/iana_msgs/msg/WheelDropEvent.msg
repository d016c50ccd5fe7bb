# Kobuki wheel drop event (same fields and constants as kobuki_msgs/WheelDropEvent).
uint8 LEFT  = 0
uint8 RIGHT = 1

uint8 RAISED  = 0
uint8 DROPPED = 1

uint8 wheel                    # LEFT or RIGHT
uint8 state                    # RAISED or DROPPED
