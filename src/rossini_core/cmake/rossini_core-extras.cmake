# CMake helpers of the rossini workspace, available to every package that finds rossini_core as a catkin
# component (catkin_package CFG_EXTRAS of rossini_core).

# rossini_add_gtest(<target> <source>... [LIBRARIES <lib>...] [SYSTEM_INCLUDES <dir>...]
#                   [DEFINITIONS <definition>...])
# A gtest run by catkin's run_tests, linked with gtest_main and LIBRARIES, with SYSTEM_INCLUDES as system
# include directories (their warnings are not ours) and DEFINITIONS as private compile definitions. Does
# nothing when catkin did not make the target (testing disabled or no gtest).
function(rossini_add_gtest target)
  cmake_parse_arguments(ARG "" "" "LIBRARIES;SYSTEM_INCLUDES;DEFINITIONS" ${ARGN})
  catkin_add_gtest(${target} ${ARG_UNPARSED_ARGUMENTS})
  if(NOT TARGET ${target})
    return()
  endif()
  target_link_libraries(${target} ${ARG_LIBRARIES} gtest_main)
  if(ARG_SYSTEM_INCLUDES)
    target_include_directories(${target} SYSTEM PRIVATE ${ARG_SYSTEM_INCLUDES})
  endif()
  if(ARG_DEFINITIONS)
    target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
  endif()
endfunction()
