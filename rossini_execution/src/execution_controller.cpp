#include "rossini_execution/execution_controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rossini_execution {

namespace {

bool finite(const Eigen::VectorXd& v) { return v.allFinite(); }

ExecutionControllerOptions validated(ExecutionControllerOptions o, std::size_t dof) {
  try {
    o.validate(dof);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("ExecutionController: ") + e.what());
  }
  return o;
}

/// The robot's stopping performance from the controller's limits: each joint brakes at its smaller
/// acceleration limit; the reaction time is T_r of the SSM parameters, at least one control period.
StoppingPerformance stoppingPerformance(const ExecutionControllerOptions& o) {
  StoppingPerformance p;
  p.deceleration = (-o.limits.qdd_min).cwiseMin(o.limits.qdd_max);
  p.reaction_time = std::max(o.ssm.reaction_time, o.limits.T_r);
  return p;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

void ExecutionControllerOptions::validate(std::size_t dof) const {
  const auto n = static_cast<Eigen::Index>(dof);
  const ScalingLimits& l = limits;
  if (l.qd_min.size() != n || l.qd_max.size() != n || l.qdd_min.size() != n || l.qdd_max.size() != n)
    throw std::invalid_argument("joint limits must have " + std::to_string(n) + " entries (one per chain joint)");
  if (!(l.alpha_min >= 0.0 && l.alpha_min < 1.0)) throw std::invalid_argument("alpha_min must be in [0, 1)");
  if (!(input_timeout > 0.0)) throw std::invalid_argument("input_timeout must be > 0 s");
  if (!(tracking_gain >= 0.0)) throw std::invalid_argument("tracking_gain must be >= 0 1/s");
  if (!(l.T_r > 0.0)) throw std::invalid_argument("T_r (the control period, 1 / rate) must be > 0 s");
  // One cycle of the position feedback takes the error e to (1 - K T_r) e: beyond K T_r = 1 every cycle overshoots
  // (at 2 a position-controlled robot oscillates about its goal for ever).
  if (tracking_gain * l.T_r > 1.0)
    throw std::invalid_argument("tracking_gain x T_r must be <= 1 (got " + std::to_string(tracking_gain) + " 1/s x " +
                                std::to_string(l.T_r) +
                                " s): the position feedback would overshoot q(s) every control cycle");
  if (!(goal_tolerance > 0.0)) throw std::invalid_argument("goal_tolerance must be > 0");
  if (!(speed_limit_margin >= 0.0 && speed_limit_margin < 0.1))
    throw std::invalid_argument("speed_limit_margin must be in [0, 0.1) m");
  if (!(separation_distance_margin >= 0.0 && separation_distance_margin < 0.5))
    throw std::invalid_argument("separation_distance_margin must be in [0, 0.5) m");
  if (!(separation_direction_cone >= 0.0 && separation_direction_cone <= M_PI))
    throw std::invalid_argument("separation_direction_cone must be in [0, pi] rad");
  if (!(separation_frame_period > 0.0 && separation_frame_period <= 1.0))
    throw std::invalid_argument("separation_frame_period must be in (0, 1] s");
  try {
    human_bound.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("human_max_speed, human_max_acceleration: ") + e.what());
  }
  ssm.validate();
}

HumanShells toRootFrame(const HumanShells& world, const Eigen::Isometry3d& root_in_world) {
  HumanShells out = world;
  const Eigen::Isometry3d inv = root_in_world.inverse();
  for (std::size_t i = 0; i < out.capsules.size(); ++i) {
    out.capsules[i].a = inv * world.capsules[i].a;
    out.capsules[i].b = inv * world.capsules[i].b;
    if (i < out.velocities.size()) out.velocities[i] = inv.linear() * world.velocities[i];
  }
  return out;
}

void ExecutionController::setAlphaMin(double alpha_min) {
  if (!(alpha_min >= 0.0 && alpha_min < 1.0))
    throw std::invalid_argument("alpha_min must be in [0, 1), not " + std::to_string(alpha_min));
  options_.limits.alpha_min = alpha_min;
  scaler_ = TrajectoryScaler(options_.limits);
}

