<?xml version="1.0"?>
<package format="2">
  <name>rossini_description</name>
  <version>0.1.0</version>
  <description>
    Robot models (URDF with capsule collision geometry, limits), the human capsule skeleton and the cells of
    the thesis' experiments (geometry, work areas, cameras, task-to-goal database) for rossini.
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>python3-numpy</exec_depend>  <!-- tools/datalogic_goals.py -->
  <test_depend>rossini_core</test_depend>
  <test_depend>liburdfdom-tools</test_depend>
  <test_depend>gtest</test_depend>
</package>
