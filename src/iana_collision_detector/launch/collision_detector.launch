<!-- Look-ahead distance from the lidar scan (thesis 3.7). -->
<launch>
  <arg name="config" default="$(find iana_collision_detector)/config/collision_detector.yaml"
       doc="collision_detector.yaml (360 deg lidar) or collision_detector_depth_camera.yaml"/>
  <arg name="scan" default="scan" doc="sensor_msgs/LaserScan input"/>
  <node pkg="iana_collision_detector" type="collision_detector_node" name="collision_detector" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <remap from="scan" to="$(arg scan)"/>
  </node>
</launch>
