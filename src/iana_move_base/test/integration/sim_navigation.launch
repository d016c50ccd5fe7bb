<!-- Simulator + robot model + ground-truth map as `map` with identity map->odom (SLAM stand-in) + move_base.
     For the rostest and the benchmark only. -->
<launch>
  <arg name="world" default="test_room_obstacles"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="seed" default="0"/>
  <arg name="connectivity" default="8"/>
  <arg name="config_dir" default="$(find iana_move_base)/config"/>
  <include file="$(find iana_sim)/launch/simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(find iana_start_up)/launch/robot_description.launch"/>
  <node pkg="iana_move_base" type="ground_truth_as_map.py" name="ground_truth_as_map"/>
  <include file="$(find iana_move_base)/launch/move_base.launch">
    <arg name="connectivity" value="$(arg connectivity)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
  </include>
</launch>
