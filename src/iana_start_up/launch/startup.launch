<launch>
  <!-- IANA's entry point (thesis §4.14): the whole robot, in the simulated office by default. -->
  <arg name="sim" default="true" doc="true: IANA's simulator (iana_sim) stands in for the Kobuki, RPLidar, cameras and Arduino; false: the real hardware"/>
  <arg name="world" default="imvs_office" doc="simulator world (sim:=true only): imvs_office, test_room, test_room_window, test_room_obstacles, test_room_window_obstacles, or a world YAML path"/>
  <arg name="rviz" default="false" doc="start rviz with IANA's configuration"/>
  <arg name="ui" default="true" doc="start the web interface on http://localhost:8080"/>

  <param name="use_sim_time" value="$(arg sim)"/>

  <include file="$(find iana_start_up)/launch/robot_description.launch"/>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find iana_start_up)/rviz/iana.rviz"/>
</launch>
