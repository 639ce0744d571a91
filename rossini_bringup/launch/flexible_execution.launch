<!-- ./rossini demo flexible: the experiment of thesis section 3.5 (Fig. 3.5-3.9) in the simulated prbt_bench cell.
     The PRBT cycles between q_i and q_f (ExecuteTask "1", "2", alternating, sent by the experiment driver)
     while the scripted operator approaches, hinders or stands very close. The human's safety shells come from
     the perception layer (skeleton -> SafetyShellsNodelet -> /perception/human_capsules); the execution
     nodelet plans, scales (eq. 3.16) and replans (Alg. 4-5, beta of eq. 3.21).

     RS4 is NOT run here (use_separation:=false): the two cores of the development machine cannot run three
     raycasting cameras, RS4 and the execution layer in real time, and section 3.5 had no RS4 either (the
     operator's arm was tracked by OptiTrack). delta_s is therefore 1 and only the shells constrain alpha.
     The cameras are started (they render only while something subscribes: the snapshots, if enabled). -->
<launch>
  <arg name="cell" default="prbt_bench"/>
  <arg name="robot" default="arm"/>
  <arg name="model" default="prbt" doc="robot model of the cell's robot (for robot_description)"/>
  <arg name="human_script" default="$(find rossini_sim)/humans/prbt_approach.yaml"/>
  <arg name="beta_enabled" default="true" doc="false: alpha &lt;= alpha_min does not replan (the robot waits)"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="duration" default="40.0" doc="[s] sim time the driver keeps sending tasks"/>
  <arg name="out" default="$(env PWD)/out/flexible_execution"/>
  <arg name="overrides" default="" doc="extra YAML of execution nodelet parameters (loaded before beta_enabled)"/>
  <arg name="snapshots" default="false" doc="rviz snapshots at `times` (costly: the cameras render for them)"/>
  <arg name="times" default="[5.0, 15.0, 25.0]"/>
  <arg name="camera_1" default="cam_front_left"/>
  <arg name="camera_2" default="cam_front_right"/>
  <arg name="camera_3" default="cam_back"/>
  <arg name="tracker_noise" default="0.0005" doc="[m] section 3.5 tracked the arm with OptiTrack (sub-millimetre); the simulator's default is 5 mm"/>
  <arg name="cell_file" value="$(find rossini_description)/cells/$(arg cell).yaml"/>

  <param name="robot_description" textfile="$(find rossini_description)/urdf/$(arg model).urdf"/>

  <include file="$(find rossini_sim)/launch/sim.launch">
    <arg name="cell" value="$(arg cell)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="human_script" value="$(arg human_script)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="camera_1" value="$(arg camera_1)"/>
    <arg name="camera_2" value="$(arg camera_2)"/>
    <arg name="camera_3" value="$(arg camera_3)"/>
    <arg name="tracker_noise" value="$(arg tracker_noise)"/>
  </include>

  <include file="$(find rossini_perception)/launch/perception.launch">
    <arg name="manager" value="sim_sensing_manager"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="monitor" value="false"/>
    <arg name="scene" value="false"/>
  </include>

  <!-- The execution layer in its own manager (the sensing manager is busy with the cameras). -->
  <node pkg="nodelet" type="nodelet" name="execution_manager" args="manager" output="screen"/>
  <include file="$(find rossini_execution)/launch/execution.launch">
    <arg name="manager" value="execution_manager"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="overrides" value="$(find rossini_execution)/config/flexible_execution.yaml"/>
  </include>
  <!-- Per-run parameters (read by the nodelet at load time; the launch sets them before loading). -->
  <param name="execution/beta_enabled" value="$(arg beta_enabled)"/>
  <rosparam if="$(eval overrides != '')" command="load" ns="execution" file="$(arg overrides)"/>

  <node pkg="rossini_execution" type="flexible_execution_experiment.py" name="flexible_execution_experiment"
        output="screen" required="true">
    <param name="out" value="$(arg out)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="beta_enabled" value="$(arg beta_enabled)"/>
    <param name="human_script" value="$(arg human_script)"/>
    <param name="alpha_min" value="0.2"/>
  </node>

  <group if="$(arg snapshots)">
    <remap from="/perception/human_capsules" to="/sim/ground_truth/human_capsules"/>
    <include file="$(find rossini_snapshot)/launch/snapshot.launch">
      <arg name="output_dir" value="$(arg out)"/>
      <arg name="times" value="$(arg times)"/>
      <arg name="cell" value="$(arg cell_file)"/>
      <arg name="width" value="1280"/>
      <arg name="height" value="900"/>
    </include>
  </group>
</launch>
