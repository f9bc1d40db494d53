<?xml version="1.0"?>
<package format="3">
  <name>workcell_sim</name>
  <version>0.1.0</version>
  <description>The simulated world that TLRPS controls, apart from it: the plant (the ground truth of the tabletop and the Alpha I moving in it, Bullet), arm_sim (the plant as a node, the hardware stand-in), camera_sim (the overhead camera), truth_vision (perception without errors) and plant_bench. A real arm and camera would replace these without touching TLRPS.</description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- exported: the public headers include workcell_geometry's, workcell_description's and Eigen's -->
  <depend>workcell_description</depend>
  <depend>workcell_geometry</depend>
  <depend>eigen</depend>
  <!-- used by the nodes and inside the cores; no public header includes them -->
  <build_depend>roscpp</build_depend>
  <build_depend>roslib</build_depend>
  <build_depend>rosgraph_msgs</build_depend>
  <build_depend>sensor_msgs</build_depend>
  <build_depend>std_msgs</build_depend>
  <build_depend>trajectory_msgs</build_depend>
  <build_depend>tf2_ros</build_depend>
  <build_depend>tf2_eigen</build_depend>
  <build_depend>workcell_msgs</build_depend>
  <build_depend>workcell_lcm</build_depend>
  <build_depend>vision_classifier</build_depend>
  <build_depend>liblcm-dev</build_depend>
  <build_depend>liburdfdom-dev</build_depend>
  <exec_depend>roscpp</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_eigen</exec_depend>
  <exec_depend>workcell_msgs</exec_depend>
  <exec_depend>workcell_lcm</exec_depend>
  <exec_depend>vision_classifier</exec_depend>
  <exec_depend>liblcm-dev</exec_depend>
  <exec_depend>liburdfdom-dev</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
</package>
