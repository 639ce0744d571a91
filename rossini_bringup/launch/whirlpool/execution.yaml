# Execution-layer parameters for the Whirlpool use case (override rossini_execution/config/execution.yaml).
# Thesis 4.3.3: "Since no velocity interface is available, the robot is position controlled at T_r = 100 ms
# integrating the desired velocities computed by the flexible execution layer" (eq. 3.20: q_ref = q + qdot T_r).
# The ISO/TS 15066 rows then use T_r = 100 ms (rossini_description/cells/whirlpool.yaml, safety.reaction_time).
rate: 10.0               # [Hz] one position set-point every T_r = 100 ms
control_interface: position
give_up_timeout: 10.0    # [s] then the task fails (no rescheduling here: the scheduler runs the baseline)
speed_scale: 0.5         # nominal trajectories at half the joint speed limits (collaborative operation)
input_timeout: 0.3       # [s] RS4 publishes once per camera frame (24 Hz); three 100 ms cycles
human_clearance: 0.05    # [m] margin that plans keep beyond the protective distance from the operator's shells
tracking_gain: 5.0       # [1/s] position feedback toward q(s): K T_r = 0.5 (the default 20 1/s gives K T_r = 2, and
                         # the arm oscillated about each goal for ever; ExecutionControllerOptions refuses K T_r > 1)
