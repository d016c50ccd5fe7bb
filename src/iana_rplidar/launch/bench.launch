<launch>
  <!-- Emulated A1 + driver at full rate, for scripts/measure_driver_cpu (and a quick look with rviz). -->
  <arg name="link" default="/tmp/iana_rplidar_bench"/>
  <include file="$(find iana_rplidar)/launch/rplidar_emulator.launch"><arg name="device_link" value="$(arg link)"/></include>
  <include file="$(find iana_rplidar)/launch/rplidar.launch"><arg name="serial_port" value="$(arg link)"/></include>
</launch>
