# camera_relay parameters (private): the simulator's wide camera onto wide_camera/* in emulate mode.
max_pending: 4     # frames; unmatched image or camera_info halves kept waiting for their partner (the two
                   # topics arrive in either order, normally within one frame); older ones are dropped
