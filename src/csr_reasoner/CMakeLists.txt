cmake_minimum_required(VERSION 3.10)
project(csr_reasoner)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/csr_node scripts/csr_markers DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_nosetests(test/test_reasoner.py)
  catkin_add_nosetests(test/test_properties.py)
  catkin_add_nosetests(test/test_markers.py)
  catkin_add_nosetests(test/test_params.py)
  find_package(rostest REQUIRED)
  add_rostest(test/csr_node.test)
  add_rostest(test/csr_markers.test)
endif()
