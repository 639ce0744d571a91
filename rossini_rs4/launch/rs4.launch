<launch>
  <!-- Loads the RS4 separation monitor nodelet into an existing nodelet manager (the simulator's cameras run
       in rossini_sim/launch/sim.launch's manager, sim_sensing_manager). -->
  <arg name="manager" default="sim_sensing_manager"/>
  <arg name="cell" default="lab"/>
  <arg name="cell_file" default="$(find rossini_description)/cells/$(arg cell).yaml"/>
  <arg name="robot" default="arm"/>
  <!-- a YAML list, e.g. "[cam_nw, cam_ne]"; empty: every camera of the cell -->
  <arg name="cameras" default=""/>
  <arg name="name" default="rs4"/>
  <arg name="background_file" default="" doc="where RS4 keeps its learned background for a restart in the same launch; empty: none"/>
  <arg name="respawn" default="false" doc="true: roslaunch starts the nodelet loader again when its process dies (fault campaigns)"/>
  <node pkg="nodelet" type="nodelet" name="$(arg name)" args="load rossini_rs4/SeparationMonitorNodelet $(arg manager)" output="screen"
        respawn="$(arg respawn)" respawn_delay="1.0">
    <remap from="/clock" to="/clock_unused_by_nodelet_loaders"/>  <!-- docs/integration.md, "Nodelet loaders in simulation" -->
    <rosparam command="load" file="$(find rossini_rs4)/config/rs4.yaml"/>
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="robot" value="$(arg robot)"/>
    <param name="background_file" value="$(arg background_file)"/>
    <rosparam if="$(eval cameras != '')" param="cameras" subst_value="true">$(arg cameras)</rosparam>
  </node>
</launch>
