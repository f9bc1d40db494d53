cmake_minimum_required(VERSION 3.10)
project(workcell_bringup)

# Launch files only: the packages they start are exec_depends, so that none of those packages has to
# depend on the others to bring the whole system up.
find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # every launch file parses, and every package, node type and file it names exists
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/workcell.launch)
  roslaunch_add_file_check(launch/workcell.launch vision:=truth policy:=none record:=true markers:=true)
  # rviz comes only with scripts/setup --gui: the checks run without it
  roslaunch_add_file_check(launch/display.launch rviz:=false)
  roslaunch_add_file_check(launch/display.launch rviz:=false bag:=run.bag)
endif()
