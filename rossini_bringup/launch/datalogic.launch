<!-- The Datalogic use case of section 4.3.2 (./rossini demo datalogic, test/datalogic.test): "the first
     integration test of the entire architecture". The UR10-class arm (ur10e model), velocity controlled at
     250 Hz, and one operator fill two boxes with four juices each (Tables 4.4-4.5, the first box before the
     second) on rossini_description/cells/datalogic.yaml. Every layer of Fig. 4.1 runs (launch/rossini.launch):
     the simulated depth cameras cam_nw, cam_ne, cam_top at 24 Hz, RS4 fusing them into the voxel map and giving
     the closest human and robot points (the ISO/TS 15066 rows of the RS4 channel), perception's safety shells
     and its OE-DTW human monitor (t_res for the scheduler), the MILP assignment and the dynamic scheduler,
     the execution layer. As the thesis narrates, the operator is late in T1 and in T5 (t_H = 15 s): T1 takes 28 s
     and T5 17 s (the thesis gives no durations; these make the baseline's makespan the thesis' 75 s, and T1 long
     enough that the robot, done with T3 and T4 after 20-24 s, can take T2). Run it once with scheduler:=baseline
     and once with the proposed scheduler (penalty) to compare makespans (thesis: 75 s and 60 s, eq. 4.4). -->
<launch>
  <arg name="scheduler" default="penalty"/>
  <arg name="human_durations" default="{'1': 28.0, '5': 17.0}" doc="YAML map task -> the operator's real duration [s]"/>
  <arg name="human_script" default="$(dirname)/datalogic/human_start.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="clock_step" default="0.004" doc="[s] one /clock message per 250 Hz control cycle (the 1 ms default sends every process 4x as many)"/>
  <arg name="snapshots" default="true"/>
  <arg name="snapshot_times" default="[8.0, 24.0, 33.0, 45.0]" doc="the snapshots show RS4's voxel map (cf. Fig. 4.8 and 4.20)"/>
  <arg name="bag" default=""/>
  <arg name="beta" default="false" doc="beta replans; off as in thesis 4.2.4"/>
  <arg name="out" default="$(env PWD)/out/datalogic"/>
  <arg name="scheduler_respawn" default="false" doc="see launch/rossini.launch (launch/faults.launch sets it)"/>
  <arg name="respawn" default="false" doc="see launch/rossini.launch (launch/faults.launch sets it)"/>
  <arg name="host" default="all" doc="all | sensing | control: see launch/rossini.launch (two machines, one master)"/>
  <include file="$(dirname)/rossini.launch">
    <arg name="host" value="$(arg host)"/>
    <arg name="cell" value="datalogic"/>
    <arg name="robot" value="arm"/>
    <arg name="model" value="ur10e"/>
    <arg name="job" value="$(find rossini_cognitive)/jobs/datalogic.yaml"/>
    <arg name="human_durations" value="$(arg human_durations)"/>
    <arg name="human_script" value="$(arg human_script)"/>
    <arg name="scheduler" value="$(arg scheduler)"/>
    <arg name="scheduler_respawn" value="$(arg scheduler_respawn)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="clock_step" value="$(arg clock_step)"/>
    <arg name="snapshots" value="$(arg snapshots)"/>
    <arg name="snapshot_times" value="$(arg snapshot_times)"/>
    <arg name="snapshot_config" value="$(find rossini_rs4)/config/rs4_snapshot.rviz"/>
    <arg name="snapshot_view" value="operator"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="beta" value="$(arg beta)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="execution_overrides" value="$(dirname)/datalogic/execution.yaml"/>
    <arg name="rs4" value="true"/>
    <arg name="cameras" value="[cam_nw, cam_ne, cam_top]"/>
    <arg name="camera_1" value="cam_nw"/>
    <arg name="camera_2" value="cam_ne"/>
    <arg name="camera_3" value="cam_top"/>
    <arg name="camera_4" value=""/>
  </include>
</launch>
