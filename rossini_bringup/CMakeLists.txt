cmake_minimum_required(VERSION 3.10)
project(rossini_bringup)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# Runs one composed launch on a loopback port of its own and watches it (./rossini demo, the system suites)
catkin_install_python(PROGRAMS scripts/launch_runner.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/rossini.launch)
endif()
