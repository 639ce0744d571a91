<launch>
  <!-- Loads the execution nodelet (ExecuteTask action, dynamic planner, trajectory scaling) into an existing
       nodelet manager. Extra parameters can be given as a YAML file (e.g. beta_enabled: false). -->
  <arg name="manager" default="execution_manager"/>
  <arg name="cell" default="lab"/>
  <arg name="cell_file" default="$(find rossini_description)/cells/$(arg cell).yaml"/>
  <arg name="robot" default="arm"/>
  <arg name="overrides" default="" doc="a YAML file of parameters that replace the defaults"/>
  <arg name="name" default="execution"/>
  <arg name="respawn" default="false" doc="true: roslaunch starts the nodelet loader again when its process dies (fault campaigns)"/>
  <arg name="use_separation" default="" doc="true | false: overrides the parameter files (e.g. whether RS4 runs)"/>
  <arg name="beta" default="" doc="true | false: overrides beta_enabled of the parameter files"/>
  <node pkg="nodelet" type="nodelet" name="$(arg name)" args="load rossini_execution/ExecutionNodelet $(arg manager)" output="screen"
        respawn="$(arg respawn)" respawn_delay="1.0">
    <remap from="/clock" to="/clock_unused_by_nodelet_loaders"/>  <!-- docs/integration.md, "Nodelet loaders in simulation" -->
    <rosparam command="load" file="$(find rossini_execution)/config/execution.yaml"/>
    <rosparam if="$(eval overrides != '')" command="load" file="$(arg overrides)"/>
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="robot" value="$(arg robot)"/>
    <param if="$(eval use_separation != '')" name="use_separation" type="bool" value="$(arg use_separation)"/>
    <param if="$(eval beta != '')" name="beta_enabled" type="bool" value="$(arg beta)"/>
  </node>
</launch>
