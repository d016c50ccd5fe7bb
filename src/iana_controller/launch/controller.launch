<launch>
  <!-- IANA's task system: user commands and person events in, navigation and speech goals out. -->
  <arg name="config" default="$(find iana_controller)/config/controller_node.yaml" doc="parameter file of controller_node"/>
  <node pkg="iana_controller" type="controller_node" name="controller_node" output="screen" required="false">
    <rosparam command="load" file="$(arg config)"/>
  </node>
</launch>
