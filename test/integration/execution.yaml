# The user's parameters for rossini's execution layer in this cell (over rossini_execution/config/execution.yaml).
command_topic: joint_group_velocity_controller/command   # the arm's ros_control velocity group controller (relative)
command_when_idle: false   # commands only while a goal runs: the controller is the user's when rossini has no goal
control_interface: velocity
rate: 250.0                # [Hz] the controller's rate in this cell
input_timeout: 0.2         # [s] RS4 publishes once per camera frame (24 Hz); on two shared cores a frame can be late
beta_enabled: false        # a user's trajectory is followed, not replanned
