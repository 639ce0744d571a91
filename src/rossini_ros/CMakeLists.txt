cmake_minimum_required(VERSION 3.10)
project(rossini_ros)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp roslib nodelet sensor_msgs visualization_msgs rossini_msgs rossini_core
  tf2_ros tf2_eigen geometry_msgs)
include_directories(include SYSTEM ${catkin_INCLUDE_DIRS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_ros
  CATKIN_DEPENDS geometry_msgs nodelet roscpp roslib rossini_core rossini_msgs sensor_msgs tf2_eigen tf2_ros
    visualization_msgs
)

add_library(rossini_ros src/joint_state.cpp src/capsules.cpp src/point_cloud.cpp src/task_status.cpp
  src/robot_bases.cpp src/robot_model.cpp)
target_link_libraries(rossini_ros ${catkin_LIBRARIES})
add_dependencies(rossini_ros ${catkin_EXPORTED_TARGETS})

install(TARGETS rossini_ros ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  rossini_add_gtest(test_rossini_ros test/test_conversions.cpp LIBRARIES rossini_ros)
endif()
