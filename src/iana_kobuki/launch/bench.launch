<launch>
  <!-- Emulated Kobuki + driver at 50 Hz feedback, for iana_rplidar's scripts/measure_driver_cpu. -->
  <arg name="link" default="/tmp/iana_kobuki_bench"/>
  <include file="$(find iana_kobuki)/launch/kobuki_emulator.launch"><arg name="device_link" value="$(arg link)"/></include>
  <include file="$(find iana_kobuki)/launch/kobuki.launch"><arg name="device_port" value="$(arg link)"/></include>
</launch>
