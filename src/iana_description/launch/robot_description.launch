<launch>
  <!-- The robot model: URDF on robot_description and robot_state_publisher turning it (and joint_states
       from the pan/tilt head) into TF base_footprint -> base_link -> sensors. -->
  <param name="robot_description" textfile="$(find iana_description)/urdf/iana.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="20.0"/>  <!-- Hz; camera frames move with the pan/tilt head -->
  </node>
</launch>
