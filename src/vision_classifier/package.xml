<?xml version="1.0"?>
<package format="3">
  <name>vision_classifier</name>
  <version>0.1.0</version>
  <description>The fixed overhead camera (simulated), the shape classifier trained on a data set of the component shapes, and the LCM bridge of the workspace description.</description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- exported: the public headers include workcell_description's, OpenCV's and Eigen's -->
  <depend>workcell_description</depend>
  <depend>libopencv-dev</depend>
  <depend>eigen</depend>
  <!-- used by the nodes and inside the core; no public header includes them -->
  <build_depend>roscpp</build_depend>
  <build_depend>roslib</build_depend>
  <build_depend>workcell_msgs</build_depend>
  <build_depend>workcell_lcm</build_depend>
  <build_depend>sensor_msgs</build_depend>
  <build_depend>tf2_ros</build_depend>
  <build_depend>tf2_eigen</build_depend>
  <build_depend>liblcm-dev</build_depend>
  <build_depend>yaml-cpp</build_depend>
  <exec_depend>roscpp</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>workcell_msgs</exec_depend>
  <exec_depend>workcell_lcm</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_eigen</exec_depend>
  <exec_depend>liblcm-dev</exec_depend>
  <exec_depend>yaml-cpp</exec_depend>
</package>
