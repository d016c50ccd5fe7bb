<!-- Hardware in the loop without hardware: the real firmware ELF in simavr behind the real
     arduino_controller, over a pseudo-terminal. Same topics as with the Arduino. -->
<launch>
  <arg name="pty" default="/tmp/iana_pan_tilt_$(anon sim)" doc="where the simulator links its pty"/>
  <arg name="joints_from_pulses" default="true"
       doc="true: joint_states come from the simulated servo pulses (servo_pulse_follower), so the head in TF moves as the servos would; false: from the firmware's state reports, as on the robot"/>
  <arg name="pulse_log" default="/tmp/iana_pan_tilt_pulses_$(anon sim)" doc="file for the simulated servo pulses"/>
  <arg name="keep_pulse_log" default="false" doc="keep the pulse log after shutdown (it grows ~2.5 kB/s)"/>
  <arg name="_log_cleanup" value="$(eval '' if keep_pulse_log else '--remove-logs')"/>
  <node pkg="iana_camera_pan_tilt" type="pan_tilt_sim" name="pan_tilt_firmware_sim" output="log" required="true"
        args="--pty $(arg pty) --pulse-log '$(arg pulse_log)' $(arg _log_cleanup)"/>
  <include file="$(find iana_camera_pan_tilt)/launch/arduino_controller.launch">
    <arg name="serial_port" value="$(arg pty)"/>
    <arg name="publish_joint_states" value="$(eval not joints_from_pulses)"/>
  </include>
  <node pkg="iana_camera_pan_tilt" type="servo_pulse_follower" name="servo_pulse_follower" if="$(arg joints_from_pulses)">
    <rosparam command="load" file="$(find iana_camera_pan_tilt)/config/arduino_controller.yaml"/>
    <param name="pulse_log" value="$(arg pulse_log)"/>
  </node>
</launch>
