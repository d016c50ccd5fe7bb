<!-- IANA's web interface: user_io_node on http://127.0.0.1:8080 by default. -->
<launch>
  <arg name="host" default="127.0.0.1" doc="bind address; anything but loopback needs token_file"/>
  <arg name="port" default="8080"/>
  <arg name="token_file" default="" doc="file with the access token (first line)"/>
  <arg name="path_topic" default="move_base/global_plan" doc="nav_msgs/Path to draw"/>

  <node pkg="iana_user_io" type="user_io_node" name="user_io_node" output="screen" required="false">
    <rosparam file="$(find iana_user_io)/config/user_io.yaml" command="load"/>
    <param name="host" value="$(arg host)"/>
    <param name="port" value="$(arg port)"/>
    <param name="token_file" value="$(arg token_file)"/>
    <param name="path_topic" value="$(arg path_topic)"/>
  </node>
</launch>
