# The fault campaign of launch/faults.launch on the Datalogic composition (issue 21 item 1), one fault at a time
# while the robot moves (rossini_sim/scripts/fault_injector.py). Cameras: cell datalogic (24 Hz); robot: arm;
# human: the tracker's skeleton (240 Hz).
- {kind: freeze, target: cam_nw, duration: 1.0}   # RS4: frozen at the third identical cloud
- {kind: silence, target: cam_ne, duration: 1.0}  # RS4: the camera's watchdog (two frame periods)
- {kind: nan, target: arm, duration: 0.5}         # execution: malformed joint state, zero in the same cycle
- {kind: silence, target: arm, duration: 0.5}     # execution: its joint-state watchdog (input_timeout)
- {kind: freeze, target: human, duration: 1.0}    # perception: frozen tracker (identical skeletons), shells invalid
- {kind: nan, target: human, duration: 0.5}       # perception: NaN skeletons ignored, stale after skeleton_timeout
- {kind: kill, target: scheduler}                 # respawned, resumes from its state file (item 3)
