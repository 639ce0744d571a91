cmake_minimum_required(VERSION 3.10)
project(rossini_perception)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  rossini_core rossini_msgs rossini_ros rossini_description roscpp roslib nodelet pluginlib std_msgs sensor_msgs geometry_msgs
  visualization_msgs tf2_ros tf2_eigen diagnostic_updater)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_perception_core rossini_perception_nodelets
  CATKIN_DEPENDS geometry_msgs nodelet roscpp rossini_core rossini_msgs rossini_ros sensor_msgs std_msgs
    visualization_msgs
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free core (gtested without a master; links no ROS library).
add_library(rossini_perception_core src/oe_dtw.cpp src/human_monitor.cpp src/safety_shells.cpp src/scene_map.cpp
  src/skeleton_adapter.cpp)
target_link_libraries(rossini_perception_core ${rossini_core_LIBRARIES})

# ROS wrappers.
add_library(rossini_perception_nodelets src/nodelets/safety_shells_nodelet.cpp)
target_link_libraries(rossini_perception_nodelets rossini_perception_core ${catkin_LIBRARIES})
add_dependencies(rossini_perception_nodelets ${catkin_EXPORTED_TARGETS})
foreach(node human_monitor scene_map pose_array_skeleton tf_skeleton)
  add_executable(${node} src/nodes/${node}_node.cpp)
  target_link_libraries(${node} rossini_perception_core ${catkin_LIBRARIES})
  add_dependencies(${node} ${catkin_EXPORTED_TARGETS})
endforeach()


install(TARGETS rossini_perception_core rossini_perception_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS human_monitor scene_map pose_array_skeleton tf_skeleton RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config data DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Only the tests, the benchmark and the reference generator use the simulator's human (test_depend).
  find_package(rossini_sim QUIET)
  # Benchmark (built, not run by the tests).
    add_executable(bench_perception bench/bench_perception.cpp)
  target_link_libraries(bench_perception rossini_perception_core)
  target_compile_definitions(bench_perception PRIVATE ROSSINI_DESCRIPTION_DIR="${rossini_description_SOURCE_PREFIX}"
    PERCEPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  if(rossini_sim_FOUND)
    # Makes data/references/<job>/task_<id>.txt from the simulator's work_at template (README.md).
        add_executable(make_dtw_references tools/make_dtw_references.cpp)
    target_include_directories(make_dtw_references SYSTEM PRIVATE ${rossini_sim_INCLUDE_DIRS})
    target_link_libraries(make_dtw_references rossini_perception_core ${rossini_sim_LIBRARIES} yaml-cpp)
  endif()
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/perception.launch "manager:=perception_manager")
  set(PERCEPTION_TEST_DEFINITIONS
    ROSSINI_DESCRIPTION_DIR="${rossini_description_SOURCE_PREFIX}"
    PERCEPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  set(PERCEPTION_SIM_TEST)
  if(rossini_sim_FOUND)
    set(PERCEPTION_SIM_TEST LIBRARIES ${rossini_sim_LIBRARIES} SYSTEM_INCLUDES ${rossini_sim_INCLUDE_DIRS}
      DEFINITIONS HAVE_ROSSINI_SIM=1)
  endif()
  foreach(t oe_dtw safety_shells)
    rossini_add_gtest(test_${t} test/test_${t}.cpp LIBRARIES rossini_perception_core
      DEFINITIONS ${PERCEPTION_TEST_DEFINITIONS} ${PERCEPTION_SIM_TEST})
  endforeach()
  foreach(t human_monitor scene_map skeleton_adapter)
    rossini_add_gtest(test_${t} test/test_${t}.cpp LIBRARIES rossini_perception_core DEFINITIONS ${PERCEPTION_TEST_DEFINITIONS})
  endforeach()

  add_rostest(test/perception_sim.test)
  add_rostest(test/perception_inputs.test)
  add_rostest(test/pose_array_skeleton.test)
  add_rostest_gtest(test_tf_skeleton test/tf_skeleton.test test/test_tf_skeleton.cpp)
  target_link_libraries(test_tf_skeleton ${catkin_LIBRARIES})
  add_dependencies(test_tf_skeleton tf_skeleton ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_robot_bases test/robot_bases.test test/test_robot_bases.cpp)
  target_link_libraries(test_robot_bases ${catkin_LIBRARIES})
  add_dependencies(test_robot_bases rossini_perception_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_shells_diagnostics test/shells_diagnostics.test test/test_shells_diagnostics.cpp)
  target_link_libraries(test_shells_diagnostics ${rossini_core_LIBRARIES} ${catkin_LIBRARIES})
  add_dependencies(test_shells_diagnostics rossini_perception_nodelets ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests human_monitor scene_map pose_array_skeleton tf_skeleton rossini_perception_nodelets)
endif()

# catkin_lint: the benchmarks and test helpers above are built with the tests and read the source tree
# (cells, jobs, references), so they are not installed; every other executable is.
#catkin_lint: ignore uninstalled_target
