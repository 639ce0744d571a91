<?xml version="1.0"?>
<package format="2">
  <name>rossini_mobile</name>
  <version>0.1.0</version>
  <description>
    Controllers of rossini for mobile manipulators (thesis chapter 6): the CBF-QP controller of section 6.2
    for a differential-drive base with an arm (human follow, safety, base orientation and manipulability
    control barrier functions in one OSQP problem per control cycle), as a ROS-free library and a nodelet.
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>rossini_core</depend>
  <depend>rossini_execution</depend>
  <depend>rossini_msgs</depend>
  <depend>rossini_ros</depend>
  <depend>rossini_description</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>eigen</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rossini_sim</test_depend>
  <test_depend>rossini_rs4</test_depend>
  <test_depend>rosgraph_msgs</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
