<?xml version="1.0"?>
<package format="2">
  <name>iana_description</name>
  <version>0.1.0</version>
  <description>IANA's robot model (URDF: Kobuki base, RPLidar, pan/tilt wide camera, zoom camera) and the launch file publishing it with robot_state_publisher.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>robot_state_publisher</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>tf2_ros</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
