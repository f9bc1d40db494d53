<?xml version="1.0"?>
<package format="3">
  <name>workcell_sim</name>
  <version>0.1.0</version>
  <description>The simulated world that TLRPS controls, apart from it: the plant (the ground truth of the tabletop and the Alpha I moving in it, Bullet), arm_sim (the plant as a node, the hardware stand-in), camera_sim (the overhead camera), truth_vision (perception without errors) and plant_bench. A real arm and camera would replace these without touching TLRPS.</description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>rosgraph_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>workcell_msgs</depend>
  <depend>workcell_description</depend>
  <depend>workcell_geometry</depend>
  <depend>workcell_lcm</depend>
  <depend>vision_classifier</depend>
  <depend>eigen</depend>
  <depend>liblcm-dev</depend>
  <depend>liburdfdom-dev</depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
</package>
