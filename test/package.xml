<?xml version="1.0"?>
<package format="2">
  <name>rossini_system</name>
  <version>0.1.0</version>
  <description>
    System suites of rossini: rostests of the whole architecture (rossini_bringup/launch/rossini.launch) at the repository root's
    test/ directory, and the fuzzer of every layer's parsers (bench/bench_parsers.cpp, run by ./rossini bench). They are not registered with catkin's run_tests: ./rossini test runs them after the package
    suites (./rossini test --only system runs only them).
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- bench/bench_parsers.cpp fuzzes the loaders and conversions of these -->
  <build_depend>rossini_core</build_depend>
  <build_depend>rossini_cognitive</build_depend>
  <build_depend>rossini_perception</build_depend>
  <build_depend>rossini_sim</build_depend>
  <build_depend>rossini_ros</build_depend>
  <build_depend>rossini_msgs</build_depend>
  <build_depend>sensor_msgs</build_depend>
  <build_depend>yaml-cpp</build_depend>
  <!-- integration/cell.launch, the user's cell of integration.test -->
  <exec_depend>nodelet</exec_depend>
  <exec_depend>rossini_description</exec_depend>
  <exec_depend>rossini_execution</exec_depend>
  <exec_depend>rossini_perception</exec_depend>
  <exec_depend>rossini_rs4</exec_depend>
  <exec_depend>rossini_sim</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rossini_bringup</test_depend>
  <test_depend>rossini_cognitive</test_depend>
  <test_depend>rossini_snapshot</test_depend>
  <test_depend>rossini_mobile</test_depend>
</package>
