<!-- Software head with the firmware's limits and slew (same yaml as the driver): for simulation
     when neither the Arduino nor the firmware simulator is wanted. -->
<launch>
  <node pkg="iana_camera_pan_tilt" type="simulated_head" name="simulated_head" output="screen">
    <rosparam command="load" file="$(find iana_camera_pan_tilt)/config/arduino_controller.yaml"/>
  </node>
</launch>
