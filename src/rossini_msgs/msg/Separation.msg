# RS4 output (section 4.2.1): separation between the human and the robot voxel sets, and the ISO/TS 15066
# speed limit derived from it. Published every camera frame.
Header header                        # stamp = newest cloud fused into this estimate; frame_id = `world`
bool valid                           # false: a camera is missing/stale/untransformable or the input is malformed
bool stop                            # true: contact (d_min within one voxel, merged clusters) or fail-safe; the robot must stop
string reason                        # cause of !valid or stop, naming the camera/frame/condition (empty otherwise)
float64 min_distance                 # [m] d_min between the closest human and robot voxels; +inf when no human voxel exists
geometry_msgs/Point closest_human_point   # [m] x_H in `world`
geometry_msgs/Point closest_robot_point   # [m] x_R in `world`
geometry_msgs/Vector3 direction      # n_RH = (x_H - x_R) / d_min, unit vector robot -> human in `world` (eq. 4.1); zero when undefined
float64 human_speed                  # [m/s] v_h, filtered human speed toward the robot (>= 0)
float64 max_robot_speed              # [m/s] v_r,max, robot speed toward the human allowed by eq. 3.14 (>= 0)
float64 delta_s                      # [-] in [0, 1]: upper bound of the scaling factor alpha in (3.16); 0 when stop
LinkSeparation[] links               # per robot link (in the robot model's capsule order): its closest human voxel
uint32 occupied_voxels               # voxels observed occupied in the monitored volume
uint32 occluded_voxels               # voxels of the monitored volume that no camera observes
uint32 human_voxels                  # voxels labelled human (occupied non-robot non-background, plus unexplained occluded)
uint32 robot_voxels                  # voxels labelled robot
