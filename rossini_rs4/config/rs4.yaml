# Defaults of rossini_rs4/SeparationMonitorNodelet (README.md). cell_file is required (set by rs4.launch).
resolution: 0.05            # [m] voxel edge
decay_time: 0.5             # [s] a cloud older than this is never fused (stale occupancy vanishes)
robot_padding: 0.08         # [m] added to the robot link capsules
cluster_tolerance: 0.09     # [m] PCL Euclidean clustering (> sqrt(3) * resolution: 26-connected voxels)
min_cluster_size: 15        # [voxels]
background_frames: 10       # updates of the EMPTY cell learned as background (the monitor stops meanwhile)
background_dilation: 2      # [voxels] dilation of the learned background (depth noise)
frozen_frames: 3            # identical clouds in a row with new stamps that make a camera frozen (not fused); 0: off
speed_time_constant: 0.2    # [s] human speed filter
reference_robot_speed: 1.0  # [m/s] delta_s = min(1, v_max / reference_robot_speed)
# The ISO/TS 15066 values (a_max, T_r, C, Z_d, Z_r) are the cell file's `safety` section, shared with execution.
octree_free_space: false    # also store the observed free voxels in the OcTree
octomap_rate: 1.0           # [Hz] the OcTree on /rs4/octomap_binary (rossini_msgs/Octomap) while subscribed; 0: never
# watchdog_time: 0.083      # [s] default: two frame periods of the slowest camera
# cameras: [cam_nw, cam_ne] # default: every camera of the cell
