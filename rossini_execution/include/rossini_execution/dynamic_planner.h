/// @file dynamic_planner.h
/// The dynamic planner of section 3.4.1 (Alg. 4) with replan() of Alg. 5: plan a time-optimal collision-
/// free trajectory, check a horizon of the next N configurations against the current human capsules at a
/// configurable rate, and replan from the last feasible configuration (or from the current one on a beta
/// request, eq. 3.21), merging the new trajectory with the old one (eq. 3.15).
///
/// Merge: the old trajectory is kept up to the current time t; from there the new path follows the old
/// path (known to be free) up to the last feasible horizon configuration q_rp and continues with the path
/// planned from q_rp to the goal; its time law starts at the current path speed, and the robot has the old
/// path prefix to slow down for the new one. For merge_blend seconds after the merge the trajectory moves
/// from the old one to the new one with a quintic blend, q = (1 - σ) q_old + σ q_new, σ(0) = σ'(0) = σ''(0)
/// = 0, σ(1) = 1, σ'(1) = σ''(1) = 0: position, velocity and acceleration are continuous (eq. 3.15) even
/// though the new time law is recomputed, not spliced (both follow the same, free path prefix meanwhile).
/// Every blended path is checked for collisions (blending cuts corners) and re-blended tighter if needed.
///
/// Feasibility and planning may use different human paddings: `checker` decides what is feasible (the horizon
/// check, the blended paths: the old path prefix is only known to be feasible); `planner` plans the new part,
/// usually with a wider padding (paths that keep out of the protective distance), and the `fallbacks`, in
/// order, when it finds no path (e.g. the robot already is inside the wider padding).
#pragma once

#include "rossini_execution/joint_space_planner.h"
#include "rossini_execution/time_parametrization.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rossini_execution {

/// A merged joint trajectory: time laws, each valid from its t0 until the next one's t0. Copying it is
/// cheap (the laws are shared and immutable), so the planner can hand a snapshot to the control loop.
class JointTrajectory {
 public:
  struct Piece {
    double t0;                                        ///< [s] trajectory time where this law takes over
    std::shared_ptr<const TimedPath> law;             ///< local time = t - t0
    std::shared_ptr<const std::vector<Piece>> prior;  ///< the trajectory before this merge (blended from), or null
    double blend = 0.0;  ///< [s] window after t0 of the quintic blend from `prior` to `law`
  };
  bool empty() const { return pieces_.empty(); }
  /// Trajectory time at which the last piece starts (0 before any replanning).
  double mergeTime() const { return pieces_.empty() ? 0.0 : pieces_.back().t0; }
  /// End time of the trajectory [s]; 0 when empty.
  double endTime() const { return pieces_.empty() ? 0.0 : pieces_.back().t0 + pieces_.back().law->duration(); }
  /// Position, and velocity d q / d t, at trajectory time t (clamped to [0, endTime()]). Throw
  /// std::logic_error when empty.
  Eigen::VectorXd position(double t) const;
  Eigen::VectorXd velocity(double t) const;
  Eigen::VectorXd acceleration(double t) const;
  /// Drops the pieces starting after t and appends `law` from t; with blend > 0 [s] the trajectory moves from
  /// the old one to `law` over [t, t + blend] (quintic blend, see the file comment).
  void mergeAt(double t, std::shared_ptr<const TimedPath> law, double blend = 0.0);

  /// Position, velocity and acceleration at trajectory time t of a piece list.
  struct State {
    Eigen::VectorXd q, v, a;
  };

 private:
  /// q, and v (order >= 1) and a (order >= 2) at t; the others are left empty.
  static State stateOf(const std::vector<Piece>& pieces, double t, int order);
  std::vector<Piece> pieces_;
};

struct DynamicPlannerOptions {
  int horizon = 20;                 ///< N configurations checked ahead (Alg. 4 line 6)
  double horizon_step = 0.05;       ///< [s] trajectory time between two horizon configurations
  double blend_deviation = 0.05;    ///< [rad] corner blending of the planned paths
  double grid_step = 0.005;         ///< TOPP-RA grid step
  double merge_blend = 0.1;         ///< [s] quintic blend from the old to the new trajectory after a merge
  Eigen::VectorXd qd_max, qdd_max;  ///< joint limits
};

