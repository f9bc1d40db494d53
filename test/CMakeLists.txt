cmake_minimum_required(VERSION 3.10)
project(workcell_integration)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(description_bag.test)
  add_rostest(csr_bag_replay.test)
  add_rostest(plant_disturbances.test)
  add_rostest(workcell_repair.test)
  add_rostest(vision_bag_replay.test)
endif()
