<launch>
  <!-- sim:=false: the drivers of the thesis robot, each speaking its device's real protocol:
       Kobuki base (odom, TF odom -> base_footprint, bumper/cliff/wheel-drop), RPLidar A1 (scan, frame laser)
       and the Arduino pan/tilt head. The camera drivers (wide V4L2 camera, D-Link zoom camera) are not part
       of the workspace yet (their issue is open), so nothing is started in their place. -->
  <arg name="kobuki_port" default="/dev/kobuki"/>
  <arg name="rplidar_port" default="/dev/rplidar"/>
  <arg name="pan_tilt_driver" default="arduino"/>
  <arg name="arduino_port" default="/dev/arduino"/>
  <include file="$(find iana_kobuki)/launch/kobuki.launch">
    <arg name="device_port" value="$(arg kobuki_port)"/>
  </include>
  <include file="$(find iana_rplidar)/launch/rplidar.launch">
    <arg name="serial_port" value="$(arg rplidar_port)"/>
  </include>
  <include file="$(find iana_camera_pan_tilt)/launch/pan_tilt.launch">
    <arg name="driver" value="$(arg pan_tilt_driver)"/>
    <arg name="serial_port" value="$(arg arduino_port)"/>
  </include>
</launch>
