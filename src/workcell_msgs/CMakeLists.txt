cmake_minimum_required(VERSION 3.10)
project(workcell_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs)

add_message_files(
  FILES
  ObjectChange.msg
  WorldUpdate.msg
  TaskCommand.msg
  TaskReport.msg
  AgendaTask.msg
  Agenda.msg
  CompartmentState.msg
  ComponentState.msg
  WorkcellState.msg
  WorkcellHealth.msg
  Detection.msg
  WorkspaceDescription.msg
  ArmStatus.msg
  SimObject.msg
  SimState.msg
  SimEvent.msg
  WorkcellMetrics.msg
  CycleTime.msg
)
add_service_files(FILES SetControl.srv SpawnObject.srv MoveObject.srv ObjectCommand.srv)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs)

if(CATKIN_ENABLE_TESTING)
  find_package(roscpp REQUIRED)
  catkin_add_gtest(msgs_roundtrip_test test/msgs_roundtrip_test.cpp)
  if(TARGET msgs_roundtrip_test)
    target_include_directories(msgs_roundtrip_test PRIVATE ${catkin_INCLUDE_DIRS} ${roscpp_INCLUDE_DIRS})
    target_link_libraries(msgs_roundtrip_test ${catkin_LIBRARIES} ${roscpp_LIBRARIES})
    add_dependencies(msgs_roundtrip_test ${PROJECT_NAME}_generate_messages_cpp)
  endif()
  catkin_add_nosetests(test/test_msgs_roundtrip.py)
endif()
