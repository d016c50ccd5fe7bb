<?xml version="1.0"?>
<package format="2">
  <name>iana_msgs</name>
  <version>0.1.0</version>
  <description>Every message, service and action the IANA nodes exchange.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roscpp</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
