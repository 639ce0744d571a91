<!-- The Whirlpool use case of section 4.3.3 (./rossini demo whirlpool, test/whirlpool.test): a Fanuc CR-35iA-class
     arm (cr35ia model) picks a counterweight and inserts it into a washing machine at the insertion station of the
     line, holds it while the operator screws it in (T5), and releases it when he presses the gripper's button (T6)
     (Tables 4.6-4.7, rossini_description/cells/whirlpool.yaml). "No velocity interface is available": the arm is
     position controlled at T_r = 100 ms, integrating the velocities of the flexible execution layer. The cell is
     split into the zones of Fig. 4.11b; the planner keeps the robot out of the cyan one (human only) in every task.
     The allocation is fixed by the costs (S_H {T5}, S_R {T1..T4, T6}) and the thesis allows no rescheduling, so the
     scheduler runs the baseline strategy. Every layer of Fig. 4.1 runs (launch/rossini.launch): three depth cameras
     at 24 Hz, RS4, the perception shells and the OE-DTW human monitor, the assignment and the dynamic scheduler,
     the execution layer. Fig. 4.13: the operator is still at the gripper when the robot starts T6, and it stops. -->
<launch>
  <arg name="scheduler" default="baseline" doc="baseline: no rescheduling (thesis 4.3.3)"/>
  <arg name="human_durations" default="{}" doc="YAML map task -> the operator's real duration [s]; {}: t_H of the job"/>
  <arg name="human_script" default="$(dirname)/whirlpool/human_start.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="clock_step" default="0.01" doc="[s] sim time per /clock message (the control period is 100 ms)"/>
  <arg name="snapshots" default="true"/>
  <arg name="snapshot_times" default="[4.0, 13.0, 28.0]" doc="[s] the pick (T2), over the machine (T3-T4), the screwing (T5): RS4's voxel map (cf. Fig. 4.12); run_recorder adds the stop in T6 (Fig. 4.13)"/>
  <arg name="bag" default=""/>
  <arg name="beta" default="false" doc="beta replans; off as in thesis 4.2.4"/>
  <arg name="out" default="$(env PWD)/out/whirlpool"/>
  <include file="$(dirname)/rossini.launch">
    <arg name="cell" value="whirlpool"/>
    <arg name="robot" value="arm"/>
    <arg name="model" value="cr35ia"/>
    <arg name="job" value="$(find rossini_cognitive)/jobs/whirlpool.yaml"/>
    <arg name="human_durations" value="$(arg human_durations)"/>
    <arg name="human_script" value="$(arg human_script)"/>
    <arg name="scheduler" value="$(arg scheduler)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="clock_step" value="$(arg clock_step)"/>
    <arg name="snapshots" value="$(arg snapshots)"/>
    <arg name="snapshot_times" value="$(arg snapshot_times)"/>
    <arg name="snapshot_config" value="$(find rossini_rs4)/config/rs4_snapshot.rviz"/>
    <arg name="snapshot_view" value="operator"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="beta" value="$(arg beta)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="execution_overrides" value="$(dirname)/whirlpool/execution.yaml"/>
    <!-- the arm interpolates each set-point over T_r = 100 ms (whirlpool/execution.yaml: rate 10 Hz) -->
    <arg name="position_period" value="0.1"/>
    <!-- the simulated arm moves continuously (integrated at 100 Hz, joint states at 100 Hz) while its set-points come
         every 100 ms: at the model's 10 Hz the arm jumped 0.1 s of motion at once, and RS4, labelling its voxels at
         the latest joint state, found the rendered arm outside its padded capsules ("contact" in 15 % of frames) -->
    <arg name="robot_rate" value="100"/>
    <!-- every 10 Hz cycle in execution.csv -->
    <arg name="record_decimation" value="1"/>
    <arg name="rs4" value="true"/>
    <arg name="cameras" value="[cam_ne, cam_nw, cam_top]"/>
    <arg name="camera_1" value="cam_ne"/>
    <arg name="camera_2" value="cam_nw"/>
    <arg name="camera_3" value="cam_top"/>
    <arg name="camera_4" value=""/>
  </include>
</launch>
