<!-- ./rossini demo rs4: the lab cell (section 4.3.1) with RS4 (section 4.2.1) in the sensing manager. The arm
     cycles between two task configurations; the scripted human waits outside while RS4 learns the empty cell,
     then walks in and works at area 1. Snapshots of the voxel map (human and robot voxels, the line between
     the closest points, like Fig. 4.20) at listed sim times. With bag:=FILE the inputs of RS4 and perception
     (both cameras' clouds, the joint states, TF, the tracked skeleton) and RS4's own output are recorded, for
     rossini_bringup/launch/replay.launch (about 60 MB per second of sim time: two 320 x 240 clouds at 24 Hz). -->
<launch>
  <arg name="cell" default="lab"/>
  <arg name="robot" default="arm"/>
  <arg name="model" default="ur10e" doc="robot model of the cell's robot (for robot_description)"/>
  <arg name="human_script" default="$(find rossini_sim)/humans/lab_late_walk_in.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="out" default="$(env PWD)/out/rs4"/>
  <arg name="times" default="[9.0, 14.0]"/>
  <arg name="tasks" default="[4, 8]" doc="cell tasks whose goal configurations the arm cycles through"/>
  <arg name="snapshots" default="true"/>
  <arg name="bag" default="" doc="rosbag of the clouds and the other inputs to record (empty: none)"/>
  <arg name="bag_duration" default="" doc="[s] of sim time to record; the launch ends then (empty: until it is stopped)"/>
  <arg name="cell_file" value="$(find rossini_description)/cells/$(arg cell).yaml"/>

  <param name="robot_description" textfile="$(find rossini_description)/urdf/$(arg model).urdf"/>

  <include file="$(find rossini_sim)/launch/sim.launch">
    <arg name="cell" value="$(arg cell)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="human_script" value="$(arg human_script)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <include file="$(find rossini_rs4)/launch/rs4.launch">
    <arg name="manager" value="sim_sensing_manager"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="cameras" value="[cam_nw, cam_ne]"/>
  </include>

  <node pkg="rossini_sim" type="goal_cycler" name="goal_cycler" output="screen">
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="robot" value="$(arg robot)"/>
    <rosparam param="tasks" subst_value="true">$(arg tasks)</rosparam>
    <param name="dwell" value="0.5"/>
  </node>

  <arg name="recorded" value="/sim/cameras/cam_nw/points /sim/cameras/cam_ne/points /joint_states /tf /tf_static /sim/human/skeleton /rs4/separation"/>
  <node if="$(eval bag != '' and bag_duration == '')" pkg="rosbag" type="record" name="rosbag_record"
        args="-O $(arg bag) $(arg recorded)"/>
  <node if="$(eval bag != '' and bag_duration != '')" pkg="rosbag" type="record" name="rosbag_record" required="true"
        args="-O $(arg bag) --duration=$(arg bag_duration) $(arg recorded)"/>

  <!-- No camera clouds in the view (cell not given to the renderer): the voxels are the subject. -->
  <include if="$(arg snapshots)" file="$(find rossini_snapshot)/launch/snapshot.launch">
    <arg name="config" value="$(find rossini_rs4)/config/rs4_snapshot.rviz"/>
    <arg name="output_dir" value="$(arg out)"/>
    <arg name="times" value="$(arg times)"/>
    <arg name="width" value="1280"/>
    <arg name="height" value="900"/>
  </include>
  <node pkg="rossini_snapshot" type="cell_markers" name="cell_markers" output="screen">
    <param name="cell" value="$(arg cell_file)"/>
  </node>
</launch>
