<?xml version="1.0"?>
<package format="2">
  <name>rossini_system</name>
  <version>0.1.0</version>
  <description>
    System suites of rossini: rostests of the whole architecture (launch/rossini.launch) at the repository root's
    test/ directory. They are not registered with catkin's run_tests: ./rossini test runs them after the package
    suites (./rossini test --only system runs only them).
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rossini_cognitive</test_depend>
  <test_depend>rossini_sim</test_depend>
  <test_depend>rossini_execution</test_depend>
  <test_depend>rossini_perception</test_depend>
  <test_depend>rossini_snapshot</test_depend>
</package>
