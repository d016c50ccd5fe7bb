<?xml version="1.0"?>
<!-- IANA: Kobuki base (radius 0.18 m) with a 360° RPLidar A1 (mounted rotated 180° about z, as on the
     thesis robot), a wide camera on an Arduino pan/tilt head and a fixed zoom camera for door signs.
     REP 105 frames: base_footprint (on the floor) -> base_link (body) -> sensors. Optical frames: z forward,
     x right, y down. Published by robot_state_publisher; pan/tilt angles come in on joint_states. -->
<robot name="iana">
  <material name="kobuki_black"><color rgba="0.1 0.1 0.1 1.0"/></material>
  <material name="plate_grey"><color rgba="0.6 0.6 0.6 1.0"/></material>
  <material name="lidar_blue"><color rgba="0.1 0.2 0.8 1.0"/></material>

  <link name="base_footprint"/>

  <!-- Kobuki body: cylinder of radius 0.18 m; base_link sits 0.0102 m above the floor as in kobuki_description. -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.18" length="0.10"/></geometry>
      <material name="kobuki_black"/>
    </visual>
    <visual>
      <!-- Turtlebot-2 style stack of plates carrying the sensors, up to about 0.6 m (thesis: IANA is 60 cm high). -->
      <origin xyz="0 0 0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.16" length="0.02"/></geometry>
      <material name="plate_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.3" rpy="0 0 0"/>
      <geometry><cylinder radius="0.18" length="0.6"/></geometry>
    </collision>
  </link>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.0102" rpy="0 0 0"/>
  </joint>

  <!-- Kobuki drive wheels (radius 0.035 m, 0.021 m wide, wheel base 0.230 m; kobuki_description's numbers, see
       ../shared/notes/hardware-protocols.md). Continuous joints named as kobuki_node's joint_states, so
       robot_state_publisher places them when iana_kobuki drives the real base. Axis z of the wheel frame = the
       axle, pointing left: a positive angle rolls the wheel forward. -->
  <link name="wheel_left_link">
    <visual>
      <geometry><cylinder radius="0.035" length="0.021"/></geometry>
      <material name="kobuki_black"/>
    </visual>
  </link>
  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.115 0.025" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_right_link">
    <visual>
      <geometry><cylinder radius="0.035" length="0.021"/></geometry>
      <material name="kobuki_black"/>
    </visual>
  </link>
  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.115 0.025" rpy="-1.5707963268 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <!-- RPLidar A1 on the middle plate, rotated 180°: scan angle 0 points backwards. -->
  <link name="laser">
    <visual>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
      <material name="lidar_blue"/>
    </visual>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser"/>
    <origin xyz="0 0 0.38" rpy="0 0 3.14159265359"/>
  </joint>

  <!-- Pan/tilt head (Lynxmotion, two servos) with the wide camera, on the top plate. -->
  <link name="pan_tilt_base"/>
  <joint name="pan_tilt_base_joint" type="fixed">
    <parent link="base_link"/>
    <child link="pan_tilt_base"/>
    <origin xyz="0.05 0 0.58" rpy="0 0 0"/>
  </joint>
  <link name="camera_pan_link"/>
  <!-- pan: positive turns the camera left (REP 103, about +z); servo range 0..180° = -pi/2..pi/2 -->
  <joint name="pan_joint" type="revolute">
    <parent link="pan_tilt_base"/>
    <child link="camera_pan_link"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="1.0" velocity="1.75"/>
  </joint>
  <link name="camera_tilt_link"/>
  <!-- tilt: positive pitches the camera down (about +y) -->
  <joint name="tilt_joint" type="revolute">
    <parent link="camera_pan_link"/>
    <child link="camera_tilt_link"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="1.0" velocity="1.75"/>
  </joint>
  <link name="wide_camera_link">
    <visual>
      <geometry><box size="0.03 0.10 0.03"/></geometry>
      <material name="kobuki_black"/>
    </visual>
  </link>
  <joint name="wide_camera_joint" type="fixed">
    <parent link="camera_tilt_link"/>
    <child link="wide_camera_link"/>
    <origin xyz="0.02 0 0.02" rpy="0 0 0"/>
  </joint>
  <link name="wide_camera_optical_frame"/>
  <joint name="wide_camera_optical_joint" type="fixed">
    <parent link="wide_camera_link"/>
    <child link="wide_camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>

  <!-- Zoom camera (D-Link DCS-3710 class) for door signs: fixed, looking forward and 20° up towards signs at ~1.5 m. -->
  <link name="zoom_camera_link">
    <visual>
      <geometry><box size="0.08 0.06 0.06"/></geometry>
      <material name="plate_grey"/>
    </visual>
  </link>
  <joint name="zoom_camera_joint" type="fixed">
    <parent link="base_link"/>
    <child link="zoom_camera_link"/>
    <origin xyz="0.10 0 0.55" rpy="0 -0.349 0"/>
  </joint>
  <link name="zoom_camera_optical_frame"/>
  <joint name="zoom_camera_optical_joint" type="fixed">
    <parent link="zoom_camera_link"/>
    <child link="zoom_camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
</robot>
