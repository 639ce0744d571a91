cmake_minimum_required(VERSION 3.10)
project(rossini_bringup)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# Runs one composed launch on a loopback port of its own and watches it (./rossini demo, the system suites)
catkin_install_python(PROGRAMS scripts/launch_runner.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# The reports and tables of ./rossini demo and replay, run on a run's output directory (rosrun rossini_bringup ...),
# with the modules they share (installed beside them, where they find each other)
catkin_install_python(PROGRAMS
  scripts/lab_report.py scripts/use_case_report.py scripts/workshift_report.py scripts/cbf_report.py
  scripts/predictable_report.py scripts/replay_summary.py scripts/flexible_table.py scripts/composition_row.py
  scripts/demo_performance.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/t_res_table.py scripts/task_stop.py scripts/alpha_distance.py scripts/workshift_checks.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/rossini.launch)
endif()
