cmake_minimum_required(VERSION 3.10)
project(tlrps_control)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(catkin REQUIRED COMPONENTS roscpp roslib std_msgs sensor_msgs trajectory_msgs rosgraph_msgs
  visualization_msgs workcell_msgs workcell_description vision_classifier)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED bullet)
pkg_check_modules(URDFDOM REQUIRED urdfdom)
pkg_check_modules(LCM REQUIRED lcm)
find_package(ompl REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES tlrps_core
  CATKIN_DEPENDS workcell_msgs workcell_description
)

# The ROS-free core: the arm model (urdfdom), the plant (Bullet), IK and the world model.
add_library(tlrps_core src/arm_model.cpp src/kinematics.cpp src/scene.cpp src/plant.cpp src/world_model.cpp
  src/collision_world.cpp src/planner.cpp src/pick_place.cpp src/executor.cpp)
target_include_directories(tlrps_core PUBLIC include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${BULLET_INCLUDE_DIRS}
  ${URDFDOM_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
target_link_libraries(tlrps_core ${catkin_LIBRARIES} ${BULLET_LIBRARIES} ${URDFDOM_LIBRARIES} ${OMPL_LIBRARIES})
target_compile_options(tlrps_core PRIVATE -Wall -Wextra)

# arm_sim: the simulated plant as a node.
add_executable(arm_sim src/arm_sim_node.cpp)
target_link_libraries(arm_sim tlrps_core ${catkin_LIBRARIES})
add_dependencies(arm_sim ${catkin_EXPORTED_TARGETS})

# tlrps_node: TLRPS itself (world model, executor, the CSR interface); reads vision on LCM or ROS.
add_executable(tlrps_node src/tlrps_node.cpp)
target_include_directories(tlrps_node PRIVATE ${LCM_INCLUDE_DIRS})
target_link_libraries(tlrps_node tlrps_core ${catkin_LIBRARIES} ${LCM_LIBRARIES})
add_dependencies(tlrps_node ${catkin_EXPORTED_TARGETS})
target_compile_options(tlrps_node PRIVATE -Wall -Wextra)

# plant_bench: the plant's step cost and real-time factor (run by scripts/bench).
add_executable(plant_bench src/plant_bench.cpp)
target_link_libraries(plant_bench tlrps_core)
# tlrps_bench: IK solves per second, world-model association time (run by scripts/bench).
add_executable(tlrps_bench src/tlrps_bench.cpp)
target_link_libraries(tlrps_bench tlrps_core)

catkin_install_python(PROGRAMS scripts/tlrps_cmd DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS tlrps_core arm_sim tlrps_node plant_bench tlrps_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  foreach(unit plant kinematics collision_world planner world_model executor)
    catkin_add_gtest(${unit}_test test/${unit}_test.cpp)
    if(TARGET ${unit}_test)
      target_compile_definitions(${unit}_test PRIVATE
        DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../workcell_description")
      target_link_libraries(${unit}_test tlrps_core)
    endif()
  endforeach()
  find_package(rostest REQUIRED)
  add_rostest(test/arm_sim.test DEPENDENCIES arm_sim)
  add_rostest(test/tlrps.test DEPENDENCIES arm_sim tlrps_node truth_vision)
  add_rostest(test/tlrps_hold.test DEPENDENCIES arm_sim tlrps_node truth_vision)
endif()
