<?xml version="1.0"?>
<package format="3">
  <name>workcell_lcm</name>
  <version>0.1.0</version>
  <description>The workspace description on LCM, the low-latency path from the vision system to TLRPS: the LCM types (lcm/*.lcm, C++ by lcm-gen), the plain detection type both sides use, a decoder that checks every length before it trusts it, and the conversion to and from the ROS mirror (workcell_msgs/WorkspaceDescription).</description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>workcell_msgs</depend>
  <depend>liblcm-dev</depend>
  <build_depend>liblcm-bin</build_depend>
  <test_depend>gtest</test_depend>
</package>
