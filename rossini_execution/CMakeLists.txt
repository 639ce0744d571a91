cmake_minimum_required(VERSION 3.10)
project(rossini_execution)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rossini_core rossini_msgs rossini_control_msgs rossini_ros rossini_description roscpp roslib nodelet pluginlib actionlib
  diagnostic_updater dynamic_reconfigure
  std_msgs std_srvs sensor_msgs)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})

# Tuning values that are not safety limits, changed at run time (alpha_min, beta replans, horizon rate)
generate_dynamic_reconfigure_options(cfg/ExecutionTuning.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_execution_core
  CATKIN_DEPENDS rossini_core rossini_msgs rossini_control_msgs rossini_ros roscpp nodelet actionlib dynamic_reconfigure sensor_msgs std_msgs std_srvs
)

# ROS-free core
add_library(rossini_execution_core src/trajectory_scaler.cpp src/collision_checker.cpp src/joint_space_planner.cpp
  src/time_parametrization.cpp src/dynamic_planner.cpp src/braking_envelope.cpp src/execution_controller.cpp src/motion_supervisor.cpp
  src/task_execution.cpp src/ground_truth_check.cpp src/execution_health.cpp)
target_include_directories(rossini_execution_core PUBLIC include)
target_link_libraries(rossini_execution_core ${rossini_core_LIBRARIES} ${OMPL_LIBRARIES} fcl)

# Nodelet (thin ROS wrapper) and the same in a process of its own
add_library(rossini_execution_nodelets src/nodelets/execution_nodelet.cpp)
target_link_libraries(rossini_execution_nodelets rossini_execution_core ${catkin_LIBRARIES})
add_dependencies(rossini_execution_nodelets ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_gencfg)
add_executable(execution src/nodes/execution_node.cpp)
target_link_libraries(execution ${catkin_LIBRARIES})
add_dependencies(execution rossini_execution_nodelets)
# The safety invariant of a composed simulated run against the simulator's ground truth
add_executable(ground_truth_monitor src/nodes/ground_truth_monitor_node.cpp)
target_link_libraries(ground_truth_monitor rossini_execution_core ${catkin_LIBRARIES})
add_dependencies(ground_truth_monitor ${catkin_EXPORTED_TARGETS})


install(TARGETS rossini_execution_core rossini_execution_nodelets ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS execution ground_truth_monitor RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/flexible_execution_experiment.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Benchmark (run by ./rossini bench, not by the tests)
    add_executable(bench_execution bench/bench_execution.cpp)
  target_link_libraries(bench_execution rossini_execution_core)
  target_compile_definitions(bench_execution PRIVATE ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../rossini_description")
  set(EXECUTION_TEST_DEFINITIONS ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../rossini_description")
  foreach(t trajectory_scaler braking_envelope dynamic_planner joint_space_planner ground_truth_check execution_health)
    rossini_add_gtest(test_${t} test/test_${t}.cpp LIBRARIES rossini_execution_core DEFINITIONS ${EXECUTION_TEST_DEFINITIONS})
  endforeach()
  rossini_add_gtest(test_time_parametrization test/test_time_parametrization.cpp LIBRARIES rossini_execution_core)
  find_package(rossini_sim REQUIRED)  # the closed-loop tests integrate the commands with the simulated robot
  find_package(rostest REQUIRED)
  foreach(t execution_controller task_execution)
    rossini_add_gtest(test_${t} test/test_${t}.cpp LIBRARIES rossini_execution_core ${rossini_sim_LIBRARIES}
      SYSTEM_INCLUDES ${rossini_sim_INCLUDE_DIRS} DEFINITIONS ${EXECUTION_TEST_DEFINITIONS})
  endforeach()
  # The RS4 channel's invariant: depth cameras -> RS4's core -> the controller -> the robot, in one process.
  find_package(rossini_rs4 REQUIRED)
  rossini_add_gtest(test_rs4_channel_invariant test/test_rs4_channel_invariant.cpp
    LIBRARIES rossini_execution_core ${rossini_sim_LIBRARIES} ${rossini_rs4_LIBRARIES}
    SYSTEM_INCLUDES ${rossini_sim_INCLUDE_DIRS} ${rossini_rs4_INCLUDE_DIRS} DEFINITIONS ${EXECUTION_TEST_DEFINITIONS})
  add_rostest_gtest(test_safety_invariant test/safety_invariant.test test/test_safety_invariant.cpp)
  target_include_directories(test_safety_invariant SYSTEM PRIVATE ${rossini_sim_INCLUDE_DIRS})
  target_link_libraries(test_safety_invariant ${rossini_sim_LIBRARIES} ${catkin_LIBRARIES})
  add_dependencies(test_safety_invariant rossini_execution_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_execution_inputs test/execution_inputs.test test/test_execution_inputs.cpp)
  target_include_directories(test_execution_inputs SYSTEM PRIVATE ${rossini_sim_INCLUDE_DIRS})
  target_link_libraries(test_execution_inputs rossini_execution_core ${rossini_sim_LIBRARIES} ${catkin_LIBRARIES})
  add_dependencies(test_execution_inputs rossini_execution_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_follow_joint_trajectory test/follow_joint_trajectory.test test/test_follow_joint_trajectory.cpp)
  target_include_directories(test_follow_joint_trajectory SYSTEM PRIVATE ${rossini_sim_INCLUDE_DIRS})
  target_link_libraries(test_follow_joint_trajectory rossini_execution_core ${rossini_sim_LIBRARIES} ${catkin_LIBRARIES})
  add_dependencies(test_follow_joint_trajectory rossini_execution_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_two_namespaces test/two_namespaces.test test/test_two_namespaces.cpp)
  target_include_directories(test_two_namespaces SYSTEM PRIVATE ${rossini_sim_INCLUDE_DIRS})
  target_link_libraries(test_two_namespaces rossini_execution_core ${rossini_sim_LIBRARIES} ${catkin_LIBRARIES})
  add_dependencies(test_two_namespaces rossini_execution_nodelets ${catkin_EXPORTED_TARGETS})
endif()

# catkin_lint: the benchmarks and test helpers above are built with the tests and read the source tree
# (cells, jobs, references), so they are not installed; every other executable is.
#catkin_lint: ignore uninstalled_target
