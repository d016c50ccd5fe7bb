<?xml version="1.0"?>
<package format="2">
  <name>iana_text_recognition</name>
  <version>0.1.0</version>
  <description>Reads FHNW door signs (room numbers and name lines) in the zoom camera image and places them on the map as door signs and map labels.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>iana_msgs</exec_depend>
  <exec_depend>cv_bridge</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>tesseract-ocr</exec_depend>
  <exec_depend>fonts-dejavu-core</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>iana_sim</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>iana_description</test_depend>
  <test_depend>robot_state_publisher</test_depend>
</package>
