/// @file trajectory_scaler.h
/// Trajectory scaling of section 3.4.2: problem (3.16) has the single variable alpha, so it is solved
/// exactly as an intersection of intervals, every control cycle.
///
///   max alpha  s.t.  J_ri q'(s) s_dot alpha <= v_max,i        for every control point i (eq. 3.17, 3.14)
///                    qd_min <= q'(s) s_dot alpha <= qd_max
///                    qdd_min <= (q'(s) s_dot alpha - qd) / T_r <= qdd_max
///                    0 <= alpha <= delta_s
/// then q_dot_cmd = q'(s) s_dot alpha (3.18), s_new = s + s_dot alpha T_r (3.19), beta = alpha <= alpha_min
/// (3.21).
///
/// Safety first: the ISO/TS 15066 rows and 0 <= alpha <= delta_s are hard. If the acceleration rows cannot
/// be met together with them (the robot cannot slow down that fast), alpha is the largest value the hard
/// rows allow and `acceleration_relaxed` is set; the robot is never commanded above its speed limit toward
/// the human. Non-finite input gives alpha = 0 with a reason.
#pragma once

#include "rossini_core/geometry.h"
#include "rossini_core/kinematics.h"
#include "rossini_core/ssm.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rossini_execution {

/// One row of the ISO/TS 15066 constraint of (3.16).
struct ControlPoint {
  std::string name;  ///< e.g. the link name
  Eigen::RowVectorXd
      jacobian;              ///< J_ri = n_i^T [J_i 0] (eq. 3.17), 1 x n: [m/s] toward the human per joint velocity unit
  double v_max = 0.0;        ///< [m/s] v_max,i of eq. 3.14 for this point (>= 0)
  double distance = 0.0;     ///< [m] to the nearest human capsule
  double human_speed = 0.0;  ///< [m/s] v_h: that capsule's speed toward this point (>= 0)
};

struct ScalingLimits {
  Eigen::VectorXd qd_min, qd_max;    ///< [rad/s | m/s] joint velocity limits
  Eigen::VectorXd qdd_min, qdd_max;  ///< [rad/s^2 | m/s^2] joint acceleration limits
  double T_r = 0.002;                ///< [s] control period (the robot's execution time of (3.16))
  double alpha_min = 0.2;            ///< threshold of beta (eq. 3.21)
};

struct ScalingInput {
  Eigen::VectorXd q_prime;  ///< q'(s), the path tangent
  double s_dot = 0.0;       ///< [1/s] nominal path speed of the timed trajectory at s
  Eigen::VectorXd q_dot;    ///< current joint velocity
  std::vector<ControlPoint> points;
  double delta_s = 1.0;  ///< upper bound from the RS4 (0 = stop)
};

struct ScalingResult {
  double alpha = 0.0;
  bool beta = false;                  ///< replan request (3.21)
  bool acceleration_relaxed = false;  ///< the acceleration rows conflicted with the hard rows
  std::string binding;                ///< which constraint set alpha ("delta_s", "iso:<point>", "velocity:<j>", ...)
  Eigen::VectorXd q_dot_cmd;          ///< eq. 3.18
  std::vector<double> velocity_toward_human;  ///< J_ri q' s_dot alpha per control point [m/s]
};

class TrajectoryScaler {
 public:
  explicit TrajectoryScaler(ScalingLimits limits);
  ScalingResult solve(const ScalingInput& in) const;
  /// eq. 3.19
  static double advance(double s, double s_dot, double alpha, double T_r) { return s + s_dot * alpha * T_r; }
  const ScalingLimits& limits() const { return limits_; }

 private:
  ScalingLimits limits_;
};

/// The control points of a robot at configuration q (root frame = the frame of the human capsules): for
/// every link capsule, the closest human capsule gives the distance d_i, the direction n_i (robot -> human)
/// and the point on the link whose jacobian forms J_ri; the human's speed toward that point (the capsule's
/// velocity projected on -n_i) and d_i give v_max,i by eq. 3.14.
std::vector<ControlPoint> controlPoints(const rossini_core::KinematicChain& chain, const Eigen::VectorXd& q,
                                        const std::vector<rossini_core::Capsule>& human,
                                        const std::vector<rossini_core::Vec3>& human_velocities,
                                        const rossini_core::SsmParameters& ssm);

}  // namespace rossini_execution
