# Default parameters of rossini_perception/SafetyShellsNodelet (README.md). cell_file comes from the launch file.
latency: 0.04            # [s] tracking latency (human_sim delivers 0.02 s after the measurement; margin x2)
reaction_time: 0.1       # [s] until the consumer of the shells reacts
padding: 0.02            # [m] constant padding (tracking noise, 4 sigma of human_sim's 5 mm)
voxel_margin: 0.0        # [m] added to a voxel centre's distance (set half a voxel diagonal to cover whole voxels)
fusion_distance: 0.25    # [m] RS4 voxels within this of a limb's surface enlarge that limb; farther ones form extra capsules
cluster_distance: 0.1    # [m] single-linkage distance of voxel clusters (orphans, stale envelope)
max_human_speed: 1.6     # [m/s] growth of the stale envelope (ISO 13855 walking speed)
skeleton_timeout: 0.1    # [s] older skeleton -> valid=false, envelope of the voxels
voxel_timeout: 0.5       # [s] older voxel cloud is not used for the envelope
check_rate: 50.0         # [Hz] staleness check
frozen_samples: 3        # skeletons in a row with new stamps and identical joints = a frozen tracker (stale); 0: off
robot_latency: 0.01      # [s]
robot_reaction_time: 0.1 # [s]
robot_padding: 0.01      # [m]
