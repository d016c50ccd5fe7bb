<?xml version="1.0"?>
<package format="2">
  <name>iana_kobuki</name>
  <version>0.1.0</version>
  <description>IANA's Kobuki base driver (kobuki_node's ROS interface on the Kobuki serial protocol): odometry
    from encoders and gyro, bumper/cliff/wheel-drop events, battery, velocity smoothing, command timeout,
    reconnect; plus a byte-exact Kobuki emulator on a pseudo-terminal with fault injection.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>rospy</build_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>iana_msgs</exec_depend>
  <exec_depend>iana_sim</exec_depend>
  <exec_depend>iana_pty_device</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>python3-serial</exec_depend>

  <test_depend>iana_pty_device</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
