#include "rossini_execution/motion_supervisor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rossini_execution {

void MotionSupervisorOptions::validate() const {
  if (!(planner.time_limit > 0.0)) throw std::invalid_argument("planning_time must be > 0 s");
  if (dynamic.horizon < 1) throw std::invalid_argument("horizon must be >= 1");
  if (!(dynamic.horizon_step > 0.0)) throw std::invalid_argument("horizon_step must be > 0 s");
  if (!(clearance >= 0.0)) throw std::invalid_argument("clearance must be >= 0 m");
  if (!(give_up_timeout > 0.0)) throw std::invalid_argument("give_up_timeout must be > 0 s");
  if (!(human_clearance >= 0.0)) throw std::invalid_argument("human_clearance must be >= 0 m");
  if (!(beta_replan_period >= 0.0)) throw std::invalid_argument("beta_replan_period must be >= 0 s");
  if (!(horizon_clearance >= 0.0 && horizon_clearance <= human_clearance))
    throw std::invalid_argument("horizon_clearance must be in [0, human_clearance] m");
}

void MotionSupervisor::setBetaReplanning(bool enabled, double period) {
  if (!(period >= 0.0)) throw std::invalid_argument("beta_replan_period must be >= 0 s, not " + std::to_string(period));
  options_.beta_enabled = enabled;
  options_.beta_replan_period = period;
}

MotionSupervisor::MotionSupervisor(const rossini_core::KinematicChain& chain, const Eigen::Isometry3d& base,
                                   const std::vector<rossini_core::GeometrySpec>& static_geometry,
                                   MotionSupervisorOptions options)
    : options_(std::move(options)) {
  try {
    options_.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("MotionSupervisor: ") + e.what());
  }
  checker_ = std::make_unique<CollisionChecker>(chain, base, static_geometry, options_.clearance);
  horizon_checker_ = std::make_unique<CollisionChecker>(chain, base, static_geometry, options_.clearance);
  static_checker_ = std::make_unique<CollisionChecker>(chain, base, static_geometry, options_.clearance);
  planner_ = std::make_unique<JointSpacePlanner>(*checker_, options_.planner);
  std::vector<const JointSpacePlanner*> fallbacks;
  if (options_.horizon_clearance < options_.human_clearance) {
    keep_distance_checker_ = std::make_unique<CollisionChecker>(chain, base, static_geometry, options_.clearance);
    keep_distance_planner_ = std::make_unique<JointSpacePlanner>(*keep_distance_checker_, options_.planner);
    fallback_planner_ = std::make_unique<JointSpacePlanner>(*horizon_checker_, options_.planner);
    fallbacks = {keep_distance_planner_.get(), fallback_planner_.get()};
  }
  dynamic_ = std::make_unique<DynamicPlanner>(*horizon_checker_, *planner_, options_.dynamic, fallbacks);
}

namespace {
std::vector<rossini_core::Capsule> padded(const std::vector<rossini_core::Capsule>& capsules, double by) {
  std::vector<rossini_core::Capsule> out = capsules;
  for (auto& c : out) c.radius += by;
  return out;
}
}  // namespace

void MotionSupervisor::setHumanCapsules(const std::vector<rossini_core::Capsule>& capsules) {
  humans_ = capsules;
  checker_->setHumanCapsules(padded(capsules, options_.human_clearance));
  horizon_checker_->setHumanCapsules(padded(capsules, options_.horizon_clearance));
  if (keep_distance_checker_) keep_distance_checker_->setHumanCapsules(padded(capsules, options_.horizon_clearance));
}

void MotionSupervisor::keepDistanceFrom(const Eigen::VectorXd& q) {
  if (!keep_distance_checker_) return;
  // The padding that q just clears (2 mm to spare), within [horizon_clearance, human_clearance]: a path
  // planned with it keeps the human at least as far as he is from q.
  keep_distance_checker_->setHumanCapsules(humans_);
  const double distance = keep_distance_checker_->humanDistance(q);
  const double pad = std::clamp(distance - 0.002, options_.horizon_clearance, options_.human_clearance);
  keep_distance_checker_->setHumanCapsules(padded(humans_, pad));
}

std::vector<std::string> MotionSupervisor::setKeepOutAreas(const std::vector<KeepOutBox>& boxes,
                                                           const Eigen::VectorXd& q) {
  const std::vector<std::string> inside = [&] {
    horizon_checker_->setKeepOut(boxes);
    return horizon_checker_->keepOutViolations(q);
  }();
  std::vector<KeepOutBox> kept;
  for (const auto& b : boxes)
    if (std::find(inside.begin(), inside.end(), b.name) == inside.end()) kept.push_back(b);
  checker_->setKeepOut(kept);
  horizon_checker_->setKeepOut(kept);
  if (keep_distance_checker_) keep_distance_checker_->setKeepOut(kept);
  return inside;
}

std::string MotionSupervisor::checkGoal(const Eigen::VectorXd& goal) const {
  const auto& chain = static_checker_->chain();
  if (goal.size() != static_cast<Eigen::Index>(chain.dof()))
    return "the goal has " + std::to_string(goal.size()) + " values, the robot has " + std::to_string(chain.dof()) +
           " joints";
  if (!goal.allFinite()) return "the goal is not finite";
  if (!chain.withinLimits(goal)) return "the goal is outside the joint limits";
  std::string why;
  if (!static_checker_->isValid(goal, &why)) return "the goal is in collision with the cell: " + why;
  return {};
}

