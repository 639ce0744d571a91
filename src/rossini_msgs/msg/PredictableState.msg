# One control cycle of the safe and predictable dynamic planner of thesis section 6.1 (rossini_mobile/PredictableNodelet).
# Positions in header.frame_id (the cell frame, normally `world`).
Header header                     # stamp = the joint state's
bool ok                           # false: stopped (no plan, bad or stale input, (6.10) without a solution; see error)
string error
float64 lambda_h                  # [m] the largest cube edge of the running plan's tubes, or of the next plan
float64 trajectory_time           # [s] t of q_des(t) since the plan started
float64 duration                  # [s] the nominal duration of q_des
bool finished                     # q_des ended and the robot is within goal_tolerance of q_f
string[] control_points           # the links whose capsule centres are kept in their tubes
uint32[] cubes                    # per control point: the cube that holds it (index in its tube)
geometry_msgs/Point[] points      # [m] per control point: its position at q^v
float64[] path_deviation          # [m] per control point: distance to its nominal path
string[] iso_links                # per ISO row (3.14): the link
float64[] toward_human            # [m/s] per ISO row: the link's commanded speed toward the operator
float64[] v_max                   # [m/s] per ISO row: beta_rh of (3.14)
bool acceleration_relaxed         # the acceleration rows were dropped this cycle
int32 qp_solves                   # QPs of the branch and bound
bool complete                     # the branch and bound finished within its budget
float64 solve_time                # [s] wall time of the Optimizer's step
float64[] reference               # qd_ref = u of (6.10), chain joints
float64[] command                 # qd_cmd of the low-level PD (6.12), chain joints
