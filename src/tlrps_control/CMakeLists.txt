cmake_minimum_required(VERSION 3.10)
project(tlrps_control)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(catkin REQUIRED COMPONENTS roscpp roslib std_msgs sensor_msgs trajectory_msgs
  visualization_msgs workcell_msgs workcell_description workcell_geometry workcell_lcm)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED lcm)
find_package(ompl REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES tlrps_core
  CATKIN_DEPENDS workcell_description workcell_geometry workcell_lcm
)

# The ROS-free core: the world model, the collision world, OMPL planning, pick and place and the
# executor, over workcell_geometry (the arm model, IK, the Bullet scene). It links no ROS library.
add_library(tlrps_core src/world_model.cpp src/collision_world.cpp src/planner.cpp src/pick_place.cpp
  src/executor.cpp src/tlrps.cpp)
# public: its headers and Eigen's (the workspace's packages come through catkin's include path below)
include_directories(${catkin_INCLUDE_DIRS})
target_include_directories(tlrps_core PUBLIC include ${EIGEN3_INCLUDE_DIR} PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(tlrps_core ${workcell_geometry_LIBRARIES} ${workcell_description_LIBRARIES} ${OMPL_LIBRARIES})
target_compile_options(tlrps_core PRIVATE -Wall -Wextra -fvisibility-inlines-hidden)

# tlrps_node: TLRPS itself (world model, executor, the CSR interface); reads vision on LCM or ROS.
add_executable(tlrps_node src/tlrps_node.cpp src/markers.cpp)
target_include_directories(tlrps_node PRIVATE ${LCM_INCLUDE_DIRS})
target_link_libraries(tlrps_node tlrps_core ${catkin_LIBRARIES} ${LCM_LIBRARIES})
add_dependencies(tlrps_node ${catkin_EXPORTED_TARGETS})
target_compile_options(tlrps_node PRIVATE -Wall -Wextra)

# tlrps_bench: IK solves per second, world-model association time (run by scripts/bench).
add_executable(tlrps_bench src/tlrps_bench.cpp)
target_link_libraries(tlrps_bench tlrps_core)

catkin_install_python(PROGRAMS scripts/tlrps_cmd DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS tlrps_core tlrps_node tlrps_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # the executor's gtests run it against the simulated plant (workcell_sim), as the rostests do
  # against arm_sim: the controller's library never links the simulator, its tests do
  find_package(workcell_sim REQUIRED)
  foreach(unit collision_world planner world_model executor tlrps)
    catkin_add_gtest(${unit}_test test/${unit}_test.cpp)
    if(TARGET ${unit}_test)
      target_compile_definitions(${unit}_test PRIVATE
        DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../workcell_description")
      target_include_directories(${unit}_test PRIVATE ${workcell_sim_INCLUDE_DIRS})
      target_link_libraries(${unit}_test tlrps_core)
    endif()
  endforeach()
  foreach(unit executor tlrps)
    if(TARGET ${unit}_test)
      target_link_libraries(${unit}_test ${workcell_sim_LIBRARIES})
    endif()
  endforeach()
  find_package(rostest REQUIRED)
  add_rostest(test/tlrps.test DEPENDENCIES tlrps_node)
  add_rostest(test/tlrps_hold.test DEPENDENCIES tlrps_node)
endif()
