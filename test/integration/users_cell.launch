<!-- The user's cell (cell.launch) with the user's client, check_integration.py (a MoveIt-typed FollowJointTrajectory
     client that also checks what rossini did), on the control host. test/check_users_cell.py runs it on one host
     (host:=all) and, in two network namespaces, as host:=sensing and host:=control against one master. The launch
     ends when the client has finished (it exits 1 if a check failed) and writes its figures to result_file. -->
<launch>
  <arg name="out"/>
  <arg name="host" default="all"/>
  <arg name="real_time_factor" default="0.7"/>
  <arg name="result_file" default="$(arg out)/users_cell.json"/>
  <include file="$(dirname)/cell.launch">
    <arg name="out" value="$(arg out)"/>
    <arg name="host" value="$(arg host)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <node if="$(eval host in ('all', 'control'))" pkg="rossini_system" type="check_integration.py" name="users_cell"
        ns="cell" args="--text" required="true" output="screen">
    <param name="cell_file" value="$(find rossini_description)/cells/datalogic.yaml"/>
    <param name="ground_truth" value="$(arg out)/ground_truth.json"/>
    <param name="timeout" value="280.0"/>
    <param name="result_file" value="$(arg result_file)"/>
  </node>
</launch>
