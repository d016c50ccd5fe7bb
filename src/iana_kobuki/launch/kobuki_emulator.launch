<launch>
  <!-- A Kobuki on a pseudo-terminal; point kobuki.launch's device_port at device_link. -->
  <arg name="device_link" default="/tmp/iana_kobuki"/>
  <node pkg="iana_kobuki" type="kobuki_emulator" name="kobuki_emulator" output="screen">
    <rosparam file="$(find iana_kobuki)/config/kobuki_emulator.yaml" command="load"/>
    <param name="device_link" value="$(arg device_link)"/>
  </node>
</launch>
