<?xml version="1.0"?>
<package format="2">
  <name>rossini_ros</name>
  <version>0.1.0</version>
  <description>
    The ROS side shared by every rossini layer: the topic names, the parameter helpers, and the conversions
    between messages and rossini_core types (JointState to q by one rule for missing and non-finite values,
    Capsule and CapsuleArray to core capsules, capsule markers).
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>nodelet</depend>           <!-- nodelet_main.h -->
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rossini_msgs</depend>
  <depend>rossini_core</depend>
  <depend>tf2_ros</depend>        <!-- robot_bases.h -->
  <depend>tf2_eigen</depend>
  <depend>geometry_msgs</depend>
  <test_depend>gtest</test_depend>
</package>
