cmake_minimum_required(VERSION 3.10)
project(vision_classifier)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS roscpp roslib sensor_msgs tf2_ros tf2_eigen workcell_msgs workcell_description
  workcell_lcm)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED lcm)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES vision_core
  CATKIN_DEPENDS workcell_description
  DEPENDS OpenCV EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS} ${LCM_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS}
  ${EIGEN3_INCLUDE_DIR})
set(DESCRIPTION_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../workcell_description)

# The ROS-free core: camera model, renderer, classifier, data set.
add_library(vision_core src/camera_model.cpp src/render.cpp src/classifier.cpp src/dataset.cpp src/picture_memo.cpp)
target_link_libraries(vision_core ${OpenCV_LIBS} yaml-cpp ${workcell_description_LIBRARIES})
target_compile_options(vision_core PRIVATE -Wall -Wextra -fvisibility-inlines-hidden)

# train_classifier: the data set and the model under data/.
add_executable(train_classifier src/train_classifier.cpp)
target_link_libraries(train_classifier vision_core)
target_compile_definitions(train_classifier PRIVATE VISION_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DESCRIPTION_DIR="${DESCRIPTION_DIR}")

# classify_image: a picture file's shapes, no master needed.
add_executable(classify_image src/classify_image.cpp)
target_link_libraries(classify_image vision_core)
target_compile_definitions(classify_image PRIVATE VISION_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DESCRIPTION_DIR="${DESCRIPTION_DIR}")

# classifier_node: the vision software as a node (the simulated camera is workcell_sim's camera_sim).
add_executable(classifier_node src/classifier_node.cpp)
target_link_libraries(classifier_node vision_core ${catkin_LIBRARIES} ${LCM_LIBRARIES})
add_dependencies(classifier_node ${catkin_EXPORTED_TARGETS})

# vision_bench and latency_bench (run by scripts/bench).
add_executable(vision_bench src/vision_bench.cpp)
target_link_libraries(vision_bench vision_core)
add_executable(latency_bench src/latency_bench.cpp)
target_link_libraries(latency_bench ${catkin_LIBRARIES} ${LCM_LIBRARIES})
add_dependencies(latency_bench ${catkin_EXPORTED_TARGETS})

install(TARGETS vision_core train_classifier classify_image classifier_node vision_bench
  latency_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch data DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(classifier_test test/classifier_test.cpp)
  if(TARGET classifier_test)
    target_link_libraries(classifier_test vision_core)
    target_compile_definitions(classifier_test PRIVATE DESCRIPTION_DIR="${DESCRIPTION_DIR}"
      DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  endif()
endif()
