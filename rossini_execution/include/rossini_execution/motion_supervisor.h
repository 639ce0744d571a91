/// @file motion_supervisor.h
/// The planning side of the execution layer for one goal configuration at a time: plans the first
/// trajectory (OMPL RRT-Connect + TOPP-RA), then, called at the horizon rate, keeps it feasible against the
/// latest human capsules (Alg. 4-5) and answers beta requests (eq. 3.21), rate-limited. The control loop
/// (ExecutionController) follows snapshots of trajectory(). Times are the caller's clock [s]; `s` is the
/// controller's trajectory time.
///
/// Failure handling: if the horizon is infeasible and replanning fails, tick() reports `failing` (the
/// caller holds the robot: the old trajectory collides ahead) and keeps trying from wherever the robot
/// stopped; after give_up_timeout of continuous failure it reports `gave_up`.
#pragma once

#include "rossini_execution/collision_checker.h"
#include "rossini_execution/dynamic_planner.h"
#include "rossini_execution/joint_space_planner.h"

#include <rossini_core/description.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rossini_execution {

struct MotionSupervisorOptions {
  PlannerOptions planner;         ///< RRT-Connect time limit, check resolution, simplification
  DynamicPlannerOptions dynamic;  ///< horizon N and step, blending, TOPP-RA grid, joint limits
  double clearance = 0.01;        ///< [m] padding of the robot's link capsules in the collision checks
  /// [m] extra padding of the human capsules for planning: paths keep this much farther from the human
  /// than from the cell, so that they do not run into the protective stop (C + Z_d + Z_r - clearance)
  double human_clearance = 0.21;
  /// [m] extra padding of the human capsules for feasibility (the horizon check of Alg. 4 and the merged
  /// paths), <= human_clearance. Smaller: the horizon replans only when the path would (nearly) collide, and
  /// a path that merely comes too close is left to the scaling and beta (section 3.5). When the robot is
  /// already inside human_clearance, plans fall back first to the padding that keeps the human as far as
  /// he is now (so that the new path does not approach him), then to this one.
  double horizon_clearance = 0.21;
  double give_up_timeout = 5.0;     ///< [s] continuous replanning failure before giving up
  double beta_replan_period = 0.5;  ///< [s] at most one beta replan per period
  bool beta_enabled = true;         ///< false: alpha <= alpha_min does not replan (the robot waits)
  /// Throws std::invalid_argument whose message starts with the bad field's name as the nodelet's parameter
  /// (planning_time for planner.time_limit, horizon and horizon_step for dynamic.*).
  void validate() const;
};

class MotionSupervisor {
 public:
  MotionSupervisor(const rossini_core::KinematicChain& chain, const Eigen::Isometry3d& base,
                   const std::vector<rossini_core::GeometrySpec>& static_geometry, MotionSupervisorOptions options);

  /// The current human capsules in `world` (already padded by the perception layer); the planner pads
  /// them by human_clearance more.
  void setHumanCapsules(const std::vector<rossini_core::Capsule>& capsules);

  /// Areas that the planner and the horizon checks keep every link out of (ExecuteTask avoid_areas: the work
  /// areas the human occupies); an empty list clears them. Boxes that the configuration `q` already enters
  /// are left out, so that the robot can leave them; their names are returned.
  std::vector<std::string> setKeepOutAreas(const std::vector<KeepOutBox>& boxes, const Eigen::VectorXd& q);
  /// Names of the keep-out areas that the configuration `q` enters.
  std::vector<std::string> keepOutViolations(const Eigen::VectorXd& q) const {
    return horizon_checker_->keepOutViolations(q);
  }

  /// Why `goal` can never be reached whatever the human does (outside the joint limits, wrong size, in
  /// collision with the cell), or "".
  std::string checkGoal(const Eigen::VectorXd& goal) const;
  /// Plans from q to goal; "" on success (then trajectory() starts at q), else the reason.
  std::string plan(const Eigen::VectorXd& q, const Eigen::VectorXd& goal);
  const JointTrajectory& trajectory() const { return dynamic_->trajectory(); }
  /// A path from outside (FollowJointTrajectory): the path through `waypoints` (the first is where the robot
  /// stands), its corners blended by at most dynamic.blend_deviation (tighter where a blended corner would
  /// collide), checked every 0.01 along its arc length against the cell and the keep-out areas but not against
  /// the human (the scaling and the protective stop keep it safe from him, and he may move away), then
  /// time-parametrized to last at least `duration` [s] (DynamicPlanner::startAlong). "" on success (then
  /// trajectory() follows it and tick() must not be called: its replans would leave the given path), else
  /// the reason, naming the first colliding waypoint segment.
  std::string followPath(const std::vector<Eigen::VectorXd>& waypoints, double duration);

  struct Tick {
    bool replanned = false;
    bool failing = false;  ///< the horizon is infeasible and replanning failed: hold the robot
    bool gave_up = false;  ///< failing for longer than give_up_timeout
    bool horizon = false;  ///< the replan (or its failure) was for a colliding horizon (Alg. 4), not for beta
    std::string reason;
  };
  /// Alg. 4 lines 6-16 at controller time `s`; `beta` is the controller's latest request. `held_at`: the
  /// measured configuration when the controller holds the robot (alpha = 0), else null; a beta replan then
  /// starts there, from rest (DynamicPlanner::update), and, near the human (retreatFrom; only when
  /// horizon_clearance is smaller than human_clearance), first retreats from him: a path that merely keeps
  /// its distance would start toward him, which the scaling forbids there.
  Tick tick(double now, double s, bool beta, const Eigen::VectorXd* held_at = nullptr);
  int replans() const { return dynamic_->replans(); }
  const MotionSupervisorOptions& options() const { return options_; }
  /// Turns the beta replans (Alg. 5) on or off and sets their least period [s] at run time, from the next tick().
  /// Throws std::invalid_argument for a period < 0 s and keeps the old values.
  void setBetaReplanning(bool enabled, double period);

 private:
  /// Pads the keep-distance checker's humans so that `q` just clears them (see horizon_clearance).
  void keepDistanceFrom(const Eigen::VectorXd& q);
  /// From a configuration closer to the human than human_clearance + 2 cm: steps of 0.02 rad up the gradient
  /// of the distance to him until that is cleared (at most 25 steps, each valid against the cell, each farther
  /// from him than the last); empty if q is not that close or no step gains distance.
  std::vector<Eigen::VectorXd> retreatFrom(const Eigen::VectorXd& q);
  MotionSupervisorOptions options_;
  std::unique_ptr<CollisionChecker> checker_;          ///< human padded by human_clearance: planning
  std::unique_ptr<CollisionChecker> horizon_checker_;  ///< human padded by horizon_clearance: feasibility
  std::unique_ptr<CollisionChecker> static_checker_;   ///< cell geometry only, for checkGoal
  std::unique_ptr<JointSpacePlanner> planner_;
  std::unique_ptr<JointSpacePlanner> fallback_planner_;      ///< on horizon_checker_; null if the paddings are equal
  std::unique_ptr<CollisionChecker> keep_distance_checker_;  ///< human padded to the current distance (see tick)
  std::unique_ptr<JointSpacePlanner> keep_distance_planner_;
  std::vector<rossini_core::Capsule> humans_;  ///< as given to setHumanCapsules
  std::unique_ptr<DynamicPlanner> dynamic_;
  std::optional<double> failing_since_;
  double last_beta_replan_ = -1e300;
};

}  // namespace rossini_execution
