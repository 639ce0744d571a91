#include "rossini_execution/dynamic_planner.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

namespace rossini_execution {

DynamicPlanner::DynamicPlanner(const CollisionChecker& checker, const JointSpacePlanner& planner,
                               DynamicPlannerOptions options, std::vector<const JointSpacePlanner*> fallbacks)
    : checker_(checker), planner_(planner), options_(std::move(options)), fallbacks_(std::move(fallbacks)) {
  if (options_.horizon < 1 || !(options_.horizon_step > 0.0))
    throw std::invalid_argument("DynamicPlanner: horizon must be >= 1 and its step > 0");
}

PlanResult DynamicPlanner::plan(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const {
  PlanResult r = planner_.plan(from, to);
  std::string reasons = r.reason;
  for (const JointSpacePlanner* fallback : fallbacks_) {
    if (r.success) break;
    r = fallback->plan(from, to);
    reasons += "; with a narrower human padding: " + r.reason;
  }
  if (!r.success) r.reason = reasons;
  return r;
}

std::string DynamicPlanner::start(const Eigen::VectorXd& q_i, const Eigen::VectorXd& q_f) {
  goal_ = q_f;
  trajectory_ = JointTrajectory();
  replans_ = 0;
  const PlanResult r = plan(q_i, q_f);
  if (!r.success) return r.reason;
  const auto path = blend(r.waypoints);
  if (!path) return "the planned path collides once its corners are blended";
  trajectory_.mergeAt(0.0, std::make_shared<const TimedPath>(
                               TimedPath::compute(*path, options_.qd_max, options_.qdd_max, options_.grid_step)));
  return {};
}

void DynamicPlanner::startAlong(const rossini_core::BlendedPath& path, double duration) {
  goal_ = path.position(path.length());
  trajectory_ = JointTrajectory();
  replans_ = 0;
  auto law = std::make_shared<const TimedPath>(
      TimedPath::compute(path, options_.qd_max, options_.qdd_max, options_.grid_step));
  if (std::isfinite(duration) && duration > law->duration()) {
    // Stretching a time law by 1/k divides its velocities by k and its accelerations by k^2: the time-optimal law
    // under those limits is the stretched one.
    const double k = law->duration() / duration;
    law = std::make_shared<const TimedPath>(
        TimedPath::compute(path, options_.qd_max * k, options_.qdd_max * k * k, options_.grid_step));
  }
  trajectory_.mergeAt(0.0, law);
}

JointTrajectory::State JointTrajectory::stateOf(const std::vector<Piece>& pieces, double t, int order) {
  if (pieces.empty()) throw std::logic_error("JointTrajectory: empty (the planner has not succeeded)");
  auto it = pieces.rbegin();
  while (std::next(it) != pieces.rend() && t < it->t0) ++it;
  const Piece& p = *it;
  const double local = std::clamp(t - p.t0, 0.0, p.law->duration());
  const bool ended = t >= p.law->duration() + p.t0;
  State s;
  s.q = p.law->position(local);
  if (order >= 1) s.v = ended ? Eigen::VectorXd::Zero(s.q.size()) : p.law->velocity(local);
  if (order >= 2) s.a = ended ? Eigen::VectorXd::Zero(s.q.size()) : p.law->acceleration(local);
  const double tau = t - p.t0;
  if (p.prior && p.blend > 0.0 && tau >= 0.0 && tau < p.blend) {
    // Quintic blend from the prior trajectory (see the header): sigma and its time derivatives.
    const double x = tau / p.blend;
    const double sigma = x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
    const double dsigma = 30.0 * x * x * (1.0 - x) * (1.0 - x) / p.blend;
    const double ddsigma = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (p.blend * p.blend);
    const State o = stateOf(*p.prior, t, order);
    const Eigen::VectorXd dq = s.q - o.q;
    if (order >= 2) s.a = (1.0 - sigma) * o.a + sigma * s.a + 2.0 * dsigma * (s.v - o.v) + ddsigma * dq;
    if (order >= 1) s.v = (1.0 - sigma) * o.v + sigma * s.v + dsigma * dq;
    s.q = o.q + sigma * dq;
  }
  return s;
}

Eigen::VectorXd JointTrajectory::position(double t) const { return stateOf(pieces_, t, 0).q; }
Eigen::VectorXd JointTrajectory::velocity(double t) const { return stateOf(pieces_, t, 1).v; }
Eigen::VectorXd JointTrajectory::acceleration(double t) const { return stateOf(pieces_, t, 2).a; }

void JointTrajectory::mergeAt(double t, std::shared_ptr<const TimedPath> law, double blend) {
  auto prior = pieces_.empty() || !(blend > 0.0) ? nullptr : std::make_shared<const std::vector<Piece>>(pieces_);
  while (!pieces_.empty() && pieces_.back().t0 > t) pieces_.pop_back();
  pieces_.push_back({t, std::move(law), std::move(prior), blend});
}

std::optional<rossini_core::BlendedPath> DynamicPlanner::blend(const std::vector<Eigen::VectorXd>& waypoints) const {
  for (double deviation = options_.blend_deviation; deviation > options_.blend_deviation / 100; deviation /= 4) {
    rossini_core::BlendedPath path(waypoints, deviation);
    bool free = true;
    for (double s = 0.0; s <= path.length() && free; s += 0.01) free = checker_.isValid(path.position(s));
    if (free) return path;
  }
  return std::nullopt;
}

std::string DynamicPlanner::replan(double t_now, double t_rp, bool at_rest,
                                   const std::vector<Eigen::VectorXd>& lead_in) {
  // Alg. 5 with the merge described in the header.
  const bool from_lead_in = at_rest && !lead_in.empty() && t_rp <= t_now;
  const Eigen::VectorXd q_now = from_lead_in ? lead_in.front() : position(t_now);
  const Eigen::VectorXd v_now = at_rest ? Eigen::VectorXd::Zero(q_now.size()) : velocity(t_now);
  const double speed = v_now.norm();
  std::vector<Eigen::VectorXd> waypoints{q_now};
  double t_prefix = t_now + 0.05;
  if (speed > 1e-9 && t_prefix < t_rp) {
    // first segment along the current velocity, so that the path tangent at q_now is the old one
    waypoints.push_back(q_now + v_now / speed * (position(t_prefix) - q_now).norm());
    t_prefix += 0.05;
  }
  for (double t = t_prefix; t < t_rp; t += 0.05) waypoints.push_back(position(t));  // the old, free prefix
  if (!from_lead_in) {
    const Eigen::VectorXd q_rp = position(t_rp);
    if ((q_rp - waypoints.back()).norm() > 1e-9) waypoints.push_back(q_rp);
  }
  for (const auto& q : lead_in)
    if (from_lead_in && (q - waypoints.back()).norm() > 1e-9) waypoints.push_back(q);
  const PlanResult r = plan(waypoints.back(), goal_);
  if (!r.success) return r.reason;
  waypoints.insert(waypoints.end(), r.waypoints.begin() + 1, r.waypoints.end());
  if (waypoints.size() < 2) waypoints.push_back(goal_);
  const auto path = blend(waypoints);
  if (!path) return "the replanned path collides once its corners are blended";
  // The prefix starts along the old direction (it is the old path), so s_dot = |q_dot| keeps the velocity.
  auto law = std::make_shared<const TimedPath>(
      TimedPath::compute(*path, options_.qd_max, options_.qdd_max, options_.grid_step, speed));
  last_speed_lowered_ = law->initialSpeedLowered();
  // At rest the new law starts from rest where the robot stands: nothing to blend. (A blend would start with
  // the old path's direction, which the scaling may forbid, e.g. toward the human: s would never advance.)
  trajectory_.mergeAt(t_now, law, at_rest ? 0.0 : options_.merge_blend);
  ++replans_;
  return {};
}

DynamicPlanner::Update DynamicPlanner::update(double t, bool beta, bool at_rest,
                                              const std::vector<Eigen::VectorXd>& lead_in) {
  Update u;
  if (trajectory_.empty()) {
    u.failed = true;
    u.reason = "no trajectory: start() has not succeeded";
    return u;
  }
  const double end = endTime();
  if (t >= end) {
    u.goal_reached = true;
    return u;
  }
  // Alg. 4 lines 6-12: the first infeasible configuration of the horizon triggers a replan from the
  // configuration before it.
  double last_feasible = t;
  for (int i = 1; i <= options_.horizon; ++i) {
    const double ti = std::min(end, t + i * options_.horizon_step);
    if (!checker_.isValid(position(ti))) {
      u.horizon_infeasible = true;
      const std::string why = replan(t, last_feasible, at_rest);
      u.replanned = why.empty();
      u.failed = !why.empty();
      u.velocity_continuous = !u.replanned || !last_speed_lowered_;
      u.reason = why.empty() ? "horizon configuration " + std::to_string(i) + " collides" : why;
      return u;
    }
    last_feasible = ti;
    if (ti >= end) break;
  }
  // Alg. 4 lines 13-15: beta requests a more efficient trajectory from the current configuration.
  if (beta) {
    const std::string why = replan(t, t, at_rest, lead_in);
    u.replanned = why.empty();
    u.failed = !why.empty();
    u.velocity_continuous = !u.replanned || !last_speed_lowered_;
    u.reason = why.empty() ? "beta: replanned from the current configuration" : why;
  }
  return u;
}

}  // namespace rossini_execution
