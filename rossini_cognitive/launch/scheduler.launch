<!-- The cognitive layer of chapters 2 and 4: MILP assignment and the dynamic scheduler for a job (or a work
     shift), with optionally the simulated operator. Robot tasks go to /execution/execute_task.
     With respawn (the default) roslaunch starts a scheduler that died again, and it resumes the job from
     state_file (issue 21 item 3; rossini_cognitive/README.md, "Restart"). -->
<launch>
  <arg name="job" default="$(find rossini_cognitive)/jobs/lab.yaml"/>
  <arg name="scheduler" default="penalty" doc="baseline | rescheduling | penalty"/>
  <arg name="output_dir" default="$(env PWD)/out/cognitive"/>
  <arg name="respawn" default="true" doc="true: a scheduler that dies is started again and resumes; false: it is required (its death ends the launch)"/>
  <arg name="state_file" default="$(arg output_dir)/scheduler_state.yaml" doc="the scheduler's checkpoint (empty: none)"/>
  <arg name="simulated_human" default="true"/>
  <arg name="human_slowdown" default="1.0"/>
  <node pkg="rossini_cognitive" type="scheduler_node" name="scheduler" output="screen" respawn="$(arg respawn)"
        required="$(eval not respawn)">
    <param name="job" value="$(arg job)"/>
    <param name="scheduler" value="$(arg scheduler)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="state_file" value="$(arg state_file)"/>
  </node>
  <node if="$(arg simulated_human)" pkg="rossini_cognitive" type="human_agent" name="human_agent" output="screen">
    <param name="job" value="$(arg job)"/>
    <param name="slowdown" value="$(arg human_slowdown)"/>
    <param name="publish_progress" value="true"/>
  </node>
</launch>
