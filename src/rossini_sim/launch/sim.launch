<launch>
  <!-- The simulated cell: /clock, one robot, the scripted human and the depth cameras (in one nodelet
       manager, so that RS4/perception nodelets can join it and take the clouds zero-copy). -->
  <arg name="cell" default="lab"/>
  <arg name="robot" default="arm"/>
  <arg name="human_script" default="$(find rossini_sim)/humans/lab_walk_in.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="clock_step" default="" doc="[s] simulated time per /clock message; empty: config/sim_clock.yaml (1 ms). Every node of the simulation receives each one: keep it no finer than the fastest control period needs"/>
  <arg name="clock_wait_for" default="" doc="a YAML list of topics: sim time starts only once each has a publisher (sim_clock ~wait_for); empty: at once"/>
  <arg name="manager" default="sim_sensing_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="camera_1" default="cam_nw"/>
  <arg name="camera_2" default="cam_ne"/>
  <arg name="camera_3" default=""/>
  <arg name="camera_4" default=""/>
  <arg name="respawn" default="false" doc="true: roslaunch starts the cameras' nodelet loaders again when its process dies (fault campaigns)"/>
  <arg name="cell_file" default="$(find rossini_description)/cells/$(arg cell).yaml"/>
  <arg name="follow_tasks" default="false" doc="the human walks to and works at the scheduler's current human task"/>
  <arg name="tracker_noise" default="" doc="[m] skeleton noise standard deviation; empty: config/human_sim.yaml"/>
  <arg name="position_period" default="0.0" doc="[s] robot_sim: a position set-point is reached after this period (a streaming interpolator); 0: at once"/>
  <arg name="robot_rate" default="" doc="[Hz] robot_sim's integration and joint-state rate; empty: the model's control rate"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="rossini_sim" type="sim_clock" name="sim_clock" required="true">
    <rosparam command="load" file="$(find rossini_sim)/config/sim_clock.yaml"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param if="$(eval clock_step != '')" name="step" value="$(arg clock_step)"/>
    <rosparam if="$(eval clock_wait_for != '')" param="wait_for" subst_value="true">$(arg clock_wait_for)</rosparam>
  </node>

  <node pkg="rossini_sim" type="robot_sim" name="robot_sim_$(arg robot)" required="true">
    <rosparam command="load" file="$(find rossini_sim)/config/robot_sim.yaml"/>
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="robot" value="$(arg robot)"/>
    <param name="position_period" value="$(arg position_period)"/>
    <param if="$(eval robot_rate != '')" name="rate" value="$(arg robot_rate)"/>
  </node>

  <node pkg="rossini_sim" type="human_sim" name="human_sim">
    <rosparam command="load" file="$(find rossini_sim)/config/human_sim.yaml"/>
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="script" value="$(arg human_script)"/>
    <param name="follow_tasks" value="$(arg follow_tasks)"/>
    <param if="$(eval tracker_noise != '')" name="noise_stddev" value="$(arg tracker_noise)"/>
  </node>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <include file="$(find rossini_sim)/launch/cameras.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="camera_1" value="$(arg camera_1)"/>
    <arg name="camera_2" value="$(arg camera_2)"/>
    <arg name="camera_3" value="$(arg camera_3)"/>
    <arg name="camera_4" value="$(arg camera_4)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
</launch>
