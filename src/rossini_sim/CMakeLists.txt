cmake_minimum_required(VERSION 3.10)
project(rossini_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  rossini_core rossini_msgs rossini_ros rossini_description roscpp roslib nodelet pluginlib std_msgs sensor_msgs geometry_msgs rosgraph_msgs
  tf2_ros tf2_eigen)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_sim_core rossini_sim_nodelets
  CATKIN_DEPENDS geometry_msgs nodelet roscpp rosgraph_msgs rossini_core rossini_msgs rossini_ros sensor_msgs std_msgs
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free cores (gtested without a master).
add_library(rossini_sim_core
  src/robot_simulator.cpp
  src/depth_camera_simulator.cpp
  src/human_script.cpp
  src/human_simulator.cpp
  src/task_motion.cpp
)
target_link_libraries(rossini_sim_core ${catkin_LIBRARIES})
add_dependencies(rossini_sim_core ${catkin_EXPORTED_TARGETS})

# Nodes and nodelets: thin ROS wrappers.
add_executable(robot_sim src/nodes/robot_sim_node.cpp)
target_link_libraries(robot_sim rossini_sim_core ${catkin_LIBRARIES})
add_dependencies(robot_sim ${catkin_EXPORTED_TARGETS})

add_executable(sim_clock src/nodes/sim_clock_node.cpp)
target_link_libraries(sim_clock ${catkin_LIBRARIES})
add_dependencies(sim_clock ${catkin_EXPORTED_TARGETS})

add_executable(human_sim src/nodes/human_sim_node.cpp)
target_link_libraries(human_sim rossini_sim_core ${catkin_LIBRARIES})
add_dependencies(human_sim ${catkin_EXPORTED_TARGETS})

add_executable(goal_cycler src/nodes/goal_cycler_node.cpp)
target_link_libraries(goal_cycler ${catkin_LIBRARIES})
add_dependencies(goal_cycler ${catkin_EXPORTED_TARGETS})

add_library(rossini_sim_nodelets src/nodelets/depth_camera_nodelet.cpp)
target_link_libraries(rossini_sim_nodelets rossini_sim_core ${catkin_LIBRARIES})
add_dependencies(rossini_sim_nodelets ${catkin_EXPORTED_TARGETS})


install(TARGETS rossini_sim_core rossini_sim_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS robot_sim sim_clock human_sim goal_cycler RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config humans DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

catkin_install_python(PROGRAMS scripts/fault_injector.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Benchmark (built, not run by the tests).
    add_executable(bench_sim bench/bench_sim.cpp)
  target_link_libraries(bench_sim rossini_sim_core ${catkin_LIBRARIES})
  target_compile_definitions(bench_sim PRIVATE ROSSINI_DESCRIPTION_DIR="${rossini_description_SOURCE_PREFIX}")
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/sim.launch)
  set(SIM_TEST_DEFINITIONS
    ROSSINI_DESCRIPTION_DIR="${rossini_description_SOURCE_PREFIX}"
    SIM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")

  foreach(t robot_simulator depth_camera_simulator human_simulator injected_faults)
    rossini_add_gtest(test_${t} test/test_${t}.cpp LIBRARIES rossini_sim_core DEFINITIONS ${SIM_TEST_DEFINITIONS})
  endforeach()

  add_rostest_gtest(test_robot_sim_watchdog test/robot_sim_watchdog.test test/test_robot_sim_watchdog.cpp)
  target_link_libraries(test_robot_sim_watchdog ${catkin_LIBRARIES})
  add_dependencies(test_robot_sim_watchdog robot_sim sim_clock ${catkin_EXPORTED_TARGETS})

  add_rostest(test/hz_joint_states.test DEPENDENCIES robot_sim sim_clock)
  add_rostest(test/hz_clock.test DEPENDENCIES sim_clock)
  add_rostest_gtest(test_sim_clock_gate test/sim_clock_gate.test test/test_sim_clock_gate.cpp)
  target_link_libraries(test_sim_clock_gate ${catkin_LIBRARIES})
  add_dependencies(test_sim_clock_gate sim_clock ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_sim_outputs test/sim_cell.test test/test_sim_outputs.cpp)
  target_link_libraries(test_sim_outputs ${catkin_LIBRARIES})
  add_dependencies(test_sim_outputs rossini_sim_nodelets robot_sim human_sim sim_clock ${catkin_EXPORTED_TARGETS})
endif()

# catkin_lint: the benchmarks and test helpers above are built with the tests and read the source tree
# (cells, jobs, references), so they are not installed; every other executable is.
#catkin_lint: ignore uninstalled_target
