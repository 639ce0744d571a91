<!-- Off-screen rviz snapshots of the rossini cell.
     Starts the renderer (service /snapshot/render, plus timed snapshots output_dir/snapshot_<t>.png),
     capsule_markers (human shells -> /snapshot/human_capsules) and, when `cell` is given, cell_markers
     (cell geometry -> /snapshot/cell_markers). robot_description and the robot's TF (arm/<link>) come
     from the simulator or robot_state_publisher. -->
<launch>
  <arg name="config" default="$(find rossini_snapshot)/config/default.rviz" doc=".rviz configuration"/>
  <arg name="view" default="" doc="a saved view of the configuration for the snapshots (empty: its current view)"/>
  <arg name="output_dir" default="$(env HOME)/.ros/rossini_snapshots" doc="directory of the timed snapshots"/>
  <arg name="times" default="[]" doc="sim times [s] of the timed snapshots, a YAML list, e.g. [5, 12.5]"/>
  <arg name="cameras" default="[]" doc="extra camera names, a YAML list; one PointCloud2 display each"/>
  <arg name="width" default="1280" doc="[px] snapshot width when a request gives 0"/>
  <arg name="height" default="960" doc="[px] snapshot height when a request gives 0"/>
  <arg name="overlay" default="true" doc="draw sim time, tasks, alpha and d_min"/>
  <arg name="render_on_demand" default="false" doc="run rviz's update loop only while a snapshot is taken"/>
  <arg name="cell" default="" doc="cell file: cell_markers shows it, the renderer shows its cameras' clouds (empty: neither)"/>

  <node pkg="rossini_snapshot" type="snapshot_renderer" name="snapshot_renderer" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="view" value="$(arg view)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <rosparam param="times" subst_value="true">$(arg times)</rosparam>
    <rosparam param="cameras" subst_value="true">$(arg cameras)</rosparam>
    <param name="width" value="$(arg width)"/>
    <param name="height" value="$(arg height)"/>
    <param name="overlay" value="$(arg overlay)"/>
    <param name="render_on_demand" value="$(arg render_on_demand)"/>
    <param name="cell" value="$(arg cell)"/>
  </node>

  <node pkg="rossini_snapshot" type="capsule_markers" name="capsule_markers"/>
  <node if="$(eval cell != '')" pkg="rossini_snapshot" type="cell_markers" name="cell_markers" output="screen">
    <param name="cell" value="$(arg cell)"/>
  </node>
</launch>
