<!-- Serial driver of the camera pan/tilt head (real Arduino). -->
<launch>
  <arg name="serial_port" default="/dev/arduino" doc="device of the Arduino Uno (udev symlink)"/>
  <node pkg="iana_camera_pan_tilt" type="arduino_controller" name="arduino_controller" output="screen" respawn="true">
    <rosparam command="load" file="$(find iana_camera_pan_tilt)/config/arduino_controller.yaml"/>
    <param name="serial_port" value="$(arg serial_port)"/>
  </node>
</launch>
