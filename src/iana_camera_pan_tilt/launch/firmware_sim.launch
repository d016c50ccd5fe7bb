<!-- Hardware in the loop without hardware: the real firmware ELF in simavr behind the real
     arduino_controller, over a pseudo-terminal. Same topics as with the Arduino. -->
<launch>
  <arg name="pty" default="/tmp/iana_pan_tilt_$(anon sim)" doc="where the simulator links its pty"/>
  <arg name="pulse_log" default="" doc="file for the recorded servo pulse widths (empty: none)"/>
  <node pkg="iana_camera_pan_tilt" type="pan_tilt_sim" name="pan_tilt_firmware_sim" output="log" required="true"
        args="--pty $(arg pty) --pulse-log '$(arg pulse_log)'"/>
  <include file="$(find iana_camera_pan_tilt)/launch/arduino_controller.launch">
    <arg name="serial_port" value="$(arg pty)"/>
  </include>
</launch>
