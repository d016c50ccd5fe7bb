<!-- The camera head: one driver for iana/camera/* and joint_states, plus the face tracker. -->
<launch>
  <arg name="driver" default="arduino"
       doc="arduino: the real Uno on serial_port; firmware_sim: the real firmware in simavr behind arduino_controller (hardware in the loop); model: simulated_head (firmware dynamics in Python); none: another node, e.g. the simulator's head, owns the topics"/>
  <arg name="serial_port" default="/dev/arduino"/>
  <arg name="tracker" default="true" doc="start the face tracker"/>
  <include file="$(find iana_camera_pan_tilt)/launch/arduino_controller.launch" if="$(eval driver == 'arduino')">
    <arg name="serial_port" value="$(arg serial_port)"/>
  </include>
  <include file="$(find iana_camera_pan_tilt)/launch/firmware_sim.launch" if="$(eval driver == 'firmware_sim')"/>
  <include file="$(find iana_camera_pan_tilt)/launch/simulated_head.launch" if="$(eval driver == 'model')"/>
  <include file="$(find iana_camera_pan_tilt)/launch/face_tracker.launch" if="$(arg tracker)"/>
</launch>
