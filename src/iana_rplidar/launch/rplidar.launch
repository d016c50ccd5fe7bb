<launch>
  <!-- RPLidar A1 driver. serial_port: the lidar's USB-UART (udev symlink /dev/rplidar). -->
  <arg name="serial_port" default="/dev/rplidar"/>
  <node pkg="iana_rplidar" type="rplidar_node" name="rplidar_node" output="screen" respawn="true">
    <rosparam file="$(find iana_rplidar)/config/rplidar_node.yaml" command="load"/>
    <param name="serial_port" value="$(arg serial_port)"/>
  </node>
</launch>
