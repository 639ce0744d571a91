cmake_minimum_required(VERSION 3.10)
project(rossini_system)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rossini_core rossini_cognitive rossini_perception rossini_sim rossini_ros
  rossini_msgs sensor_msgs)
find_package(yaml-cpp REQUIRED)
catkin_package()
# No add_rostest: the suites here run for minutes; ./rossini test runs them with rostest after the package suites.

# The parser fuzzer of every layer's file loaders and message conversions (run by ./rossini bench, not a test)
add_executable(bench_parsers bench/bench_parsers.cpp)
target_include_directories(bench_parsers SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(bench_parsers ${catkin_LIBRARIES} yaml-cpp)
target_compile_definitions(bench_parsers PRIVATE ROSSINI_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
add_dependencies(bench_parsers ${catkin_EXPORTED_TARGETS})

# catkin_lint: this package is the source tree's system suites (rostest runs check_*.py from here) and the
# parser fuzzer of ./rossini bench; none of it is installed.
#catkin_lint: ignore uninstalled_target uninstalled_script