class DynamicPlanner {
 public:
  /// The `fallbacks` must outlive the planner, as `checker` and `planner` do.
  DynamicPlanner(const CollisionChecker& checker, const JointSpacePlanner& planner, DynamicPlannerOptions options,
                 std::vector<const JointSpacePlanner*> fallbacks = {});

  /// Alg. 4 line 2: plans from q_i to q_f. Returns "" or the reason of failure.
  std::string start(const Eigen::VectorXd& q_i, const Eigen::VectorXd& q_f);
  /// A path given from outside (a FollowJointTrajectory goal), already checked by the caller: the trajectory is
  /// its time-optimal law under the joint limits, slowed uniformly to last `duration` [s] if that is longer (the
  /// limits' velocities times k and accelerations times k^2, k = optimal time / duration: exactly the optimal law
  /// stretched in time); the goal is the path's end. Throws std::runtime_error if TOPP-RA cannot traverse the path.
  void startAlong(const rossini_core::BlendedPath& path, double duration);

  struct Update {
    bool replanned = false;
    bool failed = false;  ///< replanning was needed but found no path (the caller stops the robot)
    bool goal_reached = false;
    /// a horizon configuration collides: if replanning also failed, the old trajectory must not be followed on
    bool horizon_infeasible = false;
    /// false when the new time law could not start at the current speed (the robot must brake harder than
    /// the limits allow along the prefix); the scaling layer then limits the command.
    bool velocity_continuous = true;
    std::string reason;
  };
  /// Alg. 4 lines 6-16 at the current trajectory time `t` (the q_c of eq. 3.20 as a time on the current
  /// trajectory): check the horizon, replan from the last feasible configuration if a configuration of the
  /// horizon collides, replan from the current configuration if `beta`. `at_rest`: the scaling holds the
  /// robot (alpha = 0), so a beta replan starts from rest, in the direction of the new path, instead of
  /// continuing along the old one. `lead_in` (beta replans at rest only): the configurations the new path
  /// goes through first, e.g. a retreat from the human; the path starts at the first one (where the held robot
  /// actually stands: the trajectory jumps there, by the tracking error, so that the tracking feedback does not
  /// pull the robot back along the old path) and the plan to the goal at the last one.
  Update update(double t, bool beta, bool at_rest = false, const std::vector<Eigen::VectorXd>& lead_in = {});

  bool hasTrajectory() const { return !trajectory_.empty(); }
  /// The merged trajectory (a cheap copy for the control loop).
  const JointTrajectory& trajectory() const { return trajectory_; }
  double mergeTime() const { return trajectory_.mergeTime(); }
  double endTime() const { return trajectory_.endTime(); }
  Eigen::VectorXd position(double t) const { return trajectory_.position(t); }
  Eigen::VectorXd velocity(double t) const { return trajectory_.velocity(t); }
  const Eigen::VectorXd& goal() const { return goal_; }
  int replans() const { return replans_; }

 private:
  std::string replan(double t_now, double t_rp, bool at_rest = false, const std::vector<Eigen::VectorXd>& lead_in = {});
  /// planner_, then the fallbacks until one succeeds; the reason of failure names every attempt.
  PlanResult plan(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const;
  /// A collision-free blended path through the waypoints, or nullopt.
  std::optional<rossini_core::BlendedPath> blend(const std::vector<Eigen::VectorXd>& waypoints) const;
  const CollisionChecker& checker_;
  const JointSpacePlanner& planner_;
  DynamicPlannerOptions options_;
  std::vector<const JointSpacePlanner*> fallbacks_;
  Eigen::VectorXd goal_;
  JointTrajectory trajectory_;
  int replans_ = 0;
  bool last_speed_lowered_ = false;
};

}  // namespace rossini_execution