ExecutionController::ExecutionController(rossini_core::KinematicChain chain, const Eigen::Isometry3d& base,
                                         ExecutionControllerOptions options)
    : chain_(std::move(chain)),
      base_(base),
      base_inverse_(base.inverse()),
      options_(validated(std::move(options), chain_.dof())),
      scaler_(options_.limits),
      envelope_(stoppingPerformance(options_), options_.human_bound, options_.ssm, chain_.dof()) {}

void ExecutionController::follow(const JointTrajectory& trajectory) {
  trajectory_ = trajectory;
  s_ = 0.0;
  last_beta_ = false;
}

void ExecutionController::replace(const JointTrajectory& trajectory) { trajectory_ = trajectory; }

void ExecutionController::clear() {
  trajectory_ = JointTrajectory();
  s_ = 0.0;
  last_beta_ = false;
}

std::string ExecutionController::checkInputs(const ControlInputs& in, double* delta_s, HoldCause* cause) const {
  *delta_s = 1.0;
  *cause = HoldCause::Separation;
  if (options_.use_separation) {
    if (!in.separation) return "no RS4 separation received";
    const SeparationInput& sep = *in.separation;
    const double age = in.time - sep.stamp;
    if (age > options_.input_timeout)
      return "RS4 separation is stale (" + fmt(age) + " s old, timeout " + fmt(options_.input_timeout) + " s)";
    if (!sep.valid) return "RS4 separation is invalid: " + sep.reason;
    if (sep.stop) {
      *cause = HoldCause::Rs4Stop;
      return "RS4 stop: " + sep.reason;
    }
    if (!std::isfinite(sep.delta_s)) return "RS4 delta_s is not finite";
    if (options_.use_separation_rows)
      for (const auto& l : sep.links)
        if (std::none_of(chain_.linkCapsules().begin(), chain_.linkCapsules().end(),
                         [&](const auto& c) { return c.link == l.link; }))
          return "RS4 separation names link '" + l.link +
                 "', which the robot's chain does not have (RS4 configured "
                 "for another robot?)";
    *delta_s = std::clamp(sep.delta_s, 0.0, 1.0);
  }
  *cause = HoldCause::Shells;
  if (options_.use_shells) {
    if (!in.shells) return "no human shells received";
    const HumanShells& sh = *in.shells;
    const double age = in.time - sh.stamp;
    if (age > options_.input_timeout)
      return "human shells are stale (" + fmt(age) + " s old, timeout " + fmt(options_.input_timeout) + " s)";
    if (!sh.valid) return "human shells are invalid: " + sh.reason;
    if (sh.velocities.size() != sh.capsules.size()) return "human shells: one velocity per capsule is required";
    for (std::size_t i = 0; i < sh.capsules.size(); ++i) {
      const auto& c = sh.capsules[i];
      if (!c.a.allFinite() || !c.b.allFinite() || !std::isfinite(c.radius) || c.radius < 0.0 ||
          !sh.velocities[i].allFinite())
        return "human shells: capsule " + std::to_string(i) + " is not finite or has a negative radius";
    }
  }
  *cause = HoldCause::None;
  return {};
}

Eigen::VectorXd ExecutionController::nextVelocity(const Eigen::VectorXd& q_dot, const Eigen::VectorXd& command) const {
  const ScalingLimits& l = options_.limits;
  return command.cwiseMax(q_dot + l.T_r * l.qdd_min).cwiseMin(q_dot + l.T_r * l.qdd_max);
}

