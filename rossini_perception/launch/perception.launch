<launch>
  <!-- The perception layer (section 4.2.2): the safety-shell nodelet in a given nodelet manager (normally the
       sensing manager of the cameras and RS4), and the human_monitor and scene_map nodes. -->
  <arg name="manager"/>
  <arg name="cell" default="lab"/>
  <arg name="cell_file" default="$(find rossini_description)/cells/$(arg cell).yaml"/>
  <arg name="references_dir" default="$(find rossini_perception)/data/references/$(arg cell)"/>
  <arg name="shells" default="true"/>
  <arg name="monitor" default="true"/>
  <arg name="scene" default="true"/>
  <arg name="shells_reaction_time" default="" doc="[s] the shells' reaction_time for their consumer (empty: config/safety_shells.yaml's 0.1 s)"/>
  <arg name="respawn" default="false" doc="true: roslaunch starts the shells' nodelet loader and the human monitor again when its process dies (fault campaigns)"/>

  <node if="$(arg shells)" pkg="nodelet" type="nodelet" name="safety_shells"
        args="load rossini_perception/SafetyShellsNodelet $(arg manager)" respawn="$(arg respawn)" respawn_delay="1.0">
    <remap from="/clock" to="/clock_unused_by_nodelet_loaders"/>  <!-- docs/integration.md, "Nodelet loaders in simulation" -->
    <rosparam command="load" file="$(find rossini_perception)/config/safety_shells.yaml"/>
    <param if="$(eval shells_reaction_time != '')" name="reaction_time" value="$(arg shells_reaction_time)"/>
    <param name="cell_file" value="$(arg cell_file)"/>
  </node>

  <node if="$(arg monitor)" pkg="rossini_perception" type="human_monitor" name="human_monitor" respawn="$(arg respawn)">
    <rosparam command="load" file="$(find rossini_perception)/config/human_monitor.yaml"/>
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="references_dir" value="$(arg references_dir)"/>
  </node>

  <node if="$(arg scene)" pkg="rossini_perception" type="scene_map" name="scene_map">
    <rosparam command="load" file="$(find rossini_perception)/config/scene_map.yaml"/>
    <param name="cell_file" value="$(arg cell_file)"/>
  </node>
</launch>
