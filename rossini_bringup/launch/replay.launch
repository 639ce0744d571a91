<!-- Replays a recorded bag of depth clouds into RS4 and perception (issue 20 item 7): rosbag play publishes /clock
     from the bag (use_sim_time), the clouds, the joint states, TF and the tracked skeleton; RS4 learns the
     background from the bag's first frames as it did live and computes the separation again; perception's safety
     shells run on the skeleton. The bag's own RS4 output (recorded live) is played on /recorded/rs4/separation, so
     that the two can be compared. Record such a bag with the rs4 demo's bag option (rs4.launch bag:=FILE) or with rosbag
     record on a real cell (its camera topics remapped to RS4's, see docs/integration.md).
       roslaunch rossini_bringup replay.launch bag:=out/rs4/clouds.bag [out_bag:=out/rs4/replay.bag]
     The launch ends when the bag has been played. -->
<launch>
  <arg name="bag" doc="the recorded bag"/>
  <arg name="cell" default="lab"/>
  <arg name="cell_file" default="$(find rossini_description)/cells/$(arg cell).yaml"/>
  <arg name="robot" default="arm"/>
  <arg name="cameras" default="[cam_nw, cam_ne]" doc="the recorded cameras (a YAML list)"/>
  <arg name="rate" default="1.0" doc="rosbag play's rate (1: as recorded)"/>
  <arg name="shells" default="true" doc="perception's safety shells on the recorded skeleton"/>
  <arg name="out_bag" default="" doc="records RS4's replayed and recorded separations (and the shells) here (empty: none)"/>
  <arg name="manager" default="replay_manager"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="rosbag_play" required="true" args="--clock --rate $(arg rate) $(arg bag)">
    <remap from="/rs4/separation" to="/recorded/rs4/separation"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <include file="$(find rossini_rs4)/launch/rs4.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="cameras" value="$(arg cameras)"/>
  </include>
  <include file="$(find rossini_perception)/launch/perception.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="shells" value="$(arg shells)"/>
    <arg name="monitor" value="false"/>
    <arg name="scene" value="false"/>
  </include>

  <node if="$(eval out_bag != '')" pkg="rosbag" type="record" name="rosbag_record"
        args="-O $(arg out_bag) /rs4/separation /recorded/rs4/separation /perception/human_capsules"/>
</launch>
