cmake_minimum_required(VERSION 3.10)
project(workcell_integration)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# The suites' C++ fixtures (vision_rostest, lcm_relay, shadow_test) build against the packages under
# test; nothing here is built without testing, and the package exports nothing.
find_package(catkin REQUIRED)
if(CATKIN_ENABLE_TESTING)
  find_package(catkin REQUIRED COMPONENTS roscpp std_msgs tlrps_control vision_classifier
    workcell_description workcell_geometry workcell_lcm workcell_msgs workcell_sim)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LCM REQUIRED lcm)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc)
endif()
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(description_bag.test)
  add_rostest(csr_bag_replay.test)
  add_rostest(plant_disturbances.test)
  add_rostest(hidden_failures.test)
  add_rostest(workcell_repair.test)
  add_rostest(workcell_repair_fast.test)
  add_rostest(vision_bag_replay.test)
  add_rostest(seams.test)
  add_rostest(large.test)
  add_rostest(large_camera.test)
  add_rostest(hold.test)
  add_rostest(evaluate.test)
  add_rostest(restart.test)
  add_rostest(soak.test)
  add_rostest(replay.test)
  add_rostest(display_bag.test)
  catkin_add_nosetests(test_replay_lib.py)
  catkin_add_nosetests(test_summary_lib.py)
  catkin_add_nosetests(test_runs_lib.py)
  add_rostest(vision_restart.test)
  # the vision pipeline: camera_sim (workcell_sim) to classifier_node (vision_classifier) to LCM and ROS
  add_rostest_gtest(vision_rostest vision.test vision_rostest.cpp)
  if(TARGET vision_rostest)
    target_include_directories(vision_rostest PRIVATE ${catkin_INCLUDE_DIRS} ${LCM_INCLUDE_DIRS})
    target_link_libraries(vision_rostest ${catkin_LIBRARIES} ${LCM_LIBRARIES} ${GTEST_LIBRARIES})
    add_dependencies(vision_rostest ${catkin_EXPORTED_TARGETS})
  endif()
  # a lossy link between two LCM groups, for lcm_loss.test: a test fixture, not installed
  #catkin_lint: ignore uninstalled_target
  add_executable(lcm_relay lcm_relay.cpp)
  target_include_directories(lcm_relay PRIVATE ${catkin_INCLUDE_DIRS} ${LCM_INCLUDE_DIRS})
  target_link_libraries(lcm_relay ${catkin_LIBRARIES} ${LCM_LIBRARIES})
  add_rostest(lcm_loss.test DEPENDENCIES lcm_relay)
  # the arm's shadow, no master: TLRPS's core on the simulated plant with the real renderer and
  # classifier in the loop (the cores' libraries, linked as the nodes link them)
  catkin_add_gtest(shadow_test shadow_test.cpp)
  if(TARGET shadow_test)
    target_compile_definitions(shadow_test PRIVATE
      DESCRIPTION_DIR="${workcell_description_SOURCE_DIR}"
      MODEL_FILE="${vision_classifier_SOURCE_DIR}/data/model.yaml")
    target_include_directories(shadow_test PRIVATE ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
    target_link_libraries(shadow_test ${catkin_LIBRARIES} ${OpenCV_LIBRARIES})
  endif()
endif()
