<!-- The lab use case of section 4.3.1 (./rossini demo lab): the UR10e-class arm and one operator at the lab
     bench, the job of Tables 4.1-4.3, the architecture of launch/rossini.launch. As in the thesis ("both the
     perception layer and the rs4 layer have been substituted with the Optitrack system"), RS4 and the depth
     cameras are not run: the simulated tracker's skeleton alone gives the human shells. The "slow human"
     scenario of the thesis is the default: the operator takes 1.4 x the nominal t_H. Run it once with
     scheduler:=baseline and once with the proposed scheduler (penalty) to compare makespans.
     rs4:=true adds RS4 on the depth cameras camera_1..camera_4 (cell camera names, "" = none; RS4 fuses them all)
     and makes the execution layer use its separation: the architecture of Fig. 4.1 rather than the thesis' lab
     setup, heavier than two cores keep up with at rtf 1 with more than two cameras. -->
<launch>
  <arg name="job" default="$(find rossini_cognitive)/jobs/lab.yaml" doc="the job file (rossini_bringup/scripts/empty_cell.py runs a robot-only variant)"/>
  <arg name="scheduler" default="penalty"/>
  <arg name="human_slowdown" default="1.4"/>
  <arg name="human_script" default="$(dirname)/lab/human_start.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="clock_step" default="0.002" doc="[s] one /clock message per 500 Hz control cycle of the UR10e (the 1 ms default sends every process twice as many)"/>
  <arg name="snapshots" default="true"/>
  <arg name="snapshot_times" default="[3.0, 20.0, 45.0, 70.0]"/>
  <arg name="bag" default=""/>
  <arg name="beta" default="false" doc="beta replans; off as in thesis 4.2.4"/>
  <arg name="out" default="$(env PWD)/out/lab"/>
  <arg name="rs4" default="false"/>
  <arg name="camera_1" default=""/>
  <arg name="camera_2" default=""/>
  <arg name="camera_3" default=""/>
  <arg name="camera_4" default=""/>
  <arg name="scheduler_respawn" default="false" doc="see launch/rossini.launch (launch/faults.launch sets it)"/>
  <arg name="respawn" default="false" doc="see launch/rossini.launch (launch/faults.launch sets it)"/>
  <include file="$(dirname)/rossini.launch">
    <arg name="cell" value="lab"/>
    <arg name="robot" value="arm"/>
    <arg name="model" value="ur10e"/>
    <arg name="job" value="$(arg job)"/>
    <arg name="human_script" value="$(arg human_script)"/>
    <arg name="scheduler" value="$(arg scheduler)"/>
    <arg name="scheduler_respawn" value="$(arg scheduler_respawn)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="human_slowdown" value="$(arg human_slowdown)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="clock_step" value="$(arg clock_step)"/>
    <arg name="snapshots" value="$(arg snapshots)"/>
    <arg name="snapshot_times" value="$(arg snapshot_times)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="beta" value="$(arg beta)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="execution_overrides" value="$(dirname)/lab/execution.yaml"/>
    <arg name="rs4" value="$(arg rs4)"/>
    <arg name="cameras" value="$(eval '[' + ', '.join(filter(None, [camera_1, camera_2, camera_3, camera_4])) + ']')"/>
    <arg name="camera_1" value="$(arg camera_1)"/>
    <arg name="camera_2" value="$(arg camera_2)"/>
    <arg name="camera_3" value="$(arg camera_3)"/>
    <arg name="camera_4" value="$(arg camera_4)"/>
  </include>
</launch>
