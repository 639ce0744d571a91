# The fault campaign of launch/faults.launch on the lab composition of section 4.3.1 (issue 21 item 1): the
# tracker's skeleton alone gives the shells (no depth cameras, no RS4, as the thesis ran it with OptiTrack); robot:
# arm (UR10e, 500 Hz); human: the tracker's skeleton (240 Hz). The robot's tasks end early in this job (the slow
# operator's take the rest), so the kills of processes the robot's motion does not need come while the job runs
# (when: job); the nodelet kills are in datalogic_kills.yaml.
- {kind: freeze, target: human, duration: 1.0}    # perception: frozen tracker, shells invalid
- {kind: unknown_frame, target: human, duration: 0.5}  # perception: skeletons refused for their frame
- {kind: nan, target: arm, duration: 0.5}         # execution: malformed joint state, zero in the same cycle
- {kind: silence, target: arm, duration: 0.5}     # execution: its joint-state watchdog (input_timeout)
- {kind: silence, target: clock, duration: 1.0}   # /clock stalls 1 s of wall time
- {kind: kill, target: scheduler}                 # while a robot task runs: resumes from its state file
- {kind: kill, target: human_monitor, when: job}  # while the operator works: the scheduler uses nominal t_res meanwhile
- {kind: kill, target: run_recorder, when: job}   # resumes its record from recorder_state.json
