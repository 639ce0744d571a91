#include "rossini_ros/joint_state.h"

#include <algorithm>
#include <cmath>

namespace rossini_ros {

JointReading readJoints(const sensor_msgs::JointState& msg, const std::vector<std::string>& names) {
  JointReading r;
  std::vector<std::size_t> index(names.size());
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto it = std::find(msg.name.begin(), msg.name.end(), names[j]);
    if (it == msg.name.end()) return r;  // another robot's joint states
    index[j] = static_cast<std::size_t>(it - msg.name.begin());
  }
  r.status = JointReading::Status::Malformed;
  if (msg.position.size() != msg.name.size()) {
    r.error = "joint state has " + std::to_string(msg.position.size()) + " positions for " +
              std::to_string(msg.name.size()) + " names";
    return r;
  }
  const bool velocities = !msg.velocity.empty();
  if (velocities && msg.velocity.size() != msg.name.size()) {
    r.error = "joint state has " + std::to_string(msg.velocity.size()) + " velocities for " +
              std::to_string(msg.name.size()) + " names";
    return r;
  }
  const auto n = static_cast<Eigen::Index>(names.size());
  r.q.resize(n);
  if (velocities) r.q_dot.resize(n);
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto k = index[j];
    const auto i = static_cast<Eigen::Index>(j);
    r.q[i] = msg.position[k];
    if (!std::isfinite(r.q[i])) {
      r.error = "joint state: position of " + names[j] + " is not finite";
      return r;
    }
    if (!velocities) continue;
    r.q_dot[i] = msg.velocity[k];
    if (!std::isfinite(r.q_dot[i])) {
      r.error = "joint state: velocity of " + names[j] + " is not finite";
      return r;
    }
  }
  r.status = JointReading::Status::Ok;
  return r;
}

}  // namespace rossini_ros
