cmake_minimum_required(VERSION 3.10)
project(rossini_description)

set(CMAKE_CXX_STANDARD 17)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
if(CATKIN_ENABLE_TESTING)
  find_package(catkin REQUIRED COMPONENTS rossini_core)
endif()
catkin_package()

install(DIRECTORY urdf robots human cells DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS tools/datalogic_goals.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_program(CHECK_URDF check_urdf REQUIRED)
  rossini_add_gtest(test_descriptions test/test_descriptions.cpp LIBRARIES ${catkin_LIBRARIES}
    SYSTEM_INCLUDES ${catkin_INCLUDE_DIRS} DEFINITIONS ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}" CHECK_URDF="${CHECK_URDF}")
  # rossini_core's link capsules from a URDF of a cell's own (rossini's UR10e without its capsule names among them)
  rossini_add_gtest(test_link_capsules test/test_link_capsules.cpp LIBRARIES ${catkin_LIBRARIES}
    SYSTEM_INCLUDES ${catkin_INCLUDE_DIRS} DEFINITIONS ROSSINI_DESCRIPTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
