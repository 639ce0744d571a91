cmake_minimum_required(VERSION 3.10)
project(rossini_mobile)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rossini_core rossini_description)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_mobile_core
  CATKIN_DEPENDS rossini_core
)

# ROS-free core: the CBF-QP controller of thesis section 6.2
add_library(rossini_mobile_core src/cbf_controller.cpp)
target_include_directories(rossini_mobile_core PUBLIC include)
target_link_libraries(rossini_mobile_core ${rossini_core_LIBRARIES})

# Benchmark (run by ./rossini bench, not by the tests)
add_executable(bench_cbf bench/bench_cbf.cpp)
target_link_libraries(bench_cbf rossini_mobile_core)
target_compile_definitions(bench_cbf PRIVATE ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../rossini_description")

install(TARGETS rossini_mobile_core ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  set(MOBILE_TEST_DEFINITIONS ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../rossini_description")
  rossini_add_gtest(test_cbf_controller test/test_cbf_controller.cpp LIBRARIES rossini_mobile_core
    DEFINITIONS ${MOBILE_TEST_DEFINITIONS})
  find_package(rossini_sim REQUIRED)  # the closed-loop test integrates the commands with the simulated robot
  rossini_add_gtest(test_cbf_closed_loop test/test_cbf_closed_loop.cpp LIBRARIES rossini_mobile_core ${rossini_sim_LIBRARIES}
    SYSTEM_INCLUDES ${rossini_sim_INCLUDE_DIRS} DEFINITIONS ${MOBILE_TEST_DEFINITIONS})
endif()
