cmake_minimum_required(VERSION 3.10)
project(workcell_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(catkin REQUIRED COMPONENTS roscpp roslib rosgraph_msgs sensor_msgs std_msgs trajectory_msgs tf2_ros tf2_eigen
  workcell_msgs workcell_description workcell_geometry workcell_lcm vision_classifier)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED lcm)
pkg_check_modules(URDFDOM REQUIRED urdfdom)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES workcell_plant workcell_camera_scene
  CATKIN_DEPENDS workcell_description workcell_geometry
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# The ROS-free core: the plant, the ground truth of the tabletop and the Alpha I moving in it.
add_library(workcell_plant src/plant.cpp)
target_include_directories(workcell_plant PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(workcell_plant ${workcell_geometry_LIBRARIES} ${workcell_description_LIBRARIES})
target_compile_options(workcell_plant PRIVATE -Wall -Wextra -fvisibility-inlines-hidden)

# The ROS-free core of camera_sim: what a picture shows, whether it changed, a held object carried.
add_library(workcell_camera_scene src/camera_scene.cpp)
target_include_directories(workcell_camera_scene PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_link_libraries(workcell_camera_scene ${workcell_geometry_LIBRARIES})
target_compile_options(workcell_camera_scene PRIVATE -Wall -Wextra -fvisibility-inlines-hidden)

# arm_sim: the plant as a node (the hardware stand-in, on its own /clock).
add_executable(arm_sim src/arm_sim_node.cpp)
target_link_libraries(arm_sim workcell_plant ${catkin_LIBRARIES})
add_dependencies(arm_sim ${catkin_EXPORTED_TARGETS})

# camera_sim: the overhead camera, rendering the ground truth with vision_classifier's renderer.
add_executable(camera_sim src/camera_sim_node.cpp)
target_include_directories(camera_sim PRIVATE ${URDFDOM_INCLUDE_DIRS})
target_link_libraries(camera_sim workcell_camera_scene ${catkin_LIBRARIES} ${URDFDOM_LIBRARIES})
add_dependencies(camera_sim ${catkin_EXPORTED_TARGETS})

# truth_vision: perfect perception from the ground truth (a stand-in for camera and classifier).
add_executable(truth_vision src/truth_vision_node.cpp)
target_include_directories(truth_vision PRIVATE ${LCM_INCLUDE_DIRS})
target_link_libraries(truth_vision ${catkin_LIBRARIES} ${LCM_LIBRARIES})
add_dependencies(truth_vision ${catkin_EXPORTED_TARGETS})

# plant_bench: the plant's step cost and real-time factor (run by scripts/bench).
add_executable(plant_bench src/plant_bench.cpp)
target_link_libraries(plant_bench workcell_plant)

install(TARGETS workcell_plant workcell_camera_scene arm_sim camera_sim truth_vision plant_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(plant_test test/plant_test.cpp)
  if(TARGET plant_test)
    target_compile_definitions(plant_test PRIVATE DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../workcell_description")
    target_link_libraries(plant_test workcell_plant)
  endif()
  catkin_add_gtest(camera_scene_test test/camera_scene_test.cpp)
  if(TARGET camera_scene_test)
    target_compile_definitions(camera_scene_test PRIVATE DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../workcell_description")
    target_link_libraries(camera_scene_test workcell_camera_scene workcell_plant)
  endif()
  catkin_add_gtest(start_gate_test test/start_gate_test.cpp)
  find_package(rostest REQUIRED)
  add_rostest(test/arm_sim.test DEPENDENCIES arm_sim)
  add_rostest(test/start_gate.test DEPENDENCIES arm_sim)
endif()
