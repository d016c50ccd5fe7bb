<!-- IANA SLAM: slam_node in mapping or localization mode. -->
<launch>
  <arg name="mode" default="mapping" doc="mapping | localization"/>
  <arg name="map_file" default="" doc="map_server YAML to localize on (localization mode)"/>
  <arg name="use_sim_time" default="false" doc="true when replaying a bag with rosbag play --clock or in the simulator"/>
  <arg name="scan_topic" default="scan"/>
  <param name="use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="iana_slam_cpp" type="slam_node" name="slam_node" output="screen">
    <rosparam command="load" file="$(find iana_slam_cpp)/config/slam.yaml"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="map_file" value="$(arg map_file)"/>
    <remap from="scan" to="$(arg scan_topic)"/>
  </node>
</launch>
