# One control cycle of the CBF-QP controller of thesis section 6.2 (rossini_mobile/CbfNodelet).
# Positions in header.frame_id (the cell frame, normally `world`); h values as in rossini_mobile/README.md.
Header header                    # stamp = the joint state's
bool enabled                     # false: switched off (~enable service); the robot brakes and holds
bool ok                          # false: bad or stale input, or a failed QP; the robot brakes (see error)
string error
string mode                      # the CbfMode's name in force ("" until one arrived)
uint8 centre                     # its CbfMode centre
float64 radius                   # [m] R(t) of the follow sphere (6.22)
float64 radius_rate              # [m/s] dR/dt
geometry_msgs/Point end_effector # [m]
geometry_msgs/Point follow_center  # [m] the sphere's centre: the follow joint, or where the mode anchored it
geometry_msgs/Point follow_joint # [m] the operator's follow joint (x_H of 6.22)
float64 follow_distance          # [m] |end_effector - follow_center|, also while braking (NaN: no robot or operator)
float64 h_follow                 # [m] R - follow_distance
float64 h_orientation            # [m]
float64 h_manipulability         # [-]
float64 min_safety_h             # [m] min over the links of (capsule distance to the operator - d_safe); inf: none
float64 follow_slack             # [m/s] slacks of (6.34) used this cycle (0: the CBF condition holds)
float64 orientation_slack
float64 manipulability_slack
float64 max_safety_slack         # [m/s] the largest safety slack the limits forced
bool safety_stage                # the safety QP was solved this cycle
int32 iterations                 # OSQP's, both QPs
float64 solve_time               # [s] wall time of the controller's step
float64[] command                # [v m/s, omega rad/s, arm joint velocities rad/s]
