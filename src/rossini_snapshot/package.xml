<?xml version="1.0"?>
<package format="2">
  <name>rossini_snapshot</name>
  <version>0.1.0</version>
  <description>
    Off-screen rviz renderer for rossini: renders the cell (robot model, cell geometry, human capsules,
    camera clouds) with librviz under Xvfb and writes PNG snapshots on a service call or at given sim
    times, with an overlay of sim time, active tasks, alpha and d_min. Also holds the cell_markers and
    capsule_markers helpers that turn a cell file and capsule arrays into rviz markers.
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>rviz</depend>
  <depend>rossini_msgs</depend>
  <depend>rossini_ros</depend>
  <depend>rossini_core</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>urdf</depend>
  <depend>qtbase5-dev</depend>
  <exec_depend>rossini_description</exec_depend>
  <exec_depend>xvfb</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <exec_depend>rospy</exec_depend>  <!-- scripts/run_recorder.py -->
  <exec_depend>rosbag</exec_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-matplotlib</test_depend>
  <test_depend>gtest</test_depend>
</package>