std::string MotionSupervisor::plan(const Eigen::VectorXd& q, const Eigen::VectorXd& goal) {
  failing_since_.reset();
  last_beta_replan_ = -1e300;
  keepDistanceFrom(q);
  return dynamic_->start(q, goal);
}

std::string MotionSupervisor::followPath(const std::vector<Eigen::VectorXd>& waypoints, double duration) {
  failing_since_.reset();
  // Each segment first, for a reason that names it; then the blended path, whose arcs cut the corners.
  constexpr double kStep = 0.01;  // [rad | m] of joint-space arc length, as DynamicPlanner::blend checks
  std::string why;
  const auto free = [&](const Eigen::VectorXd& q) {
    if (!static_checker_->isValid(q, &why)) return false;
    const auto areas = horizon_checker_->keepOutViolations(q);
    if (!areas.empty()) why = "it enters keep-out area " + areas.front();
    return areas.empty();
  };
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const Eigen::VectorXd d = waypoints[i + 1] - waypoints[i];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / kStep)));
    for (int k = 0; k <= n; ++k)
      if (!free(waypoints[i] + d * (static_cast<double>(k) / n)))
        return "the path from point " + std::to_string(i) + " to " + std::to_string(i + 1) + " collides: " + why;
  }
  std::vector<Eigen::VectorXd> distinct{waypoints.front()};
  for (const auto& q : waypoints)
    if ((q - distinct.back()).norm() > 1e-9) distinct.push_back(q);
  if (distinct.size() < 2) return "the path has no length";
  for (double deviation = options_.dynamic.blend_deviation; deviation > options_.dynamic.blend_deviation / 100;
       deviation /= 4) {
    const rossini_core::BlendedPath path(distinct, deviation);
    bool ok = true;
    for (double s = 0.0; s <= path.length() && ok; s += kStep) ok = free(path.position(s));
    if (!ok) continue;
    dynamic_->startAlong(path, duration);
    return {};
  }
  return "the path collides once its corners are blended: " + why;
}

std::vector<Eigen::VectorXd> MotionSupervisor::retreatFrom(const Eigen::VectorXd& q) {
  std::vector<Eigen::VectorXd> steps;
  if (!keep_distance_checker_ || humans_.empty()) return steps;
  keep_distance_checker_->setHumanCapsules(humans_);
  const CollisionChecker& c = *keep_distance_checker_;
  constexpr double kStep = 0.02, kH = 1e-4;  // [rad]
  Eigen::VectorXd x = q;
  double d = c.humanDistance(x);
  // 2 cm beyond human_clearance: clear of where the ISO rows allow no speed toward him (C + Z_d + Z_r plus the
  // controller's speed_limit_margin), so that the plan from there may pass him at that distance.
  for (int i = 0; i < 25 && d < options_.human_clearance + 0.02; ++i) {
    Eigen::VectorXd grad(x.size());
    for (Eigen::Index j = 0; j < x.size(); ++j) {
      Eigen::VectorXd lo = x, hi = x;
      lo[j] -= kH;
      hi[j] += kH;
      grad[j] = (c.humanDistance(hi) - c.humanDistance(lo)) / (2.0 * kH);
    }
    if (!(grad.norm() > 1e-9)) break;
    const Eigen::VectorXd next = x + kStep * grad.normalized();
    const double d_next = c.humanDistance(next);
    if (!(d_next > d) || !static_checker_->isValid(next)) break;
    x = next;
    d = d_next;
    steps.push_back(x);
  }
  return steps;
}

MotionSupervisor::Tick MotionSupervisor::tick(double now, double s, bool beta, const Eigen::VectorXd* held_at) {
  Tick t;
  const bool beta_allowed = options_.beta_enabled && beta && now - last_beta_replan_ >= options_.beta_replan_period;
  const bool at_rest =
      held_at && held_at->size() == static_cast<Eigen::Index>(static_checker_->chain().dof()) && held_at->allFinite();
  std::vector<Eigen::VectorXd> lead_in;
  if (dynamic_->hasTrajectory()) {
    if (beta_allowed && at_rest) {
      lead_in = retreatFrom(*held_at);
      lead_in.insert(lead_in.begin(), *held_at);
    }
    keepDistanceFrom(lead_in.empty() ? dynamic_->position(s) : lead_in.back());
  }
  const DynamicPlanner::Update u = dynamic_->update(s, beta_allowed, at_rest, lead_in);
  t.replanned = u.replanned;
  t.horizon = u.horizon_infeasible;
  t.reason = u.reason;
  if (u.replanned && beta_allowed && !u.horizon_infeasible) last_beta_replan_ = now;
  if (u.failed && !u.horizon_infeasible) last_beta_replan_ = now;  // a failed beta replan: the old path is still free
  if (u.failed && u.horizon_infeasible) {
    if (!failing_since_) failing_since_ = now;
    t.failing = true;
    t.gave_up = now - *failing_since_ >= options_.give_up_timeout;
  } else {
    failing_since_.reset();
  }
  return t;
}

}  // namespace rossini_execution
