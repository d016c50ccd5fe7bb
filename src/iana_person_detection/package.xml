<?xml version="1.0"?>
<package format="2">
  <name>iana_person_detection</name>
  <version>0.1.0</version>
  <description>Face detection (dlib HOG / OpenCV Haar), dlib ResNet face embeddings, person tracking with
    entered/left events, and the SQLite person store with its services.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>python3-setuptools</build_depend>

  <depend>iana_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>opencv-data</exec_depend>
  <!-- dlib-bin, face-recognition-models (PyPI, scripts/requirements.txt) provide dlib and its models. -->

  <test_depend>rostest</test_depend>
  <test_depend>iana_sim</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-pil</test_depend>
</package>
