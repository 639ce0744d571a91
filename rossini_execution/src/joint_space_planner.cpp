#include "rossini_execution/joint_space_planner.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

namespace rossini_execution {

namespace ob = ompl::base;
namespace og = ompl::geometric;

void seedPlanner(unsigned seed) { ompl::RNG::setSeed(seed); }

JointSpacePlanner::JointSpacePlanner(const CollisionChecker& checker, PlannerOptions options)
    : checker_(checker), options_(options) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

bool JointSpacePlanner::segmentValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  const auto& chain = checker_.chain();
  double extent = 0.0;
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    const double lo = std::max(chain.lowerLimits()(j), -2 * M_PI), hi = std::min(chain.upperLimits()(j), 2 * M_PI);
    extent += (hi - lo) * (hi - lo);
  }
  const double step = options_.check_resolution * std::sqrt(extent);
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int k = 0; k <= n; ++k)
    if (!checker_.isValid(a + (b - a) * (double(k) / n))) return false;
  return true;
}

PlanResult JointSpacePlanner::plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal) const {
  PlanResult result;
  const auto& chain = checker_.chain();
  const auto n = static_cast<unsigned>(chain.dof());
  std::string why;
  if (start.size() != static_cast<Eigen::Index>(n) || goal.size() != static_cast<Eigen::Index>(n)) {
    result.reason = "start or goal has the wrong number of joints";
    return result;
  }
  if (!checker_.isValid(start, &why)) {
    result.reason = "the start configuration is invalid: " + why;
    return result;
  }
  if (!checker_.isValid(goal, &why)) {
    result.reason = "the goal configuration is invalid: " + why;
    return result;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned j = 0; j < n; ++j) {
    bounds.setLow(j, std::max(chain.lowerLimits()(j), -2 * M_PI));
    bounds.setHigh(j, std::min(chain.upperLimits()(j), 2 * M_PI));
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([this, n](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd q(n);
    for (unsigned j = 0; j < n; ++j) q(j) = v->values[j];
    return checker_.isValid(q);
  });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(options_.check_resolution);
  ob::ScopedState<> s(space), g(space);
  for (unsigned j = 0; j < n; ++j) {
    s[j] = start(j);
    g[j] = goal(j);
  }
  ss.setStartAndGoalStates(s, g);
  ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  const ob::PlannerStatus status = ss.solve(options_.time_limit);
  result.planning_time = ss.getLastPlanComputationTime();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.reason =
        "no collision-free path found within " + std::to_string(options_.time_limit) + " s (" + status.asString() + ")";
    return result;
  }
  if (options_.simplify) ss.simplifySolution(std::max(0.05, options_.time_limit / 4));
  const og::PathGeometric& path = ss.getSolutionPath();
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const auto* v = path.getState(k)->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd q(n);
    for (unsigned j = 0; j < n; ++j) q(j) = v->values[j];
    result.waypoints.push_back(q);
  }
  result.success = true;
  return result;
}

}  // namespace rossini_execution
