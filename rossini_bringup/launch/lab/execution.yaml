# Execution-layer parameters for the lab demo (override rossini_execution/config/execution.yaml). use_separation
# follows lab.launch's rs4 argument (false by default: thesis 4.3.1 ran OptiTrack instead of RS4 and perception).
give_up_timeout: 10.0   # [s] then the task fails (NO_PLAN / INFEASIBLE_HORIZON / STOPPED) and the scheduler reassigns it
speed_scale: 0.5        # nominal trajectories at half the UR10e joint speed limits (collaborative operation)
input_timeout: 0.2       # [s] RS4 publishes once per camera frame (24 Hz); on this 2-core machine under the whole
                         # architecture a separation can be 0.1 s old without any fault
human_clearance: 0.05    # [m] margin that plans keep beyond the protective distance from the operator's shells. The
                         # operator's wrists work ~0.45 m from the nearest goal of the neighbouring area, and the shells
                         # grow by 0.14 s of his motion; the lab scenarios (test/lab.test) were run with 0.05 m
