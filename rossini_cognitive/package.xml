<?xml version="1.0"?>
<package format="2">
  <name>rossini_cognitive</name>
  <version>0.1.0</version>
  <description>
    Cognitive layer of rossini (thesis chapter 2, section 4.2.3): job files, the task assignment MILP (2.3)
    with job-quality metrics solved with GLPK, and (to come) the dynamic schedulers.
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>rossini_core</depend>
  <depend>rossini_msgs</depend>
  <depend>rossini_ros</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>std_msgs</depend>
  <depend>diagnostic_updater</depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>diagnostic_msgs</test_depend>  <!-- check_scheduler_diagnostics.py -->
  <test_depend>rossini_sim</test_depend>
  <depend>yaml-cpp</depend>
  <depend>glpk</depend>
  <test_depend>gtest</test_depend>
</package>
