<?xml version="1.0"?>
<package format="2">
  <name>rossini_rs4</name>
  <version>0.1.0</version>
  <description>
    RS4 layer (thesis section 4.2.1): fuses the depth clouds into an OctoMap voxel map of the monitored
    volume, labels robot / background / human / occluded voxels, and publishes the human-robot separation,
    n_RH (eq. 4.1), the ISO/TS 15066 speed limit (eq. 3.14) and a latched safe stop.
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>rossini_core</depend>
  <depend>rossini_msgs</depend>
  <depend>rossini_ros</depend>
  <depend>rossini_description</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>octomap</depend>
  <depend>libpcl-all-dev</depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rossini_sim</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
