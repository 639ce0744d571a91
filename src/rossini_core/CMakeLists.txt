cmake_minimum_required(VERSION 3.10)
project(rossini_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)

# OSQP is fetched and built static by `./rossini setup` (pinned in deps/osqp.env).
set(ROSSINI_OSQP_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../.deps/osqp/install" CACHE PATH "OSQP install prefix")
find_library(OSQP_LIBRARY NAMES libosqp.a PATHS "${ROSSINI_OSQP_ROOT}/lib" NO_DEFAULT_PATH)
find_path(OSQP_INCLUDE_DIR osqp.h PATHS "${ROSSINI_OSQP_ROOT}/include/osqp" NO_DEFAULT_PATH)
if(NOT OSQP_LIBRARY OR NOT OSQP_INCLUDE_DIR)
  message(FATAL_ERROR "OSQP not found under ROSSINI_OSQP_ROOT=${ROSSINI_OSQP_ROOT}: run ./rossini setup")
endif()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES rossini_core
  DEPENDS EIGEN3 orocos_kdl urdfdom
  CFG_EXTRAS rossini_core-extras.cmake  # rossini_add_gtest()
)

add_library(rossini_core
  src/geometry.cpp
  src/ssm.cpp
  src/path.cpp
  src/kinematics.cpp
  src/link_capsules.cpp
  src/description.cpp
  src/yaml_field.cpp
  src/atomic_file.cpp
  src/linear_program.cpp
  src/quadratic_program.cpp
  src/projection_qp.cpp
)
target_include_directories(rossini_core PUBLIC include)
# The external include directories reach other packages through catkin_package(DEPENDS ...).
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS} ${GLPK_INCLUDE_DIR})
target_include_directories(rossini_core SYSTEM PRIVATE ${OSQP_INCLUDE_DIR})
target_link_libraries(rossini_core ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES} yaml-cpp ${GLPK_LIBRARY} ${OSQP_LIBRARY} dl)

install(TARGETS rossini_core ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  include(cmake/rossini_core-extras.cmake)
  foreach(t geometry ssm kinematics path solvers description_loaders input_guards)
    rossini_add_gtest(test_${t} test/test_${t}.cpp LIBRARIES rossini_core)
  endforeach()
endif()
