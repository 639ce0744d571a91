cmake_minimum_required(VERSION 3.10)
project(rossini_rs4)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  rossini_core rossini_msgs rossini_ros rossini_description roscpp roslib nodelet pluginlib std_msgs std_srvs sensor_msgs
  geometry_msgs visualization_msgs diagnostic_updater tf2_ros tf2_eigen)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
# PCL: only the components the core uses (search, kdtree, segmentation); PCL stays in separation_monitor.cpp.
find_package(PCL REQUIRED COMPONENTS common kdtree search segmentation)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_rs4_core
  CATKIN_DEPENDS geometry_msgs nodelet roscpp rossini_core rossini_msgs rossini_ros sensor_msgs std_msgs std_srvs
    visualization_msgs
  DEPENDS OCTOMAP
)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ROS-free core (gtested without a master; links no ROS library).
add_library(rossini_rs4_core src/separation_monitor.cpp src/cloud_set_assembler.cpp)
target_link_libraries(rossini_rs4_core ${rossini_core_LIBRARIES} ${OCTOMAP_LIBRARIES} ${PCL_LIBRARIES})

add_library(rossini_rs4_nodelets src/nodelets/separation_monitor_nodelet.cpp)
target_link_libraries(rossini_rs4_nodelets rossini_rs4_core ${catkin_LIBRARIES})
add_dependencies(rossini_rs4_nodelets ${catkin_EXPORTED_TARGETS})

add_executable(separation_monitor src/nodes/separation_monitor_node.cpp)
target_link_libraries(separation_monitor ${catkin_LIBRARIES})
add_dependencies(separation_monitor rossini_rs4_nodelets)

install(TARGETS rossini_rs4_core rossini_rs4_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS separation_monitor RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rossini_sim REQUIRED)  # test_rs4_inputs and the benchmark play the simulated cameras
  # Benchmark (run by ./rossini bench, not by the tests; reads the source tree's cells, so it is not installed)
    add_executable(bench_rs4 bench/bench_rs4.cpp)
  target_include_directories(bench_rs4 SYSTEM PRIVATE ${rossini_sim_INCLUDE_DIRS})
  target_link_libraries(bench_rs4 rossini_rs4_core ${rossini_sim_LIBRARIES} ${catkin_LIBRARIES} ${OCTOMAP_LIBRARIES})
  target_compile_definitions(bench_rs4 PRIVATE ROSSINI_DESCRIPTION_DIR="${rossini_description_SOURCE_PREFIX}")
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/rs4.launch)
  rossini_add_gtest(test_separation_monitor test/test_separation_monitor.cpp LIBRARIES rossini_rs4_core
    DEFINITIONS ROSSINI_DESCRIPTION_DIR="${rossini_description_SOURCE_PREFIX}")
  rossini_add_gtest(test_cloud_set_assembler test/test_cloud_set_assembler.cpp LIBRARIES rossini_rs4_core)
  add_rostest(test/rs4_sim.test DEPENDENCIES rossini_rs4_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_rs4_inputs test/rs4_inputs.test test/test_rs4_inputs.cpp)
  target_include_directories(test_rs4_inputs SYSTEM PRIVATE ${rossini_sim_INCLUDE_DIRS})
  target_link_libraries(test_rs4_inputs ${rossini_sim_LIBRARIES} ${catkin_LIBRARIES} ${OCTOMAP_LIBRARIES})
  target_compile_definitions(test_rs4_inputs PRIVATE ROSSINI_DESCRIPTION_DIR="${rossini_description_SOURCE_PREFIX}")
  add_dependencies(test_rs4_inputs separation_monitor rossini_rs4_nodelets ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_load_failures test/load_failures.test test/test_load_failures.cpp)
  target_link_libraries(test_load_failures ${catkin_LIBRARIES})
  add_dependencies(test_load_failures rossini_rs4_nodelets rossini_sim_nodelets ${catkin_EXPORTED_TARGETS})
endif()

# catkin_lint: the benchmarks and test helpers above are built with the tests and read the source tree
# (cells, jobs, references), so they are not installed; every other executable is.
#catkin_lint: ignore uninstalled_target
