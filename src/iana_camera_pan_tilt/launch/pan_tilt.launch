<!-- The camera head: driver (real Arduino, or its firmware in simavr) plus the face tracker.
     With the simulator (sim:=true in iana_start_up) the simulator's head replaces the driver
     unless firmware_sim is set. -->
<launch>
  <arg name="hardware" default="true" doc="true: start a driver (Arduino or firmware_sim); false: another node (the simulator head) owns the topics"/>
  <arg name="firmware_sim" default="false" doc="true: the real firmware in simavr instead of the Arduino (hardware in the loop)"/>
  <arg name="serial_port" default="/dev/arduino"/>
  <arg name="tracker" default="true" doc="start the face tracker"/>
  <group if="$(arg hardware)">
    <include file="$(find iana_camera_pan_tilt)/launch/arduino_controller.launch" unless="$(arg firmware_sim)">
      <arg name="serial_port" value="$(arg serial_port)"/>
    </include>
    <include file="$(find iana_camera_pan_tilt)/launch/firmware_sim.launch" if="$(arg firmware_sim)"/>
  </group>
  <include file="$(find iana_camera_pan_tilt)/launch/face_tracker.launch" if="$(arg tracker)"/>
</launch>
