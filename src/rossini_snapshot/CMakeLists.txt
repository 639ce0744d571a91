cmake_minimum_required(VERSION 3.10)
project(rossini_snapshot)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp roslib rviz rossini_msgs rossini_ros rossini_core std_msgs geometry_msgs visualization_msgs tf2_ros urdf)
find_package(Qt5 REQUIRED COMPONENTS Widgets)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_snapshot_markers
  CATKIN_DEPENDS geometry_msgs roscpp rossini_core rossini_msgs rossini_ros rviz std_msgs visualization_msgs
)

# Markers of cells and capsule arrays (no Qt, no rviz).
add_library(rossini_snapshot_markers src/markers.cpp)
target_include_directories(rossini_snapshot_markers PUBLIC include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})
target_link_libraries(rossini_snapshot_markers ${catkin_LIBRARIES})
add_dependencies(rossini_snapshot_markers ${catkin_EXPORTED_TARGETS})

# Overlay text and drawing (Qt only, no ROS).
add_library(rossini_snapshot_overlay STATIC src/overlay.cpp)
target_include_directories(rossini_snapshot_overlay PUBLIC include)
target_link_libraries(rossini_snapshot_overlay Qt5::Gui)
set_target_properties(rossini_snapshot_overlay PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The renderer. The binary is snapshot_renderer_app; scripts/snapshot_renderer (the name to launch)
# provides the X display and execs it. Distinct names keep roslaunch's executable lookup unambiguous.
set(CMAKE_AUTOMOC ON)
add_executable(snapshot_renderer_app
  src/nodes/snapshot_renderer_node.cpp
  src/snapshot_renderer.cpp
  include/rossini_snapshot/snapshot_renderer.h)
target_include_directories(snapshot_renderer_app PRIVATE include)
target_include_directories(snapshot_renderer_app SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(snapshot_renderer_app rossini_snapshot_overlay ${catkin_LIBRARIES} Qt5::Widgets)
add_dependencies(snapshot_renderer_app ${catkin_EXPORTED_TARGETS})
set(CMAKE_AUTOMOC OFF)

add_executable(cell_markers src/nodes/cell_markers_node.cpp)
target_link_libraries(cell_markers rossini_snapshot_markers ${catkin_LIBRARIES})

add_executable(capsule_markers src/nodes/capsule_markers_node.cpp)
target_link_libraries(capsule_markers rossini_snapshot_markers ${catkin_LIBRARIES})

add_executable(static_robot_tf src/nodes/static_robot_tf_node.cpp)
target_include_directories(static_robot_tf SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(static_robot_tf ${catkin_LIBRARIES})

install(TARGETS rossini_snapshot_markers
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS snapshot_renderer_app cell_markers capsule_markers static_robot_tf
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/snapshot_renderer DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/run_recorder.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/snapshot.launch)
  rossini_add_gtest(test_overlay_markers test/test_overlay_markers.cpp
    LIBRARIES rossini_snapshot_overlay rossini_snapshot_markers ${catkin_LIBRARIES} SYSTEM_INCLUDES ${catkin_INCLUDE_DIRS}
    DEFINITIONS TEST_CELL="${CMAKE_CURRENT_SOURCE_DIR}/test/cells/snapshot_test_cell.yaml")

  add_rostest(test/snapshot_service.test DEPENDENCIES snapshot_renderer_app cell_markers static_robot_tf)
  add_rostest(test/snapshot_robot_diff.test DEPENDENCIES snapshot_renderer_app static_robot_tf)
endif()
