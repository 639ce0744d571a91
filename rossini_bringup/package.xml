<?xml version="1.0"?>
<package format="2">
  <name>rossini_bringup</name>
  <version>0.1.0</version>
  <description>
    The composed launches of rossini: the simulated cell, the whole architecture (rossini.launch) and the use cases
    of the thesis (lab, Datalogic, Schindler, Whirlpool, the work shift, section 3.5, chapter 6), with the human
    scripts, job files and layer overrides of each (launch/&lt;case&gt;/). ./rossini demo and the system suites
    (test/) run them; an integrator includes rossini.launch from a cell launch of their own.
  </description>
  <maintainer email="rossini@example.org">rossini developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>roslaunch</exec_depend>  <!-- scripts/launch_runner.py -->
  <exec_depend>rosbag</exec_depend>           <!-- and scripts/replay_summary.py -->
  <exec_depend>python3-matplotlib</exec_depend>  <!-- the reports' plots -->
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rossini_cognitive</exec_depend>
  <exec_depend>rossini_description</exec_depend>
  <exec_depend>rossini_execution</exec_depend>
  <exec_depend>rossini_mobile</exec_depend>
  <exec_depend>rossini_perception</exec_depend>
  <exec_depend>rossini_rs4</exec_depend>
  <exec_depend>rossini_sim</exec_depend>
  <exec_depend>rossini_snapshot</exec_depend>
  <test_depend>roslaunch</test_depend>
</package>
