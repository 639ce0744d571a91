cmake_minimum_required(VERSION 3.10)
project(rossini_mobile)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rossini_core rossini_execution rossini_msgs rossini_ros rossini_description roscpp
  nodelet
  pluginlib sensor_msgs std_msgs std_srvs)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_mobile_core rossini_mobile_nodelets
  CATKIN_DEPENDS rossini_core rossini_execution rossini_msgs rossini_ros roscpp nodelet sensor_msgs std_msgs std_srvs
)

# ROS-free core: the CBF-QP controller of thesis section 6.2, the tubes of cubes and the optimizer of section 6.1
add_library(rossini_mobile_core src/cbf_controller.cpp src/cube_tube.cpp src/predictable_optimizer.cpp)
target_include_directories(rossini_mobile_core PUBLIC include)
target_link_libraries(rossini_mobile_core ${rossini_core_LIBRARIES} ${rossini_execution_LIBRARIES})

# Nodelet (thin ROS wrapper) and the same in a process of its own
add_library(rossini_mobile_nodelets src/nodelets/cbf_nodelet.cpp src/nodelets/predictable_nodelet.cpp)
target_link_libraries(rossini_mobile_nodelets rossini_mobile_core ${catkin_LIBRARIES})
add_dependencies(rossini_mobile_nodelets ${catkin_EXPORTED_TARGETS})
add_executable(cbf_controller src/nodes/cbf_node.cpp)
target_link_libraries(cbf_controller ${catkin_LIBRARIES})
add_dependencies(cbf_controller rossini_mobile_nodelets)


install(TARGETS rossini_mobile_core rossini_mobile_nodelets ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS cbf_controller RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The experiment driver of the transport of section 6.2.5 (rossini_bringup/launch/cbf.launch)
catkin_install_python(PROGRAMS scripts/cbf_transport.py scripts/predictable_experiment.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Benchmark (run by ./rossini bench, not by the tests)
    add_executable(bench_cbf bench/bench_cbf.cpp)
  target_link_libraries(bench_cbf rossini_mobile_core)
  target_compile_definitions(bench_cbf PRIVATE ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../rossini_description")
    add_executable(bench_cube_tube bench/bench_cube_tube.cpp)
  target_link_libraries(bench_cube_tube rossini_mobile_core)
  target_compile_definitions(bench_cube_tube PRIVATE ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../rossini_description")
    add_executable(bench_predictable bench/bench_predictable.cpp)
  target_link_libraries(bench_predictable rossini_mobile_core)
  target_compile_definitions(bench_predictable PRIVATE ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../rossini_description")
  set(MOBILE_TEST_DEFINITIONS ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../rossini_description")
  rossini_add_gtest(test_cbf_controller test/test_cbf_controller.cpp LIBRARIES rossini_mobile_core
    DEFINITIONS ${MOBILE_TEST_DEFINITIONS})
  rossini_add_gtest(test_cube_tube test/test_cube_tube.cpp LIBRARIES rossini_mobile_core
    DEFINITIONS ${MOBILE_TEST_DEFINITIONS})
  rossini_add_gtest(test_predictable_optimizer test/test_predictable_optimizer.cpp LIBRARIES rossini_mobile_core
    DEFINITIONS ${MOBILE_TEST_DEFINITIONS})
  find_package(rossini_sim REQUIRED)  # the closed-loop tests integrate the commands with the simulated robot
  find_package(rostest REQUIRED)
  rossini_add_gtest(test_cbf_closed_loop test/test_cbf_closed_loop.cpp LIBRARIES rossini_mobile_core ${rossini_sim_LIBRARIES}
    SYSTEM_INCLUDES ${rossini_sim_INCLUDE_DIRS} DEFINITIONS ${MOBILE_TEST_DEFINITIONS})
  find_package(rossini_rs4 REQUIRED)  # RS4 on the simulated cameras with the base driving
  rossini_add_gtest(test_rs4_mobile_base test/test_rs4_mobile_base.cpp
    LIBRARIES rossini_mobile_core ${rossini_sim_LIBRARIES} ${rossini_rs4_LIBRARIES}
    SYSTEM_INCLUDES ${rossini_sim_INCLUDE_DIRS} ${rossini_rs4_INCLUDE_DIRS} DEFINITIONS ${MOBILE_TEST_DEFINITIONS})
  # The nodelet in lock step with a simulated robot and a scripted operator (rostest, sim time)
  add_rostest_gtest(test_cbf_nodelet test/cbf_nodelet.test test/test_cbf_nodelet.cpp)
  target_include_directories(test_cbf_nodelet SYSTEM PRIVATE ${rossini_sim_INCLUDE_DIRS})
  target_link_libraries(test_cbf_nodelet rossini_mobile_core ${rossini_sim_LIBRARIES} ${catkin_LIBRARIES})
  target_compile_definitions(test_cbf_nodelet PRIVATE ${MOBILE_TEST_DEFINITIONS})
  add_dependencies(test_cbf_nodelet rossini_mobile_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_predictable_nodelet test/predictable_nodelet.test test/test_predictable_nodelet.cpp)
  target_include_directories(test_predictable_nodelet SYSTEM PRIVATE ${rossini_sim_INCLUDE_DIRS})
  target_link_libraries(test_predictable_nodelet rossini_mobile_core ${rossini_sim_LIBRARIES} ${catkin_LIBRARIES})
  target_compile_definitions(test_predictable_nodelet PRIVATE ${MOBILE_TEST_DEFINITIONS})
  add_dependencies(test_predictable_nodelet rossini_mobile_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest(test/predictable_nodelet_progress.test DEPENDENCIES test_predictable_nodelet)
endif()

# catkin_lint: the benchmarks and test helpers above are built with the tests and read the source tree
# (cells, jobs, references), so they are not installed; every other executable is.
#catkin_lint: ignore uninstalled_target
