#pragma once
// The safety invariant of a composed run against the simulator's ground truth (issue 14): in every control
// cycle in which the robot moves, the commanded speed of each link toward the true human is at most v_max of
// eq. 3.14 at the true separation, with the true human speed toward it, and no link touches the true human.
// Besides, no link ever reaches into a zone the robot may not enter (a cell's human_only areas, e.g. the cyan zone
// of the Whirlpool cell, thesis Fig. 4.11b), whether it moves or not.
// No roscpp: the node ground_truth_monitor feeds it from /execution/scaling_state, /joint_states and
// /sim/ground_truth/human_capsules.
#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>
#include <rossini_core/ssm.h>

#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <vector>

namespace rossini_execution {

/// One true-human capsule: world frame [m], velocity [m/s] (its faster end point).
struct TrueHumanCapsule {
  rossini_core::Capsule capsule;
  rossini_core::Vec3 velocity = rossini_core::Vec3::Zero();
};

/// An axis-aligned zone of `world` that no robot link may reach into [m].
struct ForbiddenZone {
  std::string name;
  rossini_core::Vec3 min = rossini_core::Vec3::Zero();
  rossini_core::Vec3 max = rossini_core::Vec3::Zero();
};

/// Counts over the checked cycles.
struct GroundTruthTally {
  long cycles = 0;         ///< cycles checked
  long moving = 0;         ///< of them, with a joint commanded faster than GroundTruthCheck::kMoving
  long rows = 0;           ///< (link, cycle) pairs checked while moving
  long violations = 0;     ///< rows whose speed toward the true human exceeded v_max (+ tolerance)
  long contacts = 0;       ///< rows with the link touching the true human while moving
  double max_ratio = 0.0;  ///< largest speed toward the true human / v_max over rows with v_max > 1e-9 m/s
  double min_distance = std::numeric_limits<double>::infinity();  ///< [m] smallest true link-human distance (moving)
  std::vector<std::string> first_violations;                      ///< the first few violations, described
  long zone_intrusions = 0;  ///< cycles in which a link reached into a forbidden zone
  /// [m] smallest distance of a link's surface to a forbidden zone over all cycles (< 0: inside); +inf: no zone
  double min_zone_clearance = std::numeric_limits<double>::infinity();
  std::vector<std::string> first_intrusions;  ///< the first few intrusions, described
};

class GroundTruthCheck {
 public:
  static constexpr double kMoving = 1e-3;     ///< [rad/s] a joint commanded faster than this moves the robot
  static constexpr double kTolerance = 1e-6;  ///< [m/s] numerical slack of the speed comparison
  static constexpr std::size_t kKeptViolations = 10;

  /// `base` = world <- chain root; `ssm` = the eq. 3.14 parameters of the check (e.g. Table 4.3's).
  GroundTruthCheck(rossini_core::KinematicChain chain, Eigen::Isometry3d base, rossini_core::SsmParameters ssm);

  /// Checks one control cycle at time t [s]: the configuration q [rad], the command q_dot [rad/s] and the true
  /// human capsules (extrapolated by the caller to t). Throws std::invalid_argument on a q or q_dot of the
  /// wrong size or with non-finite entries.
  void check(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
             const std::vector<TrueHumanCapsule>& human);

  /// The zones that check() watches from now on (none by default).
  void setForbiddenZones(std::vector<ForbiddenZone> zones) { zones_ = std::move(zones); }

  const GroundTruthTally& tally() const { return tally_; }

 private:
  void checkZones(double t, const Eigen::VectorXd& q);

  rossini_core::KinematicChain chain_;
  Eigen::Isometry3d base_;
  rossini_core::SsmParameters ssm_;
  std::vector<ForbiddenZone> zones_;
  GroundTruthTally tally_;
};

}  // namespace rossini_execution
