<?xml version="1.0"?>
<package format="3">
  <name>workcell_integration</name>
  <version>0.1.0</version>
  <description>
    Cross-package test suites of the workcell system: the real nodes under a real master, real
    rosbag files. Lives in the top-level test/ directory and is built through the link
    src/workcell_integration.
  </description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>workcell_msgs</test_depend>
  <test_depend>workcell_description</test_depend>
  <test_depend>workcell_bringup</test_depend>
  <test_depend>csr_reasoner</test_depend>
  <test_depend>tlrps_control</test_depend>
  <test_depend>disturbance_agent</test_depend>
  <test_depend>vision_classifier</test_depend>
  <test_depend>workcell_sim</test_depend>
  <test_depend>workcell_geometry</test_depend>
  <test_depend>workcell_lcm</test_depend>
  <test_depend>roscpp</test_depend>
  <test_depend>liblcm-dev</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>visualization_msgs</test_depend>
</package>
