<?xml version="1.0"?>
<package format="3">
  <name>csr_reasoner</name>
  <version>0.1.0</version>
  <description>The Component Space Reasoner (paper, section 3.2): active objects, the agenda manager and the control loop, as a ROS-free Python library under a headless node.</description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>workcell_msgs</depend>
  <depend>workcell_description</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-nose</test_depend>
  <test_depend>python3-hypothesis</test_depend>
</package>
