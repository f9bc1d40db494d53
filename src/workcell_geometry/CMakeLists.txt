cmake_minimum_required(VERSION 3.10)
project(workcell_geometry)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(catkin REQUIRED COMPONENTS workcell_description)
find_package(Eigen3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED bullet)
pkg_check_modules(URDFDOM REQUIRED urdfdom)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES workcell_geometry
  CATKIN_DEPENDS workcell_description
  DEPENDS EIGEN3
)

# No ROS: the arm model (urdfdom), its inverse kinematics and the Bullet scene of the workcell, which
# TLRPS (its collision world) and the simulated plant (its ground truth) both compute with.
add_library(workcell_geometry src/arm_model.cpp src/kinematics.cpp src/scene.cpp)
# public: its headers and Eigen's (which they include); Bullet and urdfdom stay inside the library
include_directories(${catkin_INCLUDE_DIRS})
target_include_directories(workcell_geometry PUBLIC include ${EIGEN3_INCLUDE_DIR}
  PRIVATE ${BULLET_INCLUDE_DIRS} ${URDFDOM_INCLUDE_DIRS})
target_link_libraries(workcell_geometry ${catkin_LIBRARIES} ${BULLET_LIBRARIES} ${URDFDOM_LIBRARIES})
# -fvisibility-inlines-hidden: each library keeps its own copies of Eigen's and the STL's inline code;
# exported, the dynamic linker binds every library's calls to the first copy loaded, and the hard
# OMPL queries ran 15 % slower once the geometry became a library of its own
target_compile_options(workcell_geometry PRIVATE -Wall -Wextra -fvisibility-inlines-hidden)

install(TARGETS workcell_geometry
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(kinematics_test test/kinematics_test.cpp)
  if(TARGET kinematics_test)
    target_compile_definitions(kinematics_test PRIVATE
      DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../workcell_description")
    target_link_libraries(kinematics_test workcell_geometry)
  endif()
endif()
