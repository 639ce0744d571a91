# Execution-layer parameters for the Schindler use case (override rossini_execution/config/execution.yaml).
# Thesis 4.3.3: the SUPSI arm has no velocity interface, "the desired velocities computed by the flexible execution
# layer are integrated and the robot is position controlled at T_r = 20 ms" (eq. 3.20: q_ref = q + qdot T_r).
# The ISO/TS 15066 rows then use T_r = 20 ms (rossini_description/cells/schindler.yaml, safety.reaction_time).
rate: 50.0               # [Hz] one position set-point every T_r = 20 ms
control_interface: position
give_up_timeout: 10.0    # [s] then the task fails (no rescheduling here: the scheduler runs the baseline)
speed_scale: 0.5         # nominal trajectories at half the joint speed limits (collaborative operation)
input_timeout: 0.2       # [s] RS4 publishes once per camera frame (24 Hz), as in the Datalogic use case
human_clearance: 0.05    # [m] margin that plans keep beyond the protective distance from the operator's shells
