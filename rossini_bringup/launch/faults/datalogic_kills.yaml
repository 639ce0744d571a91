# The process kills of launch/faults.launch on the Datalogic composition (issue 21 item 1): each process in turn
# gets SIGKILL while the robot moves, and roslaunch respawns it (rossini.launch respawn:=true,
# scheduler_respawn:=true). A nodelet dies with its loader: its manager unloads it when the loader's bond breaks
# (bondcpp's 4 s heartbeat timeout, wall time) and the respawned loader loads it again; `output` is what the
# nodelet publishes (gone: no publisher, back: one again).
- {kind: kill, target: cam_top, output: /sim/cameras/cam_top/points}
- {kind: kill, target: rs4, output: /rs4/separation}                   # takes over the background it had learned
- {kind: kill, target: safety_shells, output: /perception/human_capsules}
- {kind: kill, target: execution, output: /sim/arm/joint_group_velocity_controller/command}  # its task fails and is sent again
- {kind: kill, target: human_monitor}            # the scheduler uses nominal t_res while it is away
- {kind: kill, target: run_recorder}             # resumes its record from recorder_state.json
- {kind: kill, target: scheduler}                # resumes from its state file
