<!-- A fault campaign on the whole architecture (issue 21 item 1): the Datalogic composition of
     launch/datalogic.launch (three depth cameras, RS4, shells, OE-DTW monitor, scheduler, execution at 250 Hz)
     while rossini_sim's fault_injector plays launch/faults/<campaign>.yaml one fault at a time, each while the robot
     moves: frozen and silent cameras, NaN and silent joint states, a frozen tracker and NaN skeletons, the scheduler
     killed (it respawns and resumes).
     The injector writes out/faults.json (stop and resume times per fault) after the job and ends the launch.
     test/faults.test checks it. -->
<launch>
  <arg name="campaign" default="$(dirname)/faults/datalogic.yaml"/>
  <arg name="scheduler" default="penalty"/>
  <arg name="real_time_factor" default="0.7"/>
  <arg name="out" default="$(env PWD)/out/faults"/>
  <include file="$(dirname)/datalogic.launch">
    <arg name="scheduler" value="$(arg scheduler)"/>
    <arg name="scheduler_respawn" value="true"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="snapshots" value="false"/>
    <arg name="out" value="$(arg out)"/>
  </include>
  <node pkg="rossini_sim" type="fault_injector.py" name="fault_injector" output="screen" required="true">
    <rosparam command="load" param="faults" file="$(arg campaign)"/>
    <param name="robot" value="arm"/>
    <param name="out" value="$(arg out)/faults.json"/>
  </node>
</launch>
