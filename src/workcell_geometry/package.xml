<?xml version="1.0"?>
<package format="3">
  <name>workcell_geometry</name>
  <version>0.1.0</version>
  <description>The geometry below both TLRPS and the simulated plant, with no ROS: the Alpha I as a kinematic tree read from its URDF (joints, limits, link shapes, forward kinematics, a trajectory point), its inverse kinematics for grasps from above, and the Bullet scene of the tabletop, the bin and the arm.</description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>workcell_description</depend>
  <depend>eigen</depend>
  <depend>bullet</depend>
  <depend>liburdfdom-dev</depend>
  <test_depend>gtest</test_depend>
</package>
