<?xml version="1.0"?>
<package format="2">
  <name>rossini_perception</name>
  <version>0.1.0</version>
  <description>
    Perception layer of rossini (thesis section 4.2.2, sections 2.7 and 4.3): dynamic safety shells (human
    capsules from the tracked skeleton fused with the RS4 human voxels, robot capsules with speed padding),
    human monitoring (work areas of eq. 4.2, task progress by open-end DTW) and the semantic scene map.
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
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>diagnostic_updater</depend>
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
