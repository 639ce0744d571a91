cmake_minimum_required(VERSION 3.10)
project(rossini_cognitive)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rossini_core rossini_msgs rossini_ros roscpp actionlib std_msgs
  diagnostic_updater)
find_package(yaml-cpp REQUIRED)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_cognitive_core rossini_cognitive_ros
  CATKIN_DEPENDS rossini_core rossini_msgs rossini_ros roscpp actionlib std_msgs
)

# ROS-free core: job model, task assignment, the dynamic and AND/OR schedulers (links no ROS library).
add_library(rossini_cognitive_core src/job.cpp src/task_assigner.cpp src/dynamic_scheduler.cpp
  src/scheduling_strategies.cpp src/job_simulation.cpp src/run_record.cpp src/scheduler_checkpoint.cpp src/andor_graph.cpp src/andor_scheduler.cpp
  src/scheduler_health.cpp)
target_include_directories(rossini_cognitive_core PUBLIC include)
target_link_libraries(rossini_cognitive_core ${rossini_core_LIBRARIES} yaml-cpp)

# The ROS side shared by the scheduler nodes: task events, the human's task, the ExecuteTask client.
add_library(rossini_cognitive_ros src/ros_interface.cpp)
target_include_directories(rossini_cognitive_ros PUBLIC include)
target_link_libraries(rossini_cognitive_ros ${catkin_LIBRARIES})
add_dependencies(rossini_cognitive_ros ${catkin_EXPORTED_TARGETS})

add_executable(assign src/nodes/assign_main.cpp)
target_link_libraries(assign rossini_cognitive_core)
add_executable(simulate_job src/nodes/simulate_job_main.cpp)
target_link_libraries(simulate_job rossini_cognitive_core)
catkin_install_python(PROGRAMS tools/gantt.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ROS nodes (thin wrappers over the core)
add_executable(scheduler_node src/nodes/scheduler_node.cpp)
target_link_libraries(scheduler_node rossini_cognitive_core rossini_cognitive_ros)
add_executable(andor_scheduler_node src/nodes/andor_scheduler_node.cpp)
target_link_libraries(andor_scheduler_node rossini_cognitive_core rossini_cognitive_ros)
add_executable(human_agent src/nodes/human_agent_node.cpp)
target_link_libraries(human_agent rossini_cognitive_core ${catkin_LIBRARIES})
add_dependencies(human_agent ${catkin_EXPORTED_TARGETS})
add_executable(hmi src/nodes/hmi_main.cpp)
target_link_libraries(hmi ${catkin_LIBRARIES})
add_dependencies(hmi ${catkin_EXPORTED_TARGETS})

install(TARGETS rossini_cognitive_core rossini_cognitive_ros assign simulate_job scheduler_node andor_scheduler_node human_agent hmi
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY jobs launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Benchmark (run by ./rossini bench, not by the tests; reads the source tree's jobs, so it is not installed)
    add_executable(bench_cognitive bench/bench_cognitive.cpp)
  target_link_libraries(bench_cognitive rossini_cognitive_core)
  target_compile_definitions(bench_cognitive PRIVATE ROSSINI_JOBS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/jobs")
  set(JOBS_DIR ROSSINI_JOBS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/jobs")
  foreach(t job andor dynamic_scheduler scheduler_checkpoint scheduler_health)
    rossini_add_gtest(test_${t} test/test_${t}.cpp LIBRARIES rossini_cognitive_core DEFINITIONS ${JOBS_DIR})
  endforeach()
  rossini_add_gtest(test_task_assigner test/test_task_assigner.cpp LIBRARIES rossini_cognitive_core
    DEFINITIONS ${JOBS_DIR} ASSIGN_EXE="$<TARGET_FILE:assign>")
  add_dependencies(test_task_assigner assign)
    add_executable(fake_execution_server test/fake_execution_server.cpp)
  target_link_libraries(fake_execution_server rossini_cognitive_core ${catkin_LIBRARIES})
  add_dependencies(fake_execution_server ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests fake_execution_server scheduler_node andor_scheduler_node human_agent hmi)
  find_package(rostest REQUIRED)
  add_rostest(test/scheduler_lab_penalty.test)
  add_rostest(test/scheduler_lab_baseline.test)
  add_rostest(test/hmi.test)
  add_rostest(test/scheduler_restart.test)
  add_rostest(test/andor_skills.test)
  add_rostest(test/andor_substitution.test)
  add_rostest(test/andor_errors.test)
  add_rostest(test/andor_parallel.test)
  add_rostest(test/scheduler_diagnostics.test)
  add_rostest(test/andor_diagnostics.test)
  add_rostest_gtest(test_robot_task_client test/robot_task_client.test test/test_robot_task_client.cpp)
  target_link_libraries(test_robot_task_client rossini_cognitive_ros ${catkin_LIBRARIES})
  add_dependencies(test_robot_task_client ${catkin_EXPORTED_TARGETS})
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
endif()

# catkin_lint: the benchmarks and test helpers above are built with the tests and read the source tree
# (cells, jobs, references), so they are not installed; every other executable is.
#catkin_lint: ignore uninstalled_target
