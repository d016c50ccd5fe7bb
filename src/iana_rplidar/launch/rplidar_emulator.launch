<launch>
  <!-- An RPLidar A1 on a pseudo-terminal; point rplidar.launch's serial_port at device_link. -->
  <arg name="device_link" default="/tmp/iana_rplidar"/>
  <arg name="world" default="test_room"/>
  <!-- e.g. kobuki_emulator/ground_truth/pose: the lidar then rides on the emulated Kobuki -->
  <arg name="follow_pose_topic" default=""/>
  <node pkg="iana_rplidar" type="rplidar_emulator" name="rplidar_emulator" output="screen">
    <rosparam file="$(find iana_rplidar)/config/rplidar_emulator.yaml" command="load"/>
    <param name="device_link" value="$(arg device_link)"/>
    <param name="world" value="$(arg world)"/>
    <param name="follow_pose_topic" value="$(arg follow_pose_topic)"/>
  </node>
</launch>
