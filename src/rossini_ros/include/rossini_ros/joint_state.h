/// @file joint_state.h
/// One robot's joint positions and velocities from a sensor_msgs/JointState, by one rule for every layer
/// (in a safety stack the same input must be judged the same way everywhere):
/// - a message that lacks one of the chain's joints belongs to another robot: `OtherRobot` (ignore it);
/// - a position array not as long as the name array, a velocity array neither empty nor as long, or a
///   position or velocity of a chain joint that is not finite: `Malformed`, and `error` names the array or
///   the joint; the consumer must not use the message (the execution layer holds the robot, the monitors
///   keep their last good state and their watchdogs see the silence);
/// - otherwise `Ok`: q in chain order [rad | m], and q_dot [rad/s | m/s] when the message has velocities
///   (empty when it has none; a consumer that needs them treats that as malformed).
#pragma once

#include <sensor_msgs/JointState.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rossini_ros {

struct JointReading {
  enum class Status { Ok, OtherRobot, Malformed };
  Status status = Status::OtherRobot;
  Eigen::VectorXd q;
  Eigen::VectorXd q_dot;  ///< empty when the message has no velocities
  std::string error;      ///< Malformed: what is wrong
  bool ok() const { return status == Status::Ok; }
};

/// Reads the joints `names` (chain order) from `msg` (see the file comment).
JointReading readJoints(const sensor_msgs::JointState& msg, const std::vector<std::string>& names);

}  // namespace rossini_ros
