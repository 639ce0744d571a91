/// @file collision_checker.h
/// Collision checking of a robot's link capsules (rossini_description convention) against the cell's
/// static geometry (boxes, cylinders), the current human capsules and keep-out boxes (the work areas the
/// human occupies, ExecuteTask avoid_areas), with FCL. Frame: the cell's `world`.
#pragma once

#include "rossini_core/description.h"
#include "rossini_core/kinematics.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace rossini_execution {

/// A box no link capsule may enter: a work area of the cell that the human occupies.
struct KeepOutBox {
  std::string name;        ///< for messages (the area id)
  rossini_core::Aabb box;  ///< [m] in `world`
};

class CollisionChecker {
 public:
  /// `base` is the pose of the chain's root link in world. `clearance` [m] pads every robot capsule.
  CollisionChecker(rossini_core::KinematicChain chain, const Eigen::Isometry3d& base,
                   const std::vector<rossini_core::GeometrySpec>& static_geometry, double clearance);
  ~CollisionChecker();
  CollisionChecker(CollisionChecker&&) noexcept;

  /// Replaces the human capsules (world frame, radii already padded by the perception layer).
  void setHumanCapsules(const std::vector<rossini_core::Capsule>& capsules);

  /// Replaces the keep-out boxes (none by default).
  void setKeepOut(std::vector<KeepOutBox> boxes);
  /// Names of the keep-out boxes that a link capsule of `q` enters (in the order given to setKeepOut).
  std::vector<std::string> keepOutViolations(const Eigen::VectorXd& q) const;

  /// True when no link capsule (except the root's and its first child's, which sit on the mounting
  /// surface) touches the static geometry, no link capsule touches a human capsule and none enters a
  /// keep-out box. Non-finite or out-of-limit configurations are invalid.
  bool isValid(const Eigen::VectorXd& q, std::string* why = nullptr) const;
  /// Smallest distance [m] from any checked link capsule to the static geometry and the human capsules.
  double clearance(const Eigen::VectorXd& q) const;
  /// Smallest distance [m] from any link capsule (padded by `clearance`) to the human capsules; infinity
  /// without humans.
  double humanDistance(const Eigen::VectorXd& q) const;

  const rossini_core::KinematicChain& chain() const { return chain_; }

 private:
  struct Impl;
  rossini_core::KinematicChain chain_;
  Eigen::Isometry3d base_;
  double padding_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rossini_execution
