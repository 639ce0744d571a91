<!-- The collaborative transport of thesis section 6.2.5 (./rossini demo cbf, test/cbf.test): a UR10e on a
     differential-drive MiR100 (the mir100_ur10e model, cell mobile_cbf) follows and helps an operator who walks to a
     load, guides the pick, lifts it, carries it to the place table and places it. The robot is driven only by the
     CBF-QP controller of (6.34) (rossini_mobile/CbfNodelet, 500 Hz); the operator's safety shells come from the
     perception layer (skeleton -> SafetyShellsNodelet -> /perception/human_capsules), his right wrist is the centre
     x_H of the follow sphere. The command script (cbf/commands.yaml, played by cbf_transport.py) stands in for the
     voice assistant (R(t)) and the experimenter (the phase's centre and weights, and the two moments the control is
     switched off).

     No depth cameras and no RS4: the thesis tracked the operator with eight OptiTrack cameras (sub-millimetre), which
     the simulator's skeleton tracker stands in for (tracker_noise 0.5 mm). -->
<launch>
  <arg name="human_script" default="$(dirname)/cbf/human_transport.yaml"/>
  <arg name="commands" default="$(dirname)/cbf/commands.yaml"/>
  <arg name="duration" default="46.0" doc="[s] sim time of the run (the driver exits then)"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="out" default="$(env PWD)/out/cbf"/>
  <arg name="snapshots" default="true"/>
  <arg name="snapshot_times" default="[10.5, 16.5, 19.9, 22.8, 30.5, 34.0, 39.0, 44.5]" doc="Fig. 6.12 a-h"/>
  <arg name="tracker_noise" default="0.0005" doc="[m] OptiTrack in the thesis"/>
  <arg name="cell_file" value="$(find rossini_description)/cells/mobile_cbf.yaml"/>

  <param name="robot_description" textfile="$(find rossini_description)/urdf/mir100_ur10e.urdf"/>

  <include file="$(find rossini_sim)/launch/sim.launch">
    <arg name="cell" value="mobile_cbf"/>
    <arg name="robot" value="arm"/>
    <arg name="human_script" value="$(arg human_script)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="clock_step" value="0.002" doc="one joint state and one control cycle per message (500 Hz)"/>
    <arg name="clock_wait_for" value="[/mobile/cbf_state, /perception/human_capsules, /mobile/cbf_radius]"
         doc="the script's times hold from the controller, the shells and the driver on"/>
    <arg name="camera_1" value=""/>
    <arg name="camera_2" value=""/>
    <arg name="tracker_noise" value="$(arg tracker_noise)"/>
  </include>

  <include file="$(find rossini_perception)/launch/perception.launch">
    <arg name="manager" value="sim_sensing_manager"/>
    <arg name="cell_file" value="$(arg cell_file)"/>
    <arg name="monitor" value="false"/>
    <arg name="scene" value="false"/>
    <!-- The controller reacts every 2 ms (the cell's T_r) and takes the shells' velocities into (6.25): the shells
         grow by speed x (latency + 2 ms), not by the 0.1 s reaction of a slower consumer. With 0.1 s, his first step
         with the load grew them by 0.02 m into a link of the robot at rest (it cannot back away at once). -->
    <arg name="shells_reaction_time" value="0.002"/>
  </include>

  <node pkg="nodelet" type="nodelet" name="cbf" args="load rossini_mobile/CbfNodelet sim_sensing_manager" output="screen">
    <remap from="/clock" to="/clock_unused_by_nodelet_loaders"/>  <!-- docs/integration.md, "Nodelet loaders in simulation" -->
    <rosparam command="load" file="$(dirname)/cbf/cbf.yaml"/>
    <param name="cell_file" value="$(arg cell_file)"/>
  </node>

  <node pkg="rossini_mobile" type="cbf_transport.py" name="cbf_transport" output="screen" required="true">
    <param name="out" value="$(arg out)"/>
    <param name="commands" value="$(arg commands)"/>
    <param name="cell_file" value="$(arg cell_file)"/>
    <param name="duration" value="$(arg duration)"/>
  </node>

  <group if="$(arg snapshots)">
    <include file="$(find rossini_snapshot)/launch/snapshot.launch">
      <arg name="config" value="$(find rossini_mobile)/config/cbf_snapshot.rviz"/>
      <arg name="output_dir" value="$(arg out)"/>
      <arg name="times" value="$(arg snapshot_times)"/>
      <arg name="cell" value="$(arg cell_file)"/>
      <arg name="width" value="1280"/>
      <arg name="height" value="800"/>
    </include>
  </group>
</launch>
