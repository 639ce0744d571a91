<?xml version="1.0"?>
<package format="2">
  <name>rossini_msgs</name>
  <version>0.1.0</version>
  <description>Messages, services and actions between the layers of the rossini Safety Aware Control Architecture.</description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
