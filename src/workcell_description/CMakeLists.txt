cmake_minimum_required(VERSION 3.10)
project(workcell_description)

find_package(catkin REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES workcell_config
)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The C++ loader of the description files (no ROS).
add_library(workcell_config src/config.cpp)
# yaml-cpp stays inside the library: no public header includes it
target_include_directories(workcell_config PUBLIC include PRIVATE ${YAML_CPP_INCLUDE_DIRS})
target_link_libraries(workcell_config ${YAML_CPP_LIBRARIES})
target_compile_options(workcell_config PRIVATE -Wall -Wextra -fvisibility-inlines-hidden)

catkin_install_python(PROGRAMS scripts/workcell_publisher DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS workcell_config
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY urdf config launch rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(config_test test/config_test.cpp)
  if(TARGET config_test)
    target_compile_definitions(config_test PRIVATE TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")
    target_link_libraries(config_test workcell_config)
  endif()
  catkin_add_nosetests(test/test_config.py)
  catkin_add_nosetests(test/test_frames.py)
  catkin_add_nosetests(test/test_urdf.py)
  catkin_add_nosetests(test/test_shutdown.py)
  find_package(rostest REQUIRED)
  add_rostest(test/frames.test)
endif()
