<!-- Simulator + robot model + IANA SLAM + move_base + collision detector + iana_navigation (explorers).
     For the exploration rostest and the benchmark. -->
<launch>
  <arg name="world" default="test_room_obstacles"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="seed" default="0"/>
  <include file="$(find iana_sim)/launch/simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="cameras" value="false"/>
  </include>
  <include file="$(find iana_description)/launch/robot_description.launch"/>
  <include file="$(find iana_slam_cpp)/launch/slam.launch">
    <arg name="use_sim_time" value="true"/>
  </include>
  <include file="$(find iana_move_base)/launch/move_base.launch"/>
  <include file="$(find iana_collision_detector)/launch/collision_detector.launch"/>
  <include file="$(find iana_navigation)/launch/iana_navigation.launch"/>
</launch>
