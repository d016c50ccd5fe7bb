<launch>
  <!-- sim:=false: the drivers of the thesis robot. The Arduino pan/tilt head has its IANA driver;
       the Kobuki, RPLidar and camera drivers (issue "Hardware drivers for sim:=false") are not part of
       the workspace yet, so nothing is started in their place. -->
  <arg name="pan_tilt_driver" default="arduino"/>
  <include file="$(find iana_camera_pan_tilt)/launch/pan_tilt.launch">
    <arg name="driver" value="$(arg pan_tilt_driver)"/>
  </include>
</launch>