void ExecutionController::protectiveStop(const ControlInputs& in, const HumanShells& root, ScalingInput si,
                                         ControlOutput* out) const {
  const double age = std::max(0.0, in.time - in.shells->stamp);
  auto envelope = [&](const ScalingResult& r, double min_duration = 0.0,
                      double step = BrakingEnvelope::kDefaultJointStep) {
    return envelope_.check(chain_, in.q, nextVelocity(in.q_dot, r.q_dot_cmd), root.capsules, root.velocities, age,
                           min_duration, step);
  };
  auto where = [&](const EnvelopeCheck& e) {
    const auto& caps = chain_.linkCapsules();
    return "clearance " + fmt(e.clearance) + " m at " + (e.link < caps.size() ? caps[e.link].link : "?") + ", " +
           fmt(e.time) + " s into the stop";
  };
  out->envelope = envelope(out->scaling);
  if (!out->envelope.stop) return;
  out->protective_stop = true;
  out->protective_detail = "braking envelope reaches the human: " + where(out->envelope);
  const ScalingResult moving = out->scaling;
  const double moving_delta_s = si.delta_s;
  si.delta_s = 0.0;
  const ScalingResult held = scaler_.solve(si);
  out->scaling = held;
  if (!options_.retreat_in_protective_stop) return;
  // Retreat: a motion is taken only if its braking envelope comes no closer to the human than holding does
  // over the same time (he moves on while the robot would stand). First, no point may move toward him.
  // Both are sampled 10 times finer than the stop condition: the sweep between samples costs a turning link
  // clearance the robot at rest does not lose (braking_envelope.h), and a coarse step refuses every retreat
  // that swings a link.
  constexpr double kRetreatJointStep = 0.1 * BrakingEnvelope::kDefaultJointStep;
  auto refusal = [&](const ScalingResult& r) -> std::string {
    if (r.alpha <= 0.0) return "alpha 0 (" + r.binding + ")";
    const EnvelopeCheck e = envelope(r, 0.0, kRetreatJointStep);
    const EnvelopeCheck h = envelope(held, e.duration, kRetreatJointStep);
    if (e.clearance >= h.clearance) return {};
    return where(e) + " < holding's " + fmt(h.clearance) + " m";
  };
  si.delta_s = moving_delta_s;
  for (auto& p : si.points) p.v_max = 0.0;
  const ScalingResult away = scaler_.solve(si);
  const std::string away_refused = refusal(away);
  if (away_refused.empty()) {
    out->scaling = away;
    for (auto& p : out->points) p.v_max = 0.0;
    out->protective_detail += "; retreats with no point toward the human";
    return;
  }
  // Otherwise the rows of (3.16) as they are (v_max = 0 inside each point's protective distance): a path
  // that takes the near link away may have to swing a far one toward him (section 3.5's hinder run: the
  // shoulder, 0.44 m away, turns toward the operator while the wrist, 0.16 m from his hands, leaves).
  const std::string rows_refused = refusal(moving);
  if (rows_refused.empty()) {
    out->scaling = moving;
    out->protective_detail += "; retreats on the rows of (3.16)";
    return;
  }
  out->protective_detail +=
      "; holds (no point toward the human: " + away_refused + "; rows of (3.16): " + rows_refused + ")";
}

namespace {

/// The unit vector within `cone` [rad] of n along which v is largest (n, v in the same frame; n unit).
rossini_core::Vec3 worstDirection(const rossini_core::Vec3& n, const rossini_core::Vec3& v, double cone) {
  const double speed = v.norm();
  if (speed < 1e-12) return n;
  const rossini_core::Vec3 u = v / speed;
  const double angle = std::acos(std::clamp(u.dot(n), -1.0, 1.0));
  if (angle <= cone) return u;
  const rossini_core::Vec3 side = u - u.dot(n) * n;
  if (side.norm() < 1e-12) return n;  // v points straight away from the human: any cone edge gives the same
  return std::cos(cone) * n + std::sin(cone) * side.normalized();
}

}  // namespace

