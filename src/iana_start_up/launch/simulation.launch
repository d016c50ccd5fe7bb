<launch>
  <!-- sim:=true: IANA's simulator publishes what the Kobuki, RPLidar, cameras and pan/tilt head would
       (odom + TF odom -> base_footprint, scan, bumper/cliff/wheel-drop, camera images, the head's state). -->
  <arg name="world" default="imvs_office"/>
  <include file="$(find iana_sim)/launch/simulator.launch">
    <arg name="world" value="$(arg world)"/>
  </include>
  <!-- The simulator's head owns iana/camera/* and joint_states; only the tracker runs here. -->
  <include file="$(find iana_camera_pan_tilt)/launch/pan_tilt.launch">
    <arg name="driver" value="none"/>
  </include>
</launch>
