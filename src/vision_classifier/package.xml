<?xml version="1.0"?>
<package format="3">
  <name>vision_classifier</name>
  <version>0.1.0</version>
  <description>The fixed overhead camera (simulated), the shape classifier trained on a data set of the component shapes, and the LCM bridge of the workspace description.</description>
  <maintainer email="dev@workcell.invalid">Workcell developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>workcell_msgs</depend>
  <depend>workcell_description</depend>
  <depend>workcell_lcm</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>liblcm-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>
</package>
