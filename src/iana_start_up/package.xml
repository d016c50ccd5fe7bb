<?xml version="1.0"?>
<package format="2">
  <name>iana_start_up</name>
  <version>0.1.0</version>
  <description>Starts IANA: composes the other packages' launch files (simulation or hardware), the robot's URDF and an rviz configuration.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <!-- The IANA packages startup.launch composes are not listed: several of them use this package's URDF
       in their rostests (test_depend), and catkin orders packages by every dependency, so listing them
       here would make a cycle. -->
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rosbag</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>tf2_ros</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
