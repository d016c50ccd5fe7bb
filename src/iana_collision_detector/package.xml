<?xml version="1.0"?>
<package format="2">
  <name>iana_collision_detector</name>
  <version>0.1.0</version>
  <description>Look-ahead node of IANA (thesis 3.7): distance to the closest obstacle in the frontal sector of the laser scan.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>roscpp</build_depend>
  <exec_depend>roscpp</exec_depend>
  <build_depend>sensor_msgs</build_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <build_depend>std_msgs</build_depend>
  <exec_depend>std_msgs</exec_depend>
  <build_depend>tf2</build_depend>
  <exec_depend>tf2</exec_depend>
  <build_depend>tf2_ros</build_depend>
  <exec_depend>tf2_ros</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>geometry_msgs</test_depend>
</package>
