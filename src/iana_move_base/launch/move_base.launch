<!-- IANA navigation: move_base (iana_move_base) with IANA's parameters; velocity goes to the Kobuki topic. -->
<launch>
  <arg name="cmd_vel" default="mobile_base/commands/velocity" doc="where velocity commands go"/>
  <arg name="allow_unknown" default="false" doc="true: plan through unknown space (frontier exploration)"/>
  <arg name="connectivity" default="8" doc="8 = IANA planner; 4 = the thesis' 4-connected baseline"/>
  <arg name="config_dir" default="$(find iana_move_base)/config"/>
  <node pkg="iana_move_base" type="move_base" name="move_base" output="screen">
    <rosparam file="$(arg config_dir)/costmap_common_params.yaml" command="load" ns="global_costmap"/>
    <rosparam file="$(arg config_dir)/costmap_common_params.yaml" command="load" ns="local_costmap"/>
    <rosparam file="$(arg config_dir)/global_costmap_params.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/local_costmap_params.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/global_planner_params.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/dwa_local_planner_params.yaml" command="load"/>
    <rosparam file="$(arg config_dir)/move_base_params.yaml" command="load"/>
    <param name="GlobalPlanner/allow_unknown" value="$(arg allow_unknown)"/>
    <param name="GlobalPlanner/connectivity" value="$(arg connectivity)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
  </node>
</launch>
