<!-- ./rossini demo sim: the lab cell of section 4.3.1 with the UR10e-class arm cycling between two task
     configurations, the scripted human walking in to work at area 1, both depth cameras, and off-screen
     snapshots written at listed sim times. -->
<launch>
  <arg name="cell" default="lab"/>
  <arg name="robot" default="arm"/>
  <arg name="model" default="ur10e" doc="robot model of the cell's robot (for robot_description)"/>
  <arg name="human_script" default="$(find rossini_sim)/humans/lab_walk_in.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="out" default="$(env PWD)/out/sim"/>
  <arg name="times" default="[2.0, 6.0, 12.0, 20.0, 28.0]"/>
  <arg name="tasks" default="[4, 8]" doc="cell tasks whose goal configurations the arm cycles through"/>
  <arg name="cell_file" value="$(find rossini_description)/cells/$(arg cell).yaml"/>

  <param name="robot_description" textfile="$(find rossini_description)/urdf/$(arg model).urdf"/>

  <include file="$(find rossini_sim)/launch/sim.launch">
    <arg name="cell" value="$(arg cell)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="human_script" value="$(arg human_script)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>

  <node pkg="rossini_sim" type="goal_cycler" name="goal_cycler" output="screen">
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="robot" value="$(arg robot)"/>
    <rosparam param="tasks" subst_value="true">$(arg tasks)</rosparam>
    <param name="dwell" value="0.5"/>
  </node>

  <!-- The renderer shows the simulator's ground-truth human capsules: it is an evaluation view, not a layer. -->
  <remap from="/perception/human_capsules" to="/sim/ground_truth/human_capsules"/>
  <include file="$(find rossini_snapshot)/launch/snapshot.launch">
    <arg name="output_dir" value="$(arg out)"/>
    <arg name="times" value="$(arg times)"/>
    <arg name="cell" value="$(arg cell_file)"/>
    <arg name="width" value="1280"/>
    <arg name="height" value="900"/>
  </include>
</launch>
