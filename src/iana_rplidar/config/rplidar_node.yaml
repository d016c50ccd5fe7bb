# rplidar_node parameters (private). Names and meanings follow rplidar_ros (node.cpp, rplidar_a1.launch).
serial_port: /dev/rplidar       # CP210x USB-UART of the A1 dev kit (udev symlink)
serial_baudrate: 115200         # baud, RPLidar A1 (data sheet; rplidar_a1.launch)
frame_id: laser                 # URDF frame; the 180 deg mount is in the URDF's base_link -> laser joint
angle_compensate: true          # fixed 1-degree slots from -pi to +pi, as rplidar_a1.launch sets it
inverted: false                 # true for a lidar mounted upside down (mirrors the angle order)
range_max: 12.0                 # m, A1 Standard scan mode's max distance
stall_timeout: 1.0              # s without a measurement = stalled motor / protection stop: restart the scan
retry_period: 1.0               # s between attempts to reopen a missing device or to restart
min_nodes_per_revolution: 100   # nodes; fewer = an interrupted revolution, dropped (A1: ~290-360 per turn)
