<?xml version="1.0"?>
<package format="2">
  <name>rossini_control_msgs</name>
  <version>0.1.0</version>
  <description>The FollowJointTrajectory action of ros_control and MoveIt, field for field as control_msgs 1.5
    defines it (so its MD5 sums are control_msgs' and a control_msgs client talks to rossini's server), for
    distributions without control_msgs (Debian 12). Kept apart from rossini_msgs so that rossini's Python
    tools need no trajectory_msgs Python module.</description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>actionlib_msgs</depend>
  <depend>trajectory_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