std::vector<ControlPoint> ExecutionController::separationPoints(const SeparationInput& sep, const Eigen::VectorXd& q,
                                                                double time, const Eigen::VectorXd& q_prime,
                                                                std::size_t* unknown_links) const {
  std::vector<ControlPoint> out;
  if (unknown_links) *unknown_links = 0;
  auto usable = [](double d, const rossini_core::Vec3& x, const rossini_core::Vec3& n) {
    return std::isfinite(d) && x.allFinite() && n.allFinite() && n.norm() > 0.5;
  };
  // Most cycles RS4 sees no human: no rows, and no kinematics to compute for them (this runs at the control rate).
  const bool any = sep.links.empty() ? usable(sep.min_distance, sep.closest_robot_point, sep.direction)
                                     : std::any_of(sep.links.begin(), sep.links.end(), [&](const auto& l) {
                                         return usable(l.distance, l.robot_point, l.direction);
                                       });
  if (!any && !unknown_links) return out;
  rossini_core::SsmParameters ssm = options_.ssm;
  ssm.reaction_time += std::max(0.0, time - sep.stamp) + options_.separation_frame_period;
  // RS4's v_h is the filtered speed of the human voxels' centroid: it lags a walk by its filter constant and misses
  // a hand reaching out while the body stands (the RS4 channel's invariant found both). Unless the thesis' model is
  // asked for (human_max_acceleration 0: the measured speed holds), the rows assume ISO 13855's approach speed.
  const double measured = std::isfinite(sep.human_speed) ? std::max(0.0, sep.human_speed) : 0.0;
  const double v_h =
      options_.human_bound.max_acceleration > 0.0 ? std::max(measured, options_.human_bound.max_speed) : measured;
  const auto poses = chain_.linkPoses(q);
  const auto& links = chain_.linkCapsules();
  const auto capsules = chain_.capsules(q);
  const bool directed = q_prime.size() == static_cast<Eigen::Index>(chain_.dof());
  // Rows at RS4's point and at both ends of the link's axis (a rigid link's axis points move at velocities between
  // those of its ends), each along the direction within separation_direction_cone of RS4's n in which that point
  // moves fastest under this cycle's q': RS4's closest voxel may be another part of the operator than the truly
  // closest one (the RS4 channel's invariant saw 44-73 deg between them), so the row bounds the speed toward every
  // direction of the cone, not only toward n.
  auto row = [&](std::size_t k, double distance, const rossini_core::Vec3& point_world,
                 const rossini_core::Vec3& direction_world) {
    const rossini_core::Vec3 n = (base_inverse_.linear() * direction_world).normalized();
    const double v_max =
        rossini_core::maxRobotSpeed(std::max(0.0, distance) - options_.separation_distance_margin, v_h, ssm);
    const rossini_core::Vec3 points[3] = {base_inverse_ * point_world, capsules[k].a, capsules[k].b};
    const char* suffix[3] = {"", ":a", ":b"};
    for (int i = 0; i < 3; ++i) {
      ControlPoint p;
      p.name = "rs4:" + links[k].link + suffix[i];
      p.distance = std::max(0.0, distance);
      p.human_speed = v_h;
      const auto J = chain_.pointJacobian(q, links[k].segment, poses[links[k].segment].inverse() * points[i]);
      const rossini_core::Vec3 u =
          directed ? worstDirection(n, J.topRows<3>() * q_prime, options_.separation_direction_cone) : n;
      p.jacobian = u.transpose() * J.topRows<3>();
      p.v_max = v_max;
      out.push_back(p);
    }
  };
  if (!sep.links.empty()) {
    for (const auto& l : sep.links) {
      const auto it = std::find_if(links.begin(), links.end(), [&](const auto& c) { return c.link == l.link; });
      if (it == links.end()) {
        if (unknown_links) ++*unknown_links;
        continue;
      }
      if (it->segment == rossini_core::LinkCapsule::kRoot || !usable(l.distance, l.robot_point, l.direction)) continue;
      row(static_cast<std::size_t>(it - links.begin()), l.distance, l.robot_point, l.direction);
    }
    return out;
  }
  if (!usable(sep.min_distance, sep.closest_robot_point, sep.direction)) return out;
  // Only the closest pair: attach x_R to the moving link whose capsule is nearest to it.
  const rossini_core::Vec3 x_r = base_inverse_ * sep.closest_robot_point;
  std::optional<std::size_t> nearest;
  double nearest_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < capsules.size(); ++k) {
    if (links[k].segment == rossini_core::LinkCapsule::kRoot) continue;  // the base does not move
    const double d =
        rossini_core::closestPointOnSegment(x_r, capsules[k].a, capsules[k].b).distance - capsules[k].radius;
    if (d < nearest_distance) {
      nearest_distance = d;
      nearest = k;
    }
  }
  if (nearest) row(*nearest, sep.min_distance, sep.closest_robot_point, sep.direction);
  return out;
}

