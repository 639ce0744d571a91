<?xml version="1.0"?>
<package format="2">
  <name>rossini_sim</name>
  <version>0.1.0</version>
  <description>
    Simulated collaborative cell for rossini: kinematic robot simulator (joint velocity/position and
    mobile-base commands within URDF/model limits, watchdog), scripted capsule human with tracking noise
    and latency, raycasting depth cameras (organized point clouds), and a /clock publisher.
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>rossini_core</depend>
  <depend>rossini_msgs</depend>
  <depend>rossini_ros</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>rossini_description</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
