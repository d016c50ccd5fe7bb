<?xml version="1.0"?>
<package format="2">
  <name>iana_rplidar</name>
  <version>0.1.0</version>
  <description>IANA's RPLidar A1 driver (rplidar_ros's scan conventions on the Slamtec serial protocol): health
    check with RESET recovery, stall watchdog, never a half scan; plus a byte-exact RPLidar emulator on a
    pseudo-terminal fed by iana_sim's ray casting, with fault injection.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>rospy</build_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>iana_sim</exec_depend>
  <exec_depend>iana_pty_device</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>python3-serial</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>iana_pty_device</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
