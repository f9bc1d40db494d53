cmake_minimum_required(VERSION 3.10)
project(disturbance_agent)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/external_agent scripts/component_failures scripts/workcell_metrics
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_nosetests(test/test_failures.py)
  catkin_add_nosetests(test/test_agents.py)
  catkin_add_nosetests(test/test_metrics.py)
  catkin_add_nosetests(test/test_bounds.py)
endif()
