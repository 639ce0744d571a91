<!-- The experiments of thesis section 6.1.4 (./rossini demo predictable, test/predictable.test): a UR10e on an
     omnidirectional Neobotix MPO-500 (the mpo500_ur10e model, cell mobile_predictable) goes from q_i to q_f (the cell's
     task 1) past two obstacles, driven only by the safe and predictable dynamic planner (rossini_mobile/PredictableNodelet:
     Alg. 9, problem (6.10) every 2 ms, the low-level PD (6.12)), while the scripted operator walks to the edge of
     the path ahead of it (predictable/operator_approach.yaml; for Table 6.1, without the obstacles, beside it:
     predictable/operator_beside.yaml). lambda_h is the operator's confidence: large cubes (confident, 0.3 m) let the robot deviate
     from the path and keep going, small ones (unconfident, 0.05 m) leave it only to slow down and wait. The operator's
     safety shells come from the perception layer; the driver (scripts/predictable_experiment.py) sends the goal at
     sim time 2 s and writes predictable_state.csv and summary.json into `out`.

     No depth cameras and no RS4: the thesis tracked the operator with seven OptiTrack cameras (sub-millimetre), which
     the simulator's skeleton tracker stands in for (tracker_noise 0.5 mm). -->
<launch>
  <arg name="human_script" default="" doc="empty: predictable/operator_approach.yaml with the obstacles (confident / unconfident), predictable/operator_beside.yaml without them (Table 6.1)"/>
  <arg name="controller" default="predictable" doc="predictable (section 6.1) | flexible (chapter 3's execution layer, for Table 6.1)"/>
  <arg name="obstacles" default="true" doc="false: the planners ignore obstacle_1 and obstacle_2 (the thesis removed them for Table 6.1)"/>
  <arg name="lambda_h" default="0.3" doc="[m] the largest cube edge: 0.3 confident, 0.05 unconfident"/>
  <arg name="duration" default="40.0" doc="[s] sim time after the goal at most (the driver exits at q_f; chapter 3 took up to 13 s here, 19.79 s in the thesis)"/>
  <arg name="time_law" default="nominal" doc="nominal: q_des(t) on sim time (section 6.1.3 as printed) | progress: q_des waits while the robot is held (rossini_mobile::TimeLaw)"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="out" default="$(env PWD)/out/predictable/run"/>
  <arg name="tracker_noise" default="0.0005" doc="[m] OptiTrack in the thesis"/>
  <arg name="planner_time_limit" default="1.0" doc="[s] RRT-Connect (seeded: planner_seed 1)"/>
  <arg name="cell_file" value="$(find rossini_description)/cells/mobile_predictable.yaml"/>
  <arg name="operator" value="$(eval human_script if human_script else find('rossini_bringup') + '/launch/predictable/' + ('operator_approach.yaml' if str(obstacles).lower() == 'true' else 'operator_beside.yaml'))"/>
  <param name="robot_description" textfile="$(find rossini_description)/urdf/mpo500_ur10e.urdf"/>
  <include file="$(find rossini_sim)/launch/sim.launch">
    <arg name="cell" value="mobile_predictable"/>
    <arg name="robot" value="arm"/>
    <arg name="human_script" value="$(arg operator)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="clock_step" value="0.002" doc="one joint state and one control cycle per message (500 Hz)"/>
    <arg name="camera_1" value=""/>
    <arg name="camera_2" value=""/>
    <arg name="tracker_noise" value="$(arg tracker_noise)"/>
  </include>
  <include file="$(find rossini_perception)/launch/perception.launch">
    <arg name="manager" value="sim_sensing_manager"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="monitor" value="false"/>
    <arg name="scene" value="false"/>
  </include>
  <arg name="ignored_geometry" value="$(eval '[]' if str(obstacles).lower() == 'true' else '[obstacle_1, obstacle_2]')"/>
  <node if="$(eval controller == 'predictable')" pkg="nodelet" type="nodelet" name="predictable"
        args="load rossini_mobile/PredictableNodelet sim_sensing_manager" output="screen">
    <remap from="/clock" to="/clock_unused_by_nodelet_loaders"/>  <!-- docs/integration.md, "Nodelet loaders in simulation" -->
    <rosparam param="ignore_static_geometry" subst_value="true">$(arg ignored_geometry)</rosparam>
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="robot" value="arm"/>
    <param name="lambda_h" value="$(arg lambda_h)"/>
    <param name="time_law" value="$(arg time_law)"/>
    <param name="planner_seed" value="1"/>
    <param name="planner_time_limit" value="$(arg planner_time_limit)"/>
  </node>
  <!-- Chapter 3 on the same robot (Table 6.1): the execution layer with its dynamic planner (beta replans) and the
       trajectory scaling (3.16) of the shells' ISO rows; no RS4 (use_separation false). -->
  <group if="$(eval controller == 'flexible')">
    <node pkg="nodelet" type="nodelet" name="execution_manager" args="manager" output="screen"/>
    <rosparam param="execution/ignore_static_geometry" subst_value="true">$(arg ignored_geometry)</rosparam>
    <include file="$(find rossini_execution)/launch/execution.launch">
      <arg name="manager" value="execution_manager"/>
      <arg name="cell_file" value="$(arg cell_file)"/>
      <arg name="robot" value="arm"/>
      <arg name="use_separation" value="false"/>
      <arg name="beta" value="true"/>
    </include>
  </group>
  <node pkg="rossini_mobile" type="predictable_experiment.py" name="predictable_experiment" output="screen" required="true">
    <param name="controller" value="$(arg controller)"/>
    <param name="out" value="$(arg out)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="lambda_h" value="$(arg lambda_h)"/>
  </node>
</launch>
