# arduino_controller: serial driver of the pan/tilt head. Loaded by launch/arduino_controller.launch.
serial_port: /dev/arduino       # udev symlink for the Uno (the thesis used /dev/ttyACM0, which changes with plug order)
serial_baudrate: 115200         # baud; the firmware's fixed rate (thesis: 9600, too slow for 10 Hz state reports plus commands)
init_timeout_sec: 5.0           # s to wait for the first answer after opening; the Uno resets and its bootloader takes ~1.5 s
write_timeout_sec: 3.0          # s, pyserial write timeout (thesis value)
read_timeout_sec: 1.0           # s to wait for a reply before repeating a request (thesis value)
retries: 2                      # repeats of a request after a NAK or timeout before the link counts as lost
reconnect_period_sec: 1.0       # s between attempts to reopen a missing or unplugged device
keepalive_period_sec: 0.3       # s; a GET_STATE at least this often keeps the firmware watchdog (1 s) quiet
firmware_watchdog_ms: 1000      # ms of host silence after which the firmware holds position and reports
report_period_ms: 100           # ms between the firmware's state reports (10 Hz joint_states)
slew_rate: 1.745                # rad/s (100 deg/s, the speed of the original sketch); the firmware enforces it
pan_min: -1.5708                # rad, REP 103 (positive = left); servo travel is +-pi/2 around the centre
pan_max: 1.5708                 # rad
tilt_min: -0.7854               # rad (positive = down); +-45 deg is a conservative range until the real head's stops are measured
tilt_max: 0.7854                # rad; faces of standing and sitting people need far less than 45 deg
pan_direction: 1                # +1: servo angle grows with the joint angle; -1 if the servo is mounted the other way
tilt_direction: 1               # same for tilt
initial_pan: 0.0                # rad, pose commanded after connecting (straight ahead; thesis: 90 deg servo)
initial_tilt: 0.0               # rad (level; thesis: 90 deg servo)
publish_joint_states: true      # false only when servo_pulse_follower derives joint_states from simulated pulses (firmware_sim.launch)
