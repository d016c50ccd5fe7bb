<!-- IANA's explorers: random explorer and frontier explorer action servers (iana_navigation drives them). -->
<launch>
  <node pkg="iana_driver" type="random_explorer_node" name="random_explorer" output="screen">
    <rosparam command="load" file="$(find iana_driver)/config/random_explorer.yaml"/>
  </node>
  <node pkg="iana_driver" type="frontier_explorer_node" name="frontier_explorer" output="screen">
    <rosparam command="load" file="$(find iana_driver)/config/frontier_explorer.yaml"/>
  </node>
</launch>
