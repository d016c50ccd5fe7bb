<!-- Replays a recorded bag (scan + TF) through slam_node with simulated time. -->
<launch>
  <arg name="bag" doc="absolute path of the rosbag to replay"/>
  <arg name="rate" default="1.0" doc="playback speed factor"/>
  <arg name="mode" default="mapping" doc="mapping | localization"/>
  <arg name="map_file" default=""/>
  <arg name="base_frame" default="base_footprint" doc="robot frame whose odom TF the bag carries"/>
  <include file="$(find iana_slam_cpp)/launch/slam.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="map_file" value="$(arg map_file)"/>
    <arg name="use_sim_time" value="true"/>
  </include>
  <param name="slam_node/base_frame" value="$(arg base_frame)"/>
  <node pkg="rosbag" type="play" name="replay" args="--clock --delay=2 --rate=$(arg rate) $(arg bag)" required="true"/>
</launch>
