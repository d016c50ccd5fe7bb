<!-- Serial driver of the camera pan/tilt head (real Arduino). -->
<launch>
  <arg name="serial_port" default="/dev/arduino" doc="device of the Arduino Uno (udev symlink)"/>
  <arg name="publish_joint_states" default="true" doc="false when servo_pulse_follower publishes them (firmware_sim)"/>
  <node pkg="iana_camera_pan_tilt" type="arduino_controller" name="arduino_controller" output="screen" respawn="true">
    <rosparam command="load" file="$(find iana_camera_pan_tilt)/config/arduino_controller.yaml"/>
    <param name="serial_port" value="$(arg serial_port)"/>
    <param name="publish_joint_states" value="$(arg publish_joint_states)"/>
  </node>
</launch>
