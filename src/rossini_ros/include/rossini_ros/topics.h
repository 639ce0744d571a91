/// @file topics.h
/// The one place where rossini's topic, service and action names are defined. Names are relative to
/// the node's namespace (ROS name resolution: a node in namespace /cell_a subscribes to /cell_a/rs4/separation),
/// so that a cell runs under `<group ns>` and two robots run side by side; at the root namespace they are the
/// names of docs/architecture.md (/rs4/separation, ...). Only /clock is global (roscpp reads sim time there).
/// Per-robot and per-camera names take the instance name from the cell file (e.g. robot "arm", camera "cam_north").
#pragma once

#include <string>

namespace rossini_ros {
namespace topics {

// ---- simulator (/sim/*): stands in for the hardware
inline const std::string kClock = "/clock";              ///< rosgraph_msgs/Clock (sim time)
inline const std::string kJointStates = "joint_states";  ///< sensor_msgs/JointState
/// std_msgs/Float64MultiArray [rad/s | m/s], one value per chain joint (ros_control JointGroupVelocityController style)
inline std::string velocityCommand(const std::string& robot) {
  return "sim/" + robot + "/joint_group_velocity_controller/command";
}
/// std_msgs/Float64MultiArray [rad | m], one value per chain joint (JointGroupPositionController style)
inline std::string positionCommand(const std::string& robot) {
  return "sim/" + robot + "/joint_group_position_controller/command";
}
/// geometry_msgs/Twist for mobile bases (diff drive uses linear.x and angular.z; omni also linear.y)
inline std::string baseVelocityCommand(const std::string& robot) { return "sim/" + robot + "/cmd_vel"; }
inline const std::string kHumanSkeleton =
    "sim/human/skeleton";  ///< rossini_msgs/HumanSkeleton (non-safe tracking input)
/// rossini_msgs/CapsuleArray: ground truth for evaluation only; no layer may subscribe to it.
inline const std::string kGroundTruthHuman = "sim/ground_truth/human_capsules";
/// rossini_msgs/HumanState: the simulated operator's own account of his task (human_agent): the true remaining
/// time of the task he works at. Evaluation and the simulator only; no layer reads it.
inline const std::string kGroundTruthHumanState = "sim/ground_truth/human_state";
/// sensor_msgs/PointCloud2, organized, frame cameraFrame(name)
inline std::string cameraPoints(const std::string& camera) { return "sim/cameras/" + camera + "/points"; }
inline std::string cameraFrame(const std::string& camera) { return camera + "_optical_frame"; }
/// rossini_msgs/SimFault: a fault the simulated hardware plays (freeze, silence, NaN); only the simulator reads it
inline const std::string kSimFaults = "sim/faults";
/// rossini_msgs/SceneObjects: ground-truth object poses and statuses published by the simulator
inline const std::string kSimObjects = "sim/objects";

// ---- RS4 (/rs4/*)
inline const std::string kSeparation = "rs4/separation";  ///< rossini_msgs/Separation
inline const std::string kSafeStop = "rs4/stop";          ///< std_msgs/Bool, latched
/// sensor_msgs/PointCloud2 in `world`: centres of the labelled voxels, fields x y z (float32) and label
/// (uint8: 0 free is never sent, 1 occupied background, 2 occluded-possibly-human, 3 human, 4 robot)
inline const std::string kLabelledVoxels = "rs4/voxels";
/// sensor_msgs/PointCloud2 in `world`: centres of the voxels treated as human (human + unexplained occluded)
inline const std::string kHumanVoxels = "rs4/human_voxels";
inline const std::string kVoxelMarkers = "rs4/markers";  ///< visualization_msgs/MarkerArray (lazy)
/// rossini_msgs/Octomap (octomap_msgs/Octomap's fields and MD5 sum) in the cell frame, binary, at ~octomap_rate (lazy)
inline const std::string kOctomapBinary = "rs4/octomap_binary";

// ---- perception (/perception/*)
inline const std::string kHumanShells = "perception/human_capsules";  ///< rossini_msgs/CapsuleArray
inline const std::string kRobotShells = "perception/robot_capsules";  ///< rossini_msgs/CapsuleArray
inline const std::string kHumanState = "perception/human_state";      ///< rossini_msgs/HumanState
inline const std::string kSceneObjects = "perception/scene_objects";  ///< rossini_msgs/SceneObjects

// ---- cognitive (/cognitive/*)
inline const std::string kHumanCommand = "cognitive/human_command";  ///< rossini_msgs/HumanCommand
inline const std::string kTaskEvents = "cognitive/task_events";      ///< rossini_msgs/TaskEvent
inline const std::string kSchedule = "cognitive/schedule";           ///< rossini_msgs/Schedule, latched
inline const std::string kHumanTask =
    "cognitive/human_task";  ///< std_msgs/String, latched: the task the human should do now ("" = none)
inline const std::string kAssignJobService = "cognitive/assign_job";  ///< rossini_msgs/AssignJob
/// std_msgs/String for the AND/OR scheduler: "remove NAME" | "add NAME human|robot [LEVEL]" (actor substitution)
inline const std::string kActorCommand = "cognitive/actor_command";

// ---- execution (/execution/*)
inline const std::string kExecuteTaskAction = "execution/execute_task";  ///< rossini_msgs/ExecuteTask action
/// rossini_control_msgs/FollowJointTrajectory action (control_msgs' fields and MD5 sums): a trajectory from MoveIt
/// or a script, followed under the execution layer's scaling and stops (ros_control's
/// <controller>/follow_joint_trajectory)
inline const std::string kFollowJointTrajectoryAction = "execution/follow_joint_trajectory";
inline const std::string kScalingState = "execution/scaling_state";  ///< rossini_msgs/ScalingState
/// rossini_msgs/TaskStatus: the latest ExecuteTask goal (task_id, request_id) and whether it runs or how it ended
inline const std::string kTaskStatusService = "execution/task_status";
/// Speed-override outputs for a stack that keeps its own controller (each control cycle, while subscribed):
/// alpha as std_msgs/Float64 in [0, 1] (ur_robot_driver's speed_scaling_factor convention) and as
/// std_msgs/Int64 floor(100 alpha) in [0, 100] (CNR ssm_safety's /safe_ovr_1 convention).
inline const std::string kSpeedScaling = "execution/speed_scaling";
inline const std::string kSpeedOverride = "execution/speed_override";
/// std_srvs/Trigger: pause the robot (alpha = 0, the trajectory kept) and resume it (Pilz hold / unhold style).
inline const std::string kHoldService = "execution/hold";
inline const std::string kUnholdService = "execution/unhold";

// ---- mobile manipulators (/mobile/*): the CBF controller of section 6.2 (rossini_mobile/CbfNodelet)
inline const std::string kCbfState = "mobile/cbf_state";    ///< rossini_msgs/CbfState, one per control cycle
inline const std::string kCbfRadius = "mobile/cbf_radius";  ///< std_msgs/Float64 [m]: the R(t) wanted
inline const std::string kCbfEnable = "mobile/cbf_enable";  ///< std_srvs/SetBool: switch the controller on/off
inline const std::string kCbfMode =
    "mobile/cbf_mode";  ///< rossini_msgs/CbfMode: centre and weights (latched by the sender)
/// sensor_msgs/JointState: the goal q_f of the predictable planner of section 6.1 (rossini_mobile/PredictableNodelet),
/// every chain joint by name
inline const std::string kPredictableGoal = "mobile/predictable_goal";
inline const std::string kPredictableState =
    "mobile/predictable_state";  ///< rossini_msgs/PredictableState, one per control cycle
/// std_msgs/Float64 [m]: lambda_h for the next plan (the operator's confidence: large = confident)
inline const std::string kPredictableLambda = "mobile/predictable_lambda";

// ---- snapshots (rossini_snapshot); config/default.rviz and the Python test checkers spell these out
inline const std::string kSnapshotService = "snapshot/render";  ///< rossini_msgs/Snapshot
inline const std::string kCellMarkers =
    "snapshot/cell_markers";  ///< visualization_msgs/MarkerArray, latched: cell geometry, areas, cameras
inline const std::string kHumanCapsuleMarkers =
    "snapshot/human_capsules";  ///< visualization_msgs/MarkerArray of the human shells

}  // namespace topics
}  // namespace rossini_ros
