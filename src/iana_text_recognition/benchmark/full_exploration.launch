<launch>
  <!-- Benchmark, not a test (30-60 min): the issue's imvs_office run. The composition of startup.launch
       without speech, person detection, pan/tilt tracking and the UI: simulator (only the zoom camera renders:
       nobody subscribes to the wide one), IANA SLAM (mapping), move_base, collision detector, iana_navigation,
       the controller (Explore with ReadSign detours, GoToLabel), text_recognition and door_sign_mapper on
       SLAM's map. The driver talks to the controller only. Run it with scripts/benchmark_full_exploration.sh. -->
  <arg name="world" default="imvs_office"/>
  <arg name="explore_sec" default="2700"/>  <!-- s sim; the run ends its exploration earlier when no frontier is left -->
  <arg name="real_time_factor" default="1.0"/>
  <!-- A bag of what the reader saw and where the robot truly stood (small: no images), for offline analysis:
       the frames can be rendered again from the true poses with iana_sim's renderer. '' = no bag. -->
  <arg name="bag" default=""/>
  <arg name="store" value="$(optenv ROS_HOME /tmp)/$(anon full_exploration_signs).json"/>
  <param name="use_sim_time" value="true"/>
  <include file="$(find iana_sim)/launch/simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <include file="$(find iana_description)/launch/robot_description.launch"/>
  <include file="$(find iana_slam_cpp)/launch/slam.launch">
    <arg name="use_sim_time" value="true"/>
  </include>
  <include file="$(find iana_collision_detector)/launch/collision_detector.launch"/>
  <include file="$(find iana_move_base)/launch/move_base.launch"/>
  <include file="$(find iana_navigation)/launch/iana_navigation.launch"/>
  <include file="$(find iana_controller)/launch/controller.launch"/>
  <include file="$(find iana_text_recognition)/launch/text_recognition.launch"/>
  <include file="$(find iana_text_recognition)/launch/door_sign_mapper.launch">
    <arg name="labels_path" value="$(arg store)"/>
  </include>
  <node if="$(eval bag != '')" pkg="rosbag" type="record" name="full_exploration_bag"
        args="-O $(arg bag) texts_in_image sim/ground_truth/pose door_signs map_labels iana/controller/tasks iana/text_recognition/sign_viewpoints iana/text_recognition/sign_viewpoint_visited"/>
  <node pkg="iana_text_recognition" type="full_exploration_driver" name="full_exploration_driver" output="screen"
        required="true">
    <param name="world" value="$(arg world)"/>
    <param name="explore_sec" value="$(arg explore_sec)"/>
  </node>
</launch>
