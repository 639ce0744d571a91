<!-- A fault campaign on the whole architecture (issue 21 item 1): a composition with every process respawned when
     it dies while rossini_sim's fault_injector plays launch/faults/<campaign>.yaml one fault at a time, each at a
     seeded random moment while the robot moves. On the Datalogic composition of launch/datalogic.launch (three
     depth cameras, RS4, shells, OE-DTW monitor, scheduler, execution at 250 Hz):
     campaign datalogic: frozen, silent, delayed and TF-less cameras, NaN and silent joint states, a frozen
     tracker, NaN skeletons and skeletons in an unknown frame, a stalled /clock, the scheduler killed;
     campaign datalogic_kills: every process killed in turn (a camera, RS4, the shells, the execution layer, the
     human monitor, the run recorder, the scheduler).
     On the lab composition of launch/lab.launch (section 4.3.1: the tracker alone, no cameras, no RS4; 500 Hz):
     campaign lab: tracker and joint-state faults, a stalled /clock, the shells, the execution layer, the human
     monitor, the recorder and the scheduler killed.
     The injector writes out/faults.json (stop and resume times per fault) after the job and ends the launch.
     test/faults.test checks it. -->
<launch>
  <arg name="campaign" default="datalogic" doc="the campaign file launch/faults/CAMPAIGN.yaml: datalogic, datalogic_kills or lab"/>
  <arg name="use_case" default="$(eval 'lab' if campaign == 'lab' else 'datalogic')" doc="the composition: datalogic or lab"/>
  <arg name="scheduler" default="penalty"/>
  <arg name="real_time_factor" default="0.7"/>
  <arg name="seed" default="1" doc="the faults' random moments"/>
  <arg name="out" default="$(env PWD)/out/faults_$(arg campaign)"/>
  <include if="$(eval use_case == 'datalogic')" file="$(dirname)/datalogic.launch">
    <arg name="scheduler" value="$(arg scheduler)"/>
    <arg name="scheduler_respawn" value="true"/>
    <arg name="respawn" value="true"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="snapshots" value="false"/>
    <arg name="out" value="$(arg out)"/>
  </include>
  <include if="$(eval use_case == 'lab')" file="$(dirname)/lab.launch">
    <arg name="scheduler" value="$(arg scheduler)"/>
    <arg name="scheduler_respawn" value="true"/>
    <arg name="respawn" value="true"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="snapshots" value="false"/>
    <arg name="out" value="$(arg out)"/>
  </include>
  <node pkg="rossini_sim" type="fault_injector.py" name="fault_injector" output="screen" required="true">
    <rosparam command="load" param="faults" file="$(dirname)/faults/$(arg campaign).yaml"/>
    <param name="robot" value="arm"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="out" value="$(arg out)/faults.json"/>
  </node>
</launch>
