<?xml version="1.0"?>
<package format="3">
  <name>workcell_msgs</name>
  <version>0.1.0</version>
  <description>
    The CSR-TLRPS interface language (Sanborn et al., MITRE 1989, section 2.2) as ROS messages:
    task-level commands and their reports, world updates, the agenda, CSR's belief, the workcell
    health telemetry and the vision workspace description.
  </description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
  <test_depend>roscpp</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>python3-nose</test_depend>
</package>
