# rossini_mobile/CbfNodelet in the transport of section 6.2.5 (launch/cbf.launch); the other parameters keep
# their defaults (rossini_mobile/README.md). The phases' weights and centre come from commands.yaml.
robot: arm
follow_joint: r_wrist     # x_H of (6.22): the thesis centres the sphere on the human wrist
radius: 1.0               # [m] R(t) until the first command
radius_rate_limit: 0.5    # [m/s] how fast R(t) follows a voice command
input_timeout: 0.1        # [s]
start_enabled: false      # "the control was momentarily deactivated ... in the initial phase" (6.2.5)
tcp: [0.0, 0.0, 0.15]     # [m] the gripper's TCP beyond tool0 (cells/mobile_cbf.yaml)
