<?xml version="1.0"?>
<package format="3">
  <name>tlrps_control</name>
  <version>0.1.0</version>
  <description>The Task-Level Robot Programming System (paper, section 3.1): world model, Bullet collision world, OMPL motion planning for the Alpha I, the executor whose simulation runs one step ahead, with no simulator in it (the simulated plant is workcell_sim).</description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>workcell_geometry</depend>
  <depend>workcell_lcm</depend>
  <depend>liblcm-dev</depend>
  <exec_depend>rospy</exec_depend>
  <depend>workcell_msgs</depend>
  <depend>workcell_description</depend>
  <depend>eigen</depend>
  <depend>libompl-dev</depend>
  <test_depend>rostest</test_depend>
  <test_depend>workcell_sim</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
</package>
