# Default parameters of rossini_execution/ExecutionNodelet (README.md explains each). cell_file and robot
# come from the launch file.
# The ISO/TS 15066 values (a_max, T_r, C, Z_d, Z_r) are the cell file's `safety` section, shared with RS4 and the
# ground-truth check (rossini_description/cells/<cell>.yaml).
alpha_min: 0.2              # eq. 3.21
input_timeout: 0.1          # [s] joint states, RS4 separation and human shells older than this: alpha = 0
use_separation: true        # require RS4 (delta_s, stop)
use_separation_rows: true   # RS4's closest pair gives an ISO/TS 15066 row of (3.16) (execution_controller.h)
separation_distance_margin: 0.0866  # [m] sqrt(3) x RS4's 0.05 m voxel edge, subtracted from d_min before eq. 3.14
separation_frame_period: 0.0417     # [s] RS4's frame period (24 Hz cameras), added with the separation's age to T_r
separation_direction_cone: 1.5708   # [rad] each RS4 row bounds the speed toward every direction within this of n
use_shells: true            # require the perception's human shells
retreat_in_protective_stop: false   # true: in the protective stop the robot may move if its braking envelope stays no closer to the human than holding
speed_limit_margin: 0.0     # [m] the ISO/TS 15066 rows bring the robot to rest this far outside the protective distance
human_max_speed: 2.0        # [m/s] protective stop: the operator's top speed (ISO 13855 hand speed), or the measured one if faster
human_max_acceleration: 20.0  # [m/s^2] protective stop: how fast a body part speeds up (a 0.3 m minimum-jerk reach in 0.3 s)
beta_enabled: true          # alpha <= alpha_min asks the planner for a new trajectory
beta_replan_period: 0.5     # [s] at most one beta replan per period
horizon_rate: 20.0          # [Hz] Alg. 4 horizon checks
horizon: 20                 # N configurations
horizon_step: 0.05          # [s] trajectory time between two horizon configurations (N * step = 1 s ahead)
planning_time: 0.5          # [s] RRT-Connect time limit per (re)plan
clearance: 0.01             # [m] padding of the link capsules for planning
human_clearance: 0.21       # [m] extra padding of the human shells for planning: clearance + 0.21 = C + Z_r of
                            # Table 4.3, so that planned paths stay out of the protective stop
# horizon_clearance: 0.21   # [m] the same padding for the horizon check (Alg. 4); default: human_clearance
give_up_timeout: 10.0       # [s] unplannable start, failed replanning, or a persistent stop before aborting the task
goal_tolerance: 0.002       # [rad | m]
tracking_gain: 20.0         # [1/s] feedback toward q(s), scaled with the command
speed_scale: 1.0            # fraction of the joint velocity limits used by the nominal trajectory
# rate: 500.0               # [Hz] control rate; default: the model's control.rate
# control_interface: velocity   # default: the model's
# command_topic: ""         # default: /sim/<robot>/joint_group_{velocity,position}_controller/command (ros_control's names)
command_when_idle: true     # false: commands only while a goal runs, until the robot is at rest after it (a ros_control
                            # group controller keeps its last command); the simulated robots brake without commands
