<launch>
  <!-- Kobuki base driver. device_port: the base's serial device (udev symlink /dev/kobuki). -->
  <arg name="device_port" default="/dev/kobuki"/>
  <node pkg="iana_kobuki" type="kobuki_node" name="kobuki_node" output="screen" respawn="true">
    <rosparam file="$(find iana_kobuki)/config/kobuki_node.yaml" command="load"/>
    <param name="device_port" value="$(arg device_port)"/>
  </node>
</launch>
