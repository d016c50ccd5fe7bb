<!-- IANA Navigation (thesis 3.6): the navigation actions plus the two explorers they drive.
     move_base comes from iana_move_base's move_base.launch (started here only with move_base:=true). -->
<launch>
  <arg name="move_base" default="false" doc="true: also start iana_move_base's move_base"/>
  <include file="$(find iana_move_base)/launch/move_base.launch" if="$(arg move_base)"/>
  <include file="$(find iana_driver)/launch/iana_driver.launch"/>
  <node pkg="iana_navigation" type="iana_navigation_node" name="iana_navigation" output="screen">
    <rosparam command="load" file="$(find iana_navigation)/config/iana_navigation.yaml"/>
  </node>
</launch>
