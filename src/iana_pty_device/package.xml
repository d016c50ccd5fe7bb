<?xml version="1.0"?>
<package format="2">
  <name>iana_pty_device</name>
  <version>0.1.0</version>
  <description>A serial device on a pseudo-terminal for IANA's byte-exact device emulators (iana_kobuki's Kobuki,
    iana_rplidar's RPLidar A1): a udev-like symlink to the pty slave, a periodic protocol loop on its own
    thread, and an emulated USB disconnect. ROS-free Python.</description>
  <maintainer email="iana@example.org">IANA developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>python3-pytest</test_depend>
</package>
