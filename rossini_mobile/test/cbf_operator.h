/// @file cbf_operator.h
/// The operator of the CBF tests and benchmark: the capsule skeleton of rossini_description/human/human.yaml
/// standing at a floor point, facing `yaw`, with the right arm held forward at chest height (he leads the
/// robot by the wrist, section 6.2.5), and the CbfHuman the controller reads from two consecutive poses.
#pragma once

#include "rossini_mobile/cbf_controller.h"

#include <rossini_core/description.h>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace rossini_mobile_test {

using rossini_core::Vec3;

/// Joint positions [m] in the world, in the model's joint order.
inline std::vector<Vec3> operatorJoints(const rossini_core::HumanModel& model, const Vec3& floor_point, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(floor_point);
  pose.rotate(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  std::vector<Vec3> joints = model.neutralPositions(pose);
  joints[model.jointIndex("r_elbow")] = pose * Vec3(0.25, -0.21, 1.25);
  joints[model.jointIndex("r_wrist")] = pose * Vec3(0.50, -0.21, 1.15);
  joints[model.jointIndex("r_hand")] = pose * Vec3(0.62, -0.21, 1.12);
  return joints;
}

/// The controller's view: capsules now, their end velocities from the previous joints over dt [s], the sphere
/// centred on the right wrist with radius R and rate R_dot.
inline rossini_mobile::CbfHuman operatorState(const rossini_core::HumanModel& model, const std::vector<Vec3>& now,
                                              const std::vector<Vec3>& before, double dt, double R, double R_dot) {
  rossini_mobile::CbfHuman h;
  h.capsules = model.capsulesAt(now);
  for (const rossini_core::HumanCapsuleSpec& c : model.capsules) {
    const std::size_t a = model.jointIndex(c.a), b = model.jointIndex(c.b);
    h.velocity_a.push_back((now[a] - before[a]) / dt);
    h.velocity_b.push_back((now[b] - before[b]) / dt);
  }
  const std::size_t w = model.jointIndex("r_wrist");
  h.follow_center = now[w];
  h.follow_velocity = (now[w] - before[w]) / dt;
  h.radius = R;
  h.radius_rate = R_dot;
  return h;
}

}  // namespace rossini_mobile_test