ControlOutput ExecutionController::step(const ControlInputs& in) {
  const auto n = static_cast<Eigen::Index>(chain_.dof());
  ControlOutput out;
  out.q_dot_cmd = Eigen::VectorXd::Zero(n);
  out.s = s_;
  out.scaling.q_dot_cmd = out.q_dot_cmd;
  if (in.q.size() != n || in.q_dot.size() != n) {
    out.hold_reason = "joint state has " + std::to_string(in.q.size()) + " positions and " +
                      std::to_string(in.q_dot.size()) + " velocities, the chain has " + std::to_string(n) + " joints";
    out.hold_cause = HoldCause::JointState;
    last_beta_ = false;
    return out;
  }
  if (!finite(in.q) || !finite(in.q_dot)) {
    out.hold_reason = "joint state is not finite (NaN or Inf)";
    out.hold_cause = HoldCause::JointState;
    last_beta_ = false;
    return out;
  }

  double delta_s = 1.0;
  HoldCause cause = HoldCause::None;
  std::string why = checkInputs(in, &delta_s, &cause);
  std::optional<HumanShells> root;
  if (why.empty() && options_.use_shells && !in.shells->capsules.empty()) {
    root = toRootFrame(*in.shells, base_);
    out.points = controlPoints(chain_, in.q, root->capsules, root->velocities, options_.ssm);
    if (options_.speed_limit_margin > 0.0)
      for (auto& p : out.points)
        p.v_max = rossini_core::maxRobotSpeed(p.distance - options_.speed_limit_margin, p.human_speed, options_.ssm);
  }
  if (why.empty() && trajectory_.empty()) {
    why = "idle: no trajectory";
    cause = HoldCause::Idle;
  }
  if (why.empty() && !external_hold_.empty()) {
    why = external_hold_;
    cause = HoldCause::External;
  }
  if (why.empty() && !hold_.empty()) {
    why = hold_;
    cause = HoldCause::Held;
  }
  out.delta_s = why.empty() ? delta_s : 0.0;

  // Path-velocity decomposition with position feedback: the direction d = q'(s) + K (q(s) - q) is what
  // alpha scales, so the feedback obeys the same rows of (3.16) as the nominal velocity.
  Eigen::VectorXd direction = Eigen::VectorXd::Zero(n);
  double end = 0.0;
  bool settling = false;
  if (!trajectory_.empty()) {
    end = trajectory_.endTime();
    settling = s_ >= end;
    const Eigen::VectorXd q_ref = trajectory_.position(std::min(s_, end));
    direction = options_.tracking_gain * (q_ref - in.q);
    if (!settling) direction += trajectory_.velocity(s_);
  }
  if (why.empty() && options_.use_separation && options_.use_separation_rows) {
    const auto rows = separationPoints(*in.separation, in.q, in.time, direction);
    out.points.insert(out.points.end(), rows.begin(), rows.end());
  }
  ScalingInput si;
  si.q_prime = direction;
  si.s_dot = 1.0;
  si.q_dot = in.q_dot;
  si.points = out.points;
  si.delta_s = out.delta_s;
  out.scaling = scaler_.solve(si);
  if (root) protectiveStop(in, *root, si, &out);
  out.q_dot_cmd = out.scaling.q_dot_cmd;
  if (!trajectory_.empty()) {
    s_ = std::min(end, TrajectoryScaler::advance(s_, 1.0, out.scaling.alpha, options_.limits.T_r));
    const double error = (trajectory_.position(end) - in.q).cwiseAbs().maxCoeff();
    out.finished = s_ >= end && error <= options_.goal_tolerance;
  }
  out.s = s_;
  out.hold_reason = why;
  out.hold_cause = cause;
  // beta (3.21) asks for a new trajectory only when the human shells slowed the robot down (an ISO row or
  // the protective stop), which a new path can change: not for input faults, not when RS4's global bound
  // delta_s keeps alpha low (a new path does not raise it), not for the robot's own acceleration rows.
  const bool human_bound = out.protective_stop || out.scaling.binding.find("iso:") != std::string::npos;
  last_beta_ = out.scaling.beta && why.empty() && human_bound && !settling && !out.finished;
  out.scaling.beta = last_beta_;
  return out;
}

}  // namespace rossini_execution
