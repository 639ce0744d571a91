<!-- The Schindler use case of section 4.3.3 (./rossini demo schindler, test/schindler.test): the assembly of the
     push-button part of an elevator panel. The SUPSI 6-axis arm (modelled with the ur10e model, every goal within
     its 1.0 m reach: rossini_description/cells/schindler.yaml), position controlled at T_r = 20 ms, and one
     operator (Tables 4.8-4.9). The costs fix the allocation (S_H {T1, T7, T8}, S_R {T2..T6}) and the thesis allows
     no rescheduling, so the scheduler runs the baseline strategy. Every layer of Fig. 4.1 runs
     (launch/rossini.launch): three depth cameras at 24 Hz, RS4 (the ISO/TS 15066 rows of the RS4 channel), the
     perception shells and the OE-DTW human monitor, the assignment and the dynamic scheduler, the execution layer.
     Fig. 4.17: the trajectory scaling against the human-robot distance over the run. -->
<launch>
  <arg name="scheduler" default="baseline" doc="baseline: no rescheduling (thesis 4.3.3)"/>
  <arg name="human_durations" default="{}" doc="YAML map task -> the operator's real duration [s]; {}: t_H of the job"/>
  <arg name="human_script" default="$(dirname)/schindler/human_start.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="clock_step" default="0.004" doc="[s] sim time per /clock message"/>
  <arg name="snapshots" default="true"/>
  <arg name="snapshot_times" default="[30.0, 62.0, 80.0, 95.0]" doc="the snapshots show RS4's voxel map (cf. Fig. 4.16)"/>
  <arg name="bag" default=""/>
  <arg name="beta" default="false" doc="beta replans; off as in thesis 4.2.4"/>
  <arg name="out" default="$(env PWD)/out/schindler"/>
  <include file="$(dirname)/rossini.launch">
    <arg name="cell" value="schindler"/>
    <arg name="robot" value="arm"/>
    <arg name="model" value="ur10e"/>
    <arg name="job" value="$(find rossini_cognitive)/jobs/schindler.yaml"/>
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
    <arg name="execution_overrides" value="$(dirname)/schindler/execution.yaml"/>
    <!-- the arm interpolates each set-point over T_r = 20 ms (schindler/execution.yaml: rate 50 Hz) -->
    <arg name="position_period" value="0.02"/>
    <!-- 25 of the 50 cycles a second in execution.csv, for the alpha against d_min relation (rossini_bringup/scripts/alpha_distance.py) -->
    <arg name="record_decimation" value="2"/>
    <arg name="rs4" value="true"/>
    <arg name="cameras" value="[cam_nw, cam_ne, cam_top]"/>
    <arg name="camera_1" value="cam_nw"/>
    <arg name="camera_2" value="cam_ne"/>
    <arg name="camera_3" value="cam_top"/>
    <arg name="camera_4" value=""/>
  </include>
</launch>
