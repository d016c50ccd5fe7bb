<!-- Simulator + robot model + a map with map->odom (the ground truth as SLAM stand-in, or IANA's SLAM) + move_base.
     For the rostest and the benchmark only. -->
<launch>
  <arg name="world" default="test_room_obstacles"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="seed" default="0"/>
  <arg name="connectivity" default="8"/>
  <arg name="config_dir" default="$(find iana_move_base)/config"/>
  <arg name="localization" default="perfect" doc="perfect: ground-truth map, map->odom from the true pose; odometry: ground-truth map, identity map->odom (odometry drift included); slam: IANA's SLAM mapping live (its map and map->odom); slam_map: IANA's SLAM localizing on slam_map_file"/>
  <arg name="slam_map_file" default="" doc="map YAML saved by iana_slam_cpp's map_saver_node (localization:=slam_map)"/>
  <arg name="thesis" default="false" doc="true: the thesis' configuration (4-connected A*, inflation 0.25 m / 10, turtlebot radius and tolerances)"/>
  <include file="$(find iana_sim)/launch/simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="cameras" value="false"/>
  </include>
  <include file="$(find iana_description)/launch/robot_description.launch"/>
  <node pkg="iana_move_base" type="ground_truth_as_map.py" name="ground_truth_as_map"
        if="$(eval localization in ('perfect', 'odometry'))">
    <param name="localization" value="$(arg localization)"/>
  </node>
  <include file="$(find iana_slam_cpp)/launch/slam.launch" if="$(eval localization == 'slam')">
    <arg name="use_sim_time" value="true"/>
  </include>
  <include file="$(find iana_slam_cpp)/launch/slam.launch" if="$(eval localization == 'slam_map')">
    <arg name="use_sim_time" value="true"/>
    <arg name="mode" value="localization"/>
    <arg name="map_file" value="$(arg slam_map_file)"/>
  </include>
  <include file="$(find iana_move_base)/launch/move_base.launch">
    <arg name="connectivity" value="$(arg connectivity)" unless="$(arg thesis)"/>
    <arg name="connectivity" value="4" if="$(arg thesis)"/>
    <arg name="config_dir" value="$(arg config_dir)"/>
  </include>
  <group if="$(arg thesis)" ns="move_base">
    <param name="global_costmap/inflation_layer/inflation_radius" value="0.25"/>
    <param name="global_costmap/inflation_layer/cost_scaling_factor" value="10.0"/>
    <param name="local_costmap/inflation_layer/inflation_radius" value="0.25"/>
    <param name="local_costmap/inflation_layer/cost_scaling_factor" value="10.0"/>
    <param name="global_costmap/robot_radius" value="0.20"/>
    <param name="local_costmap/robot_radius" value="0.20"/>
    <param name="global_costmap/footprint_padding" value="0.01"/>
    <param name="local_costmap/footprint_padding" value="0.01"/>
    <param name="GlobalPlanner/smooth_path" value="false"/>
    <param name="DWAPlannerROS/xy_goal_tolerance" value="0.15"/>
    <param name="DWAPlannerROS/yaw_goal_tolerance" value="0.3"/>
  </group>
</launch>
