/// @file joint_space_planner.h
/// Collision-free joint-space paths with OMPL's RRT-Connect (the planner of section 3.5) and path
/// simplification; validity from a CollisionChecker (link capsules vs cell geometry and human capsules).
#pragma once

#include "rossini_execution/collision_checker.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rossini_execution {

struct PlannerOptions {
  double time_limit = 1.0;          ///< [s] planning time limit
  double check_resolution = 0.005;  ///< motion checking step as a fraction of the state space extent
  bool simplify = true;             ///< shortcut and smooth the path
};

struct PlanResult {
  bool success = false;
  std::string reason;                      ///< why planning failed (start/goal invalid, no path in time)
  std::vector<Eigen::VectorXd> waypoints;  ///< start ... goal
  double planning_time = 0.0;              ///< [s]
};

class JointSpacePlanner {
 public:
  JointSpacePlanner(const CollisionChecker& checker, PlannerOptions options = {});
  /// Plans from start to goal. Never throws for bad configurations: the result says what is wrong.
  PlanResult plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal) const;
  /// True when every configuration along the straight segment (at the checking resolution) is valid.
  bool segmentValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

 private:
  const CollisionChecker& checker_;
  PlannerOptions options_;
};

/// Seeds OMPL's random number generators (call once before planning, for reproducible tests).
void seedPlanner(unsigned seed);

}  // namespace rossini_execution
