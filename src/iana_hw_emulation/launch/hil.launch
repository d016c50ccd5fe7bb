<launch>
  <!-- Hardware in the loop without the robot (sim:=false emulate:=true): the simulator provides the physics
       in its own namespace (hil_sim/*, its TF on hil_sim/tf, its clock unused), and the devices are emulated
       on their real wire protocols: a Kobuki on a pty moved by the simulator (walls, contacts, bumpers), an
       RPLidar A1 on a pty scanning the same world from the simulator's true pose, and the zoom camera as an
       HTTP MJPEG camera on 127.0.0.1 serving the simulator's zoom image. hardware.launch then runs the real
       drivers on kobuki_link, rplidar_link and zoom_camera_url. The wide camera has no emulator (a V4L2
       loopback device needs a kernel module): the simulator's image is relayed onto wide_camera/*, restamped.
       The simulated head follows the robot's joint_states (the pan/tilt driver's). -->
  <arg name="world" default="test_room" doc="iana_sim world for the physics and the lidar"/>
  <arg name="seed" default="0" doc="seed of the simulator's noise"/>
  <arg name="cameras" default="true" doc="false: no camera rendering, no camera emulation (lidar-only runs)"/>
  <arg name="kobuki_link" default="/tmp/iana_kobuki"/>
  <arg name="rplidar_link" default="/tmp/iana_rplidar"/>
  <arg name="zoom_camera_port" default="8081"/>

  <group ns="hil_sim">
    <!-- the simulator reads its camera mounts from robot_description, resolved in its namespace -->
    <param name="robot_description" textfile="$(find iana_description)/urdf/iana.urdf"/>
    <!-- real time: the emulated devices run on the wall clock like real ones -->
    <node pkg="iana_sim" type="simulator_node" name="simulator" output="screen" required="true">
      <rosparam command="load" file="$(find iana_sim)/config/simulator.yaml"/>
      <param name="world" value="$(arg world)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="real_time_factor" value="1.0"/>
      <param name="ground_truth_rate" value="50.0"/>   <!-- Hz: the emulated encoders need every 20 ms step -->
      <param name="wide_camera/enabled" value="$(arg cameras)"/>
      <param name="zoom_camera/enabled" value="$(arg cameras)"/>
      <!-- the head is hardware too: its cameras follow pan_joint/tilt_joint of the robot's joint_states
           (iana_camera_pan_tilt's driver: the firmware in simavr, or a real Arduino), not a model of its own
           listening in hil_sim/ where no one commands it -->
      <param name="head_source" value="joint_states"/>
      <remap from="joint_states" to="/joint_states"/>
      <remap from="/tf" to="/hil_sim/tf"/>
      <remap from="/tf_static" to="/hil_sim/tf_static"/>
    </node>
  </group>

  <include file="$(find iana_kobuki)/launch/kobuki_emulator.launch">
    <arg name="device_link" value="$(arg kobuki_link)"/>
    <arg name="external_physics" value="true"/>
    <arg name="physics_ns" value="hil_sim"/>
  </include>
  <include file="$(find iana_rplidar)/launch/rplidar_emulator.launch">
    <arg name="device_link" value="$(arg rplidar_link)"/>
    <arg name="world" value="$(arg world)"/>
    <!-- the simulator's 50 Hz true pose (relative to the start, as the emulator expects) directly: through the
         Kobuki emulator's 20 Hz copy each revolution began from a pose ~35 ms older than its stamp -->
    <arg name="follow_pose_topic" value="hil_sim/sim/ground_truth/pose"/>
  </include>
  <group if="$(arg cameras)">
    <include file="$(find iana_cameras)/launch/zoom_camera_emulator.launch">
      <arg name="image_topic" value="hil_sim/zoom_camera/image_raw"/>
      <arg name="port" value="$(arg zoom_camera_port)"/>
    </include>
    <!-- the simulator stamps in its own time (seconds since its start), the drivers and TF in wall time: the
         relay stamps each frame and its camera_info once on arrival, as a camera driver does at capture -->
    <node pkg="iana_hw_emulation" type="camera_relay" name="wide_camera_relay">
      <rosparam file="$(find iana_hw_emulation)/config/camera_relay.yaml" command="load"/>
      <remap from="in/image_raw" to="hil_sim/wide_camera/image_raw"/>
      <remap from="in/camera_info" to="hil_sim/wide_camera/camera_info"/>
      <remap from="out/image_raw" to="wide_camera/image_raw"/>
      <remap from="out/camera_info" to="wide_camera/camera_info"/>
    </node>
  </group>
</launch>
