<?xml version="1.0"?>
<package format="2">
  <name>iana_speech</name>
  <version>0.1.0</version>
  <description>IANA's voice: the iana/speech/say action server, speaking queued texts with espeak-ng (argument list, text on stdin, no shell), publishing every utterance, and writing WAV files when muted or without a sound device.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>python3-setuptools</build_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>iana_msgs</exec_depend>
  <exec_depend>espeak-ng</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
