<!-- A user's cell, written as an integrator would write it (issue 20 item 8; test/integration.test plays it).
     Everything runs in the namespace /cell. The "hardware" is rossini's simulator standing in for the user's: an
     arm whose velocity group controller listens on joint_group_velocity_controller/command (ros_control's naming),
     three depth cameras and an operator. On top, the user includes the installed launches of rossini's layers
     (RS4, the safety shells, the execution layer) and points the execution layer at the controller's topic through
     a parameter file of the cell (execution.yaml here). No scheduler: the user's own client (MoveIt, a script)
     sends FollowJointTrajectory goals to /cell/execution/follow_joint_trajectory. The arm's geometry is the user's
     own URDF (/cell/robot_description, collision meshes: users_urdf.py), from which RS4, the shells and the execution
     layer derive their link capsules (~robot_description, rossini_ros/robot_model.h).
     host:=sensing | control splits the cell over two machines with one master (issue 20 item 9): the sensing host
     runs the "hardware" (the simulator's clock, arm, cameras and operator) with RS4 and the shells, the control host
     the execution layer and the ground-truth check. Each host sets the URDF it reads. -->
<launch>
  <arg name="out" doc="directory of the ground-truth check's ground_truth.json"/>
  <arg name="background_file" default="" doc="where RS4 keeps the background it learned (empty: learned at every start)"/>
  <arg name="real_time_factor" default="0.7"/>
  <arg name="cell_file" default="$(find rossini_description)/cells/datalogic.yaml"/>
  <arg name="human_script" default="$(dirname)/operator_walks_in.yaml"/>
  <arg name="host" default="all" doc="all | sensing | control"/>
  <arg name="sensing" value="$(eval host in ('all', 'sensing'))"/>
  <arg name="control" value="$(eval host in ('all', 'control'))"/>

  <group ns="cell">
    <!-- the user's URDF; rossini's layers take their robot geometry from it -->
    <param name="robot_description"
           command="/usr/bin/python3 $(dirname)/users_urdf.py $(find rossini_description)/urdf/ur10e.urdf $(arg out)/users_meshes_$(arg host)"/>

    <group if="$(arg sensing)">
      <!-- the user's arm: its velocity group controller's command topic -->
      <remap from="sim/arm/joint_group_velocity_controller/command" to="joint_group_velocity_controller/command"/>
      <include file="$(find rossini_sim)/launch/sim.launch">
        <arg name="cell_file" value="$(arg cell_file)"/>
        <arg name="robot" value="arm"/>
        <arg name="human_script" value="$(arg human_script)"/>
        <arg name="real_time_factor" value="$(arg real_time_factor)"/>
        <arg name="clock_step" value="0.004"/>
        <arg name="camera_1" value="cam_nw"/>
        <arg name="camera_2" value="cam_ne"/>
        <arg name="camera_3" value="cam_top"/>
      </include>

      <!-- rossini's safety layers, from their packages -->
      <param name="rs4/robot_description" value="robot_description"/>
      <param name="safety_shells/robot_description" value="robot_description"/>
      <include file="$(find rossini_rs4)/launch/rs4.launch">
        <arg name="manager" value="sim_sensing_manager"/>
        <arg name="cell_file" value="$(arg cell_file)"/>
        <arg name="robot" value="arm"/>
        <arg name="cameras" value="[cam_nw, cam_ne, cam_top]"/>
        <arg name="background_file" value="$(arg background_file)"/>
      </include>
      <include file="$(find rossini_perception)/launch/perception.launch">
        <arg name="manager" value="sim_sensing_manager"/>
        <arg name="cell_file" value="$(arg cell_file)"/>
        <arg name="monitor" value="false"/>
        <arg name="scene" value="false"/>
      </include>
    </group>

    <group if="$(arg control)">
      <param name="execution/robot_description" value="robot_description"/>
      <node pkg="nodelet" type="nodelet" name="execution_manager" args="manager" output="screen"/>
      <include file="$(find rossini_execution)/launch/execution.launch">
        <arg name="manager" value="execution_manager"/>
        <arg name="cell_file" value="$(arg cell_file)"/>
        <arg name="robot" value="arm"/>
        <arg name="overrides" value="$(dirname)/execution.yaml"/>
        <arg name="use_separation" value="true"/>
      </include>

      <!-- the check of every control cycle against the simulator's true operator (eq. 3.14, Table 4.3) -->
      <node pkg="rossini_execution" type="ground_truth_monitor" name="ground_truth_monitor" output="screen">
        <param name="cell_file" value="$(arg cell_file)"/>
        <param name="robot" value="arm"/>
        <param name="out" value="$(arg out)/ground_truth.json"/>
      </node>
    </group>
  </group>
</launch>
