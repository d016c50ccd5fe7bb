<?xml version="1.0"?>
<package format="2">
  <name>iana_hw_emulation</name>
  <version>0.1.0</version>
  <description>Hardware in the loop without the robot: iana_sim provides the physics in its own namespace, and
    the Kobuki, the RPLidar A1 and the zoom camera are emulated on their real wire protocols (ptys, HTTP MJPEG)
    so that the real drivers of iana_kobuki, iana_rplidar and iana_cameras run unchanged (hil.launch); plus
    the exploration comparison against sim:=true.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>rospy</build_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>iana_sim</exec_depend>
  <exec_depend>iana_kobuki</exec_depend>
  <exec_depend>iana_rplidar</exec_depend>
  <exec_depend>iana_cameras</exec_depend>
  <exec_depend>iana_description</exec_depend>
  <exec_depend>iana_slam_cpp</exec_depend>
  <exec_depend>iana_move_base</exec_depend>
  <exec_depend>iana_collision_detector</exec_depend>
  <exec_depend>iana_navigation</exec_depend>

  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
