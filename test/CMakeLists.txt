cmake_minimum_required(VERSION 3.10)
project(workcell_integration)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(description_bag.test)
  add_rostest(csr_bag_replay.test)
  add_rostest(plant_disturbances.test)
  add_rostest(workcell_repair.test)
  add_rostest(vision_bag_replay.test)
  add_rostest(seams.test)
  add_rostest(large.test)
  add_rostest(hold.test)
  add_rostest(evaluate.test)
  # the vision pipeline: camera_sim (workcell_sim) to classifier_node (vision_classifier) to LCM and ROS
  find_package(catkin REQUIRED COMPONENTS roscpp workcell_msgs workcell_lcm)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LCM REQUIRED lcm)
  add_rostest_gtest(vision_rostest vision.test vision_rostest.cpp)
  if(TARGET vision_rostest)
    target_include_directories(vision_rostest PRIVATE ${catkin_INCLUDE_DIRS} ${LCM_INCLUDE_DIRS})
    target_link_libraries(vision_rostest ${catkin_LIBRARIES} ${LCM_LIBRARIES} ${GTEST_LIBRARIES})
    add_dependencies(vision_rostest ${catkin_EXPORTED_TARGETS})
  endif()
  # the arm's shadow, no master: TLRPS's core on the simulated plant with the real renderer and
  # classifier in the loop (the cores' libraries, linked as the nodes link them)
  find_package(catkin REQUIRED COMPONENTS tlrps_control vision_classifier workcell_sim workcell_geometry
               workcell_description)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc)
  catkin_add_gtest(shadow_test shadow_test.cpp)
  if(TARGET shadow_test)
    target_compile_definitions(shadow_test PRIVATE
      DESCRIPTION_DIR="${workcell_description_SOURCE_DIR}"
      MODEL_FILE="${vision_classifier_SOURCE_DIR}/data/model.yaml")
    target_include_directories(shadow_test PRIVATE ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
    target_link_libraries(shadow_test ${catkin_LIBRARIES} ${OpenCV_LIBRARIES})
  endif()
endif()
