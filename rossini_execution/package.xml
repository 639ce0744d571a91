<?xml version="1.0"?>
<package format="2">
  <name>rossini_execution</name>
  <version>0.1.0</version>
  <description>
    Flexible execution and safety layers of rossini (thesis chapter 3, section 4.2.4): an OMPL RRT-Connect
    planner with FCL collision checks, TOPP-RA time parametrization and horizon replanning (Alg. 4-5), the
    ISO/TS 15066 trajectory scaling of (3.16)-(3.21) at the robot's control rate, and the ExecuteTask action
    server, as a ROS-free library and a nodelet.
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>rossini_core</depend>
  <depend>rossini_msgs</depend>
  <depend>rossini_control_msgs</depend>
  <depend>rossini_ros</depend>
  <depend>rossini_description</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>actionlib</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>ompl</depend>
  <depend>fcl</depend>
  <depend>eigen</depend>
  <exec_depend>rospy</exec_depend>                <!-- scripts/flexible_execution_experiment.py -->
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rossini_sim</test_depend>
  <test_depend>rossini_rs4</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
