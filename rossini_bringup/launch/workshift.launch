<!-- The work shift of section 2.7 (./rossini demo workshift, test/workshift.test): jobs J1 and J2 of Tables 2.1-2.2
     on the lab_ch2 cell (the lab bench with chapter 2's task numbering), the architecture of launch/rossini.launch.
     The scheduler assigns each job with the MILP (2.3), carries the job quality K_1 (average lifted weight) from J1
     to J2 (updateJQ), and runs the dynamic scheduler of Alg. 1-3 (scheduler:=rescheduling) or no rescheduling
     (scheduler:=baseline). As in the lab demo, RS4 and the depth cameras are not run (rs4:=false): the simulated
     tracker's skeleton gives the human shells.
     The operator (human_agent) is slow in level 1 of J1 by default: T7 and T8 take 30 s (nominal 25 s) and T5
     15 s (nominal 10 s; the thesis measured t_H5 = 15 s). human_messages scripts the communication run
     (rossini_bringup/scripts/workshift_checks.py: delegate T5, reassign T2 when the robot starts T1). -->
<launch>
  <arg name="scheduler" default="rescheduling" doc="rescheduling (Alg. 1-3) | baseline"/>
  <arg name="jobs" default="[$(find rossini_cognitive)/jobs/j1.yaml, $(find rossini_cognitive)/jobs/j2.yaml]"/>
  <arg name="human_durations" default="{'7': 30.0, '8': 30.0, '5': 15.0}"/>
  <arg name="human_messages" default="[]"/>
  <arg name="human_script" default="$(dirname)/lab/human_start.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="clock_step" default="0.002" doc="[s] one /clock message per 500 Hz control cycle of the UR10e (the 1 ms default sends every process twice as many)"/>
  <arg name="snapshots" default="true"/>
  <arg name="snapshot_times" default="[20.0]"/>
  <arg name="bag" default=""/>
  <arg name="beta" default="false" doc="beta replans; off as in thesis 4.2.4"/>
  <arg name="out" default="$(env PWD)/out/workshift"/>
  <include file="$(dirname)/rossini.launch">
    <arg name="cell" value="lab_ch2"/>
    <arg name="robot" value="arm"/>
    <arg name="model" value="ur10e"/>
    <arg name="job" value="$(find rossini_cognitive)/jobs/j1.yaml"/>
    <arg name="jobs" value="$(arg jobs)"/>
    <arg name="human_durations" value="$(arg human_durations)"/>
    <arg name="human_messages" value="$(arg human_messages)"/>
    <arg name="human_script" value="$(arg human_script)"/>
    <arg name="scheduler" value="$(arg scheduler)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="clock_step" value="$(arg clock_step)"/>
    <arg name="snapshots" value="$(arg snapshots)"/>
    <arg name="snapshot_times" value="$(arg snapshot_times)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="beta" value="$(arg beta)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="execution_overrides" value="$(dirname)/lab/execution.yaml"/>
    <arg name="rs4" value="false"/>
    <arg name="cameras" value="[]"/>
    <arg name="camera_1" value=""/>
    <arg name="camera_2" value=""/>
    <arg name="camera_3" value=""/>
    <arg name="camera_4" value=""/>
  </include>
</launch>
