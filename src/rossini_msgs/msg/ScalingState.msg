# State of the trajectory scaling (section 3.4.2) at one control cycle, for plots and tests.
Header header                        # stamp = control cycle time
float64 alpha                        # [-] scaling factor, solution of (3.16)
float64 delta_s                      # [-] upper bound from the RS4 (0 = stop)
bool beta                            # replan request of eq. 3.21 (alpha <= alpha_min)
float64 s                            # [-] curvilinear abscissa of the path
float64 s_dot                        # [1/s] nominal path speed
string[] control_points              # names of the control points (links), in the order of the arrays below
float64[] distances                  # [m] distance of each control point to the nearest human capsule
float64[] velocities_toward_human    # [m/s] J_ri q' s_dot alpha: commanded velocity of each point toward the human
float64[] velocity_limits            # [m/s] v_max,i of eq. 3.14 for each point
float64[] command                    # [rad/s | m/s] q_dot_cmd of eq. 3.18 sent this cycle, chain order (zero on hold)
bool commanded                       # a command was published this cycle (false only with ~command_when_idle false,
                                     # while no goal runs and the robot has come to rest)
string binding                       # the constraint of (3.16) that set alpha ("delta_s", "iso:<point>", "velocity:<j>", ...)
bool protective_stop                 # a control point was inside its protective separation distance (alpha = 0)
string protective_stop_detail        # during a protective stop: where the braking envelope reached the human, and whether the robot holds or retreats (and why)
string hold_reason                   # non-empty when an input condition forced alpha = 0 (stale/invalid input, RS4 stop, no trajectory)
time shells_stamp                    # stamp of the human shells used this cycle (0 when none)
time separation_stamp                # stamp of the RS4 separation used this cycle (0 when none)
