<?xml version="1.0"?>
<!-- Test fixture: only the pan/tilt head chain of iana_description/urdf/iana.urdf (same joints, axes and
     offsets), so the closed-loop rostest does not depend on the bring-up package. -->
<robot name="iana_head">
  <link name="pan_tilt_base"/>
  <link name="camera_pan_link"/>
  <joint name="pan_joint" type="revolute">
    <parent link="pan_tilt_base"/>
    <child link="camera_pan_link"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="1.0" velocity="1.75"/>
  </joint>
  <link name="camera_tilt_link"/>
  <joint name="tilt_joint" type="revolute">
    <parent link="camera_pan_link"/>
    <child link="camera_tilt_link"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="1.5708" effort="1.0" velocity="1.75"/>
  </joint>
  <link name="wide_camera_link"/>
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
</robot>
