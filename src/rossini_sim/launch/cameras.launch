<launch>
  <!-- Loads up to four simulated depth cameras of a cell into an existing nodelet manager
       (an empty camera_N skips that camera). -->
  <arg name="manager"/>
  <arg name="cell_file"/>
  <arg name="camera_1" default="cam_nw"/>
  <arg name="camera_2" default="cam_ne"/>
  <arg name="camera_3" default=""/>
  <arg name="camera_4" default=""/>
  <arg name="respawn" default="false" doc="true: roslaunch starts the cameras' nodelet loaders again when its process dies (fault campaigns)"/>
  <include if="$(eval camera_1 != '')" file="$(find rossini_sim)/launch/camera.launch">
    <arg name="manager" value="$(arg manager)"/> <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="camera" value="$(arg camera_1)"/> <arg name="seed" value="1"/> <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <include if="$(eval camera_2 != '')" file="$(find rossini_sim)/launch/camera.launch">
    <arg name="manager" value="$(arg manager)"/> <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="camera" value="$(arg camera_2)"/> <arg name="seed" value="2"/> <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <include if="$(eval camera_3 != '')" file="$(find rossini_sim)/launch/camera.launch">
    <arg name="manager" value="$(arg manager)"/> <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="camera" value="$(arg camera_3)"/> <arg name="seed" value="3"/> <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <include if="$(eval camera_4 != '')" file="$(find rossini_sim)/launch/camera.launch">
    <arg name="manager" value="$(arg manager)"/> <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="camera" value="$(arg camera_4)"/> <arg name="seed" value="4"/> <arg name="respawn" value="$(arg respawn)"/>
  </include>
</launch>
