# Execution-layer parameters for the Datalogic use case (override rossini_execution/config/execution.yaml).
# Thesis 4.3.2: "The robot used is a UR10, that is velocity controlled at f = 250 Hz".
rate: 250.0              # [Hz] control rate (the ur10e model's driver rate is 500 Hz)
control_interface: velocity
give_up_timeout: 10.0    # [s] then the task fails and the scheduler reassigns it
speed_scale: 0.5         # nominal trajectories at half the joint speed limits (collaborative operation)
input_timeout: 0.2       # [s] RS4 publishes once per camera frame (24 Hz); a separation can be 0.1 s old on
                         # this 2-core machine under the whole architecture without any fault
human_clearance: 0.05    # [m] margin that plans keep beyond the protective distance from the operator's shells:
                         # operator and robot fill the same box side by side (Fig. 4.8)
