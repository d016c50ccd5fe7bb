<launch>
  <!-- IANA itself, the same on the simulator and on the robot: SLAM, collision look-ahead, navigation,
       task controller, speech, person detection, door-sign reading and the web interface. -->
  <arg name="ui" default="true"/>
  <arg name="ui_port" default="8080"/>
  <arg name="mute" default="false"/>
  <arg name="sim" default="true" doc="passed to nodes that set use_sim_time themselves"/>
  <arg name="slam_mode" default="mapping"/>
  <arg name="map_file" default=""/>

  <include file="$(find iana_slam_cpp)/launch/slam.launch">
    <arg name="use_sim_time" value="$(arg sim)"/>
    <arg name="mode" value="$(arg slam_mode)"/>
    <arg name="map_file" value="$(arg map_file)"/>
  </include>

  <include file="$(find iana_collision_detector)/launch/collision_detector.launch"/>
  <include file="$(find iana_move_base)/launch/move_base.launch"/>
  <!-- explore / explore_random / go_to actions and both explorers (one driver at a time) -->
  <include file="$(find iana_navigation)/launch/iana_navigation.launch"/>
  <include file="$(find iana_controller)/launch/controller.launch"/>
  <include file="$(find iana_speech)/launch/speech.launch">
    <arg name="mute" value="$(arg mute)"/>
  </include>
  <include file="$(find iana_person_detection)/launch/person_detection.launch"/>
  <include file="$(find iana_text_recognition)/launch/text_recognition.launch"/>
  <include file="$(find iana_text_recognition)/launch/door_sign_mapper.launch"/>
  <include if="$(arg ui)" file="$(find iana_user_io)/launch/user_io.launch">
    <arg name="port" value="$(arg ui_port)"/>
  </include>
</launch>
