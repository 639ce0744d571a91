# The sensor faults of launch/faults.launch on the Datalogic composition (issue 21 item 1), one fault at a time
# while the robot moves (rossini_sim/scripts/fault_injector.py). Cameras: cell datalogic (24 Hz); robot: arm;
# human: the tracker's skeleton (240 Hz).
- {kind: freeze, target: cam_nw, duration: 1.0}   # RS4: frozen at the third identical cloud
- {kind: silence, target: cam_ne, duration: 1.0}  # RS4: the camera's watchdog (two frame periods)
- {kind: delay, target: cam_top, duration: 1.0, delay: 0.167}  # 2x RS4's watchdog: silent, then too old (max_cloud_age)
- {kind: unknown_frame, target: cam_ne, duration: 1.0}  # its TF missing: RS4 finds no transform, fail-safe
- {kind: nan, target: arm, duration: 0.5}         # execution: malformed joint state, zero in the same cycle
- {kind: silence, target: arm, duration: 0.5}     # execution: its joint-state watchdog (input_timeout)
- {kind: freeze, target: human, duration: 1.0}    # perception: frozen tracker (identical skeletons), shells invalid
- {kind: nan, target: human, duration: 0.5}       # perception: NaN skeletons ignored, stale after skeleton_timeout
- {kind: unknown_frame, target: human, duration: 0.5}  # perception: skeletons refused for their frame, stale after skeleton_timeout
- {kind: silence, target: clock, duration: 1.0}   # /clock stalls 1 s of wall time: execution's wall-time watchdog
- {kind: kill, target: scheduler}                 # respawned, resumes from its state file (item 3)
