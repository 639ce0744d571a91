<!-- The Safety Aware Control Architecture composed (thesis Fig. 4.1): the simulated cell standing in for the
     hardware, RS4 and the perception shells in the sensing manager, the execution layer in its own manager, the
     cognitive layer (MILP assignment + dynamic scheduler) with the simulated operator's task agent, and
     optionally off-screen snapshots and a rosbag.
     The operator: human_agent is his mind (which task, how long it really takes, his messages; it tells human_sim
     and the evaluation its true remaining time on /sim/ground_truth/human_state), human_sim his body (walks to
     the task and does the task's own wrist motion, varied per execution, timed by that plan). Perception's
     human_monitor (OE-DTW, section 2.7) estimates t_res from the tracked wrists and publishes the HumanState the
     scheduler reads (human_state:=model swaps in human_agent's task model instead). scene_map is not started.
     host:=sensing | control places it on two machines with one master (issue 20 item 9; run host:=sensing where the
     master is, then host:=control with ROS_MASTER_URI pointing there): the sensing host has the simulated hardware
     (clock, robot, operator, cameras) with RS4 and perception in the sensing manager, and the snapshots; the control
     host the execution layer, the scheduler, the ground-truth check, the run recorder and the bag. -->
<launch>
  <arg name="cell" default="lab"/>
  <arg name="robot" default="arm"/>
  <arg name="model" default="ur10e" doc="robot model of the cell's robot (for robot_description)"/>
  <arg name="job" default="$(find rossini_cognitive)/jobs/lab.yaml"/>
  <arg name="jobs" default="" doc="a work shift: YAML list of job files run in order (job quality carried over); overrides job"/>
  <arg name="human_durations" default="{}" doc="YAML map task -> real duration [s] of the operator (overrides the slowdown)"/>
  <arg name="human_messages" default="[]" doc="YAML list of the operator's reassign / delegate messages (human_agent ~messages)"/>
  <arg name="human_script" default="$(dirname)/lab/human_start.yaml" doc="opening of the operator's script"/>
  <arg name="scheduler" default="penalty" doc="baseline | rescheduling | penalty"/>
  <arg name="scheduler_respawn" default="false" doc="true: a scheduler that dies is started again and resumes from out/scheduler_state.yaml (the launch then does not end with the job); false: it is required and ends the launch when the job is done"/>
  <arg name="respawn" default="false" doc="true: the cameras, RS4, the shells, the human monitor, the execution layer and the run recorder are started again when their process dies (launch/faults.launch; the nodelets' loaders are respawned and load them again)"/>
  <arg name="human_slowdown" default="1.0" doc="the operator's task times = nominal t_H x slowdown"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="clock_step" default="" doc="[s] sim time per /clock message (rossini_sim/launch/sim.launch); empty: 1 ms"/>
  <arg name="human_state" default="monitor" doc="monitor: perception's OE-DTW human_monitor gives the scheduler t_res and the occupied areas | model: human_agent's task model (a stand-in)"/>
  <arg name="references" default="$(find rossini_perception)/data/references/$(arg cell)" doc="OE-DTW references of the cell's tasks"/>
  <arg name="rs4" default="true" doc="run RS4 (false: the tracked skeleton alone gives the shells, as in thesis 4.3.1)"/>
  <arg name="snapshots" default="true"/>
  <arg name="ground_truth_check" default="true" doc="check every control cycle against the simulator's true human (out/ground_truth.json)"/>
  <arg name="snapshot_times" default="[]"/>
  <arg name="snapshot_config" default="$(find rossini_snapshot)/config/default.rviz" doc="rviz configuration of the snapshots"/>
  <arg name="snapshot_view" default="" doc="a saved view of snapshot_config (empty: its current view)"/>
  <arg name="bag" default="" doc="rosbag file to record (empty: none)"/>
  <arg name="out" default="$(env PWD)/out/rossini"/>
  <arg name="cameras" default="[cam_nw, cam_ne, cam_sw, cam_se]" doc="cameras RS4 fuses"/>
  <arg name="camera_1" default="cam_nw"/>
  <arg name="camera_2" default="cam_ne"/>
  <arg name="camera_3" default="cam_sw"/>
  <arg name="camera_4" default="cam_se"/>
  <arg name="execution_overrides" default=""/>
  <arg name="record_decimation" default="10" doc="run_recorder stores one control cycle in this many in execution.csv (every cycle is checked)"/>
  <arg name="position_period" default="0.0" doc="[s] the simulated robot reaches each position set-point after this period (a robot that streams set-points: the execution layer's T_r); 0: at once"/>
  <arg name="robot_rate" default="" doc="[Hz] the simulated robot's integration and joint-state rate; empty: its model's control rate"/>
  <arg name="beta" default="false" doc="beta replans (alpha at alpha_min asks for a new trajectory): off in the chapter 4 compositions, as thesis 4.2.4 runs them"/>
  <arg name="cell_file" default="$(find rossini_description)/cells/$(arg cell).yaml"/>
  <arg name="host" default="all" doc="all | sensing | control: which part of the architecture this roslaunch runs"/>
  <arg name="sensing" value="$(eval host in ('all', 'sensing'))"/>
  <arg name="control" value="$(eval host in ('all', 'control'))"/>

  <param name="robot_description" textfile="$(find rossini_description)/urdf/$(arg model).urdf"/>

  <group if="$(arg sensing)">

  <include file="$(find rossini_sim)/launch/sim.launch">
    <arg name="cell" value="$(arg cell)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="human_script" value="$(arg human_script)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="clock_step" value="$(arg clock_step)"/>
    <arg name="camera_1" value="$(arg camera_1)"/>
    <arg name="camera_2" value="$(arg camera_2)"/>
    <arg name="camera_3" value="$(arg camera_3)"/>
    <arg name="camera_4" value="$(arg camera_4)"/>
    <arg name="follow_tasks" value="true"/>
    <arg name="position_period" value="$(arg position_period)"/>
    <arg name="robot_rate" value="$(arg robot_rate)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <include if="$(arg rs4)" file="$(find rossini_rs4)/launch/rs4.launch">
    <arg name="manager" value="sim_sensing_manager"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="cameras" value="$(arg cameras)"/>
    <arg name="background_file" value="$(arg out)/rs4_background.bin"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <include file="$(find rossini_perception)/launch/perception.launch">
    <arg name="manager" value="sim_sensing_manager"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="monitor" value="$(eval human_state == 'monitor')"/>
    <arg name="references_dir" value="$(arg references)"/>
    <arg name="scene" value="false"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>

  </group>

  <group if="$(arg control)">
  <node pkg="nodelet" type="nodelet" name="execution_manager" args="manager" output="screen"/>
  <include file="$(find rossini_execution)/launch/execution.launch">
    <arg name="manager" value="execution_manager"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="overrides" value="$(arg execution_overrides)"/>
    <arg name="use_separation" value="$(arg rs4)"/>
    <arg name="beta" value="$(arg beta)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>

  <node pkg="rossini_cognitive" type="scheduler_node" name="scheduler" output="screen"
        required="$(eval not scheduler_respawn)" respawn="$(arg scheduler_respawn)">
    <param name="job" value="$(arg job)"/>
    <rosparam if="$(eval jobs != '')" param="jobs" subst_value="true">$(arg jobs)</rosparam>
    <param name="scheduler" value="$(arg scheduler)"/>
    <param name="output_dir" value="$(arg out)"/>
    <param name="state_file" value="$(arg out)/scheduler_state.yaml"/>
    <param name="shutdown_when_done" value="$(eval not scheduler_respawn)"/>
  </node>
  </group>

  <group if="$(arg sensing)">
  <node pkg="rossini_cognitive" type="human_agent" name="human_agent" output="screen">
    <param name="job" value="$(arg job)"/>
    <rosparam if="$(eval jobs != '')" param="jobs" subst_value="true">$(arg jobs)</rosparam>
    <param name="slowdown" value="$(arg human_slowdown)"/>
    <rosparam param="durations" subst_value="true">$(arg human_durations)</rosparam>
    <rosparam param="messages" subst_value="true">$(arg human_messages)</rosparam>
    <param name="publish_progress" value="$(eval human_state == 'model')"/>
  </node>

  <group if="$(arg snapshots)">
    <include file="$(find rossini_snapshot)/launch/snapshot.launch">
      <arg name="config" value="$(arg snapshot_config)"/>
      <arg name="view" value="$(arg snapshot_view)"/>
      <arg name="output_dir" value="$(arg out)"/>
      <arg name="times" value="$(arg snapshot_times)"/>
      <arg name="cell" value="$(arg cell_file)"/>
      <arg name="width" value="1280"/>
      <arg name="height" value="900"/>
      <arg name="render_on_demand" value="true"/>
    </include>
  </group>
  </group>

  <group if="$(arg control)">
  <node if="$(arg ground_truth_check)" pkg="rossini_execution" type="ground_truth_monitor" name="ground_truth_monitor" output="screen">
    <!-- the ISO/TS 15066 values: the cell file's safety section, as the execution layer's -->
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="robot" value="$(arg robot)"/>
    <param name="out" value="$(arg out)/ground_truth.json"/>
  </node>
  <node pkg="rossini_snapshot" type="run_recorder.py" name="run_recorder" output="screen" respawn="$(arg respawn)">
    <param name="out" value="$(arg out)"/>
    <param name="snapshots" value="$(arg snapshots)"/>
    <param name="decimation" value="$(arg record_decimation)"/>
    <param name="checkpoint" value="$(arg respawn)"/>
  </node>
  <node if="$(eval bag != '')" pkg="rosbag" type="record" name="rosbag_record"
        args="-O $(arg bag) /cognitive/task_events /cognitive/schedule /cognitive/human_task /perception/human_state /sim/ground_truth/human_state /execution/scaling_state /rs4/separation /perception/human_capsules /joint_states /sim/ground_truth/human_capsules /tf /tf_static"/>
  </group>
</launch>
