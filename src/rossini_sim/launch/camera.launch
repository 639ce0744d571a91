<launch>
  <!-- Loads one simulated depth camera of a cell into an existing nodelet manager. -->
  <arg name="manager"/>
  <arg name="cell_file"/>
  <arg name="camera"/>
  <arg name="seed" default="1"/>
  <arg name="respawn" default="false" doc="true: roslaunch starts the camera's nodelet loader again when its process dies (fault campaigns)"/>
  <node pkg="nodelet" type="nodelet" name="$(arg camera)" args="load rossini_sim/DepthCameraNodelet $(arg manager)"
        respawn="$(arg respawn)" respawn_delay="1.0">
    <remap from="/clock" to="/clock_unused_by_nodelet_loaders"/>  <!-- docs/integration.md, "Nodelet loaders in simulation" -->
    <rosparam command="load" file="$(find rossini_sim)/config/depth_camera.yaml"/>
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="camera" value="$(arg camera)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
