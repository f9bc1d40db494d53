<?xml version="1.0"?>
<package format="3">
  <name>tlrps_control</name>
  <version>0.1.0</version>
  <description>The Task-Level Robot Programming System (paper, section 3.1): world model, Bullet collision world, OMPL motion planning for the Alpha I, the executor whose simulation runs one step ahead, with no simulator in it (the simulated plant is workcell_sim).</description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- exported: the public headers include workcell_geometry's and workcell_lcm's -->
  <depend>workcell_description</depend>
  <depend>workcell_geometry</depend>
  <depend>workcell_lcm</depend>
  <depend>eigen</depend>
  <!-- used inside the core (OMPL) and by tlrps_node (ROS, LCM); no public header includes them -->
  <build_depend>ompl</build_depend>
  <build_depend>roscpp</build_depend>
  <build_depend>roslib</build_depend>
  <build_depend>std_msgs</build_depend>
  <build_depend>sensor_msgs</build_depend>
  <build_depend>trajectory_msgs</build_depend>
  <build_depend>visualization_msgs</build_depend>
  <build_depend>workcell_msgs</build_depend>
  <build_depend>liblcm-dev</build_depend>
  <exec_depend>ompl</exec_depend>
  <exec_depend>roscpp</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>workcell_msgs</exec_depend>
  <exec_depend>liblcm-dev</exec_depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>workcell_sim</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
</package>
