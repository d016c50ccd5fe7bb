# Kobuki cliff sensor event (same fields and constants as kobuki_msgs/CliffEvent).
uint8 LEFT   = 0
uint8 CENTER = 1
uint8 RIGHT  = 2

uint8 FLOOR = 0
uint8 CLIFF = 1

uint8 sensor                   # LEFT, CENTER or RIGHT
uint8 state                    # FLOOR or CLIFF
uint16 bottom                  # raw ADC reading of the sensor's distance to the floor (0..4095, 12 bit)
