cmake_minimum_required(VERSION 3.10)
project(rossini_system)
find_package(catkin REQUIRED)
catkin_package()
# No add_rostest: the suites here run for minutes; ./rossini test runs them with rostest after the package suites.
