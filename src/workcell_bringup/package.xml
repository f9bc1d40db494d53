<?xml version="1.0"?>
<package format="3">
  <name>workcell_bringup</name>
  <version>0.1.0</version>
  <description>
    The whole workcell brought up: workcell.launch starts the plant, vision, TLRPS, the Component
    Space Reasoner, the external agents, the failures and the metrics headless (and records a bag);
    display.launch shows a live run or a recorded bag in rviz with CSR's belief.
  </description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>workcell_description</exec_depend>
  <exec_depend>workcell_sim</exec_depend>
  <exec_depend>vision_classifier</exec_depend>
  <exec_depend>tlrps_control</exec_depend>
  <exec_depend>csr_reasoner</exec_depend>
  <exec_depend>disturbance_agent</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>roslaunch</test_depend>
</package>
