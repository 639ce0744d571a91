# A tolerance of one joint of a FollowJointTrajectory goal (control_msgs/JointTolerance's fields).
# 0: the server's default; < 0: no tolerance.
string name
float64 position      # [rad | m]
float64 velocity      # [rad/s | m/s]
float64 acceleration  # [rad/s^2 | m/s^2]
