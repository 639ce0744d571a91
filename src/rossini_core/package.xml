<?xml version="1.0"?>
<package format="3">
  <name>rossini_core</name>
  <version>0.1.0</version>
  <description>
    ROS-free algorithms of rossini: capsule geometry, ISO/TS 15066 speed and separation monitoring,
    URDF kinematic chains (KDL), joint-space paths, description loaders and solver wrappers (GLPK, OSQP).
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <!-- KDL and urdfdom have different rosdep keys on Noetic (ros/rosdistro's base.yaml) and on Debian's own ROS
       (python3-rosdep2's debian.yaml, where ROS_DISTRO is "Debian"). -->
  <depend condition="$ROS_DISTRO == noetic">liborocos-kdl-dev</depend>
  <depend condition="$ROS_DISTRO == noetic">liburdfdom-dev</depend>
  <depend condition="$ROS_DISTRO != noetic">orocos_kdl</depend>
  <depend condition="$ROS_DISTRO != noetic">urdfdom</depend>
  <depend>yaml-cpp</depend>
  <depend>glpk</depend>
  <test_depend>gtest</test_depend>
</package>
