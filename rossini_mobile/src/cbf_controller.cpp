#include "rossini_mobile/cbf_controller.h"

#include "rossini_core/projection_qp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rossini_mobile {
namespace {

/// (6.34) solved exactly where OSQP ran out of iterations (a degenerate vertex): with the diagonal weights w,
/// y = sqrt(w) x turns it into a projection, which rossini_core::solveProjectionQp solves by an active-set method.
/// Returns the result in x, with OSQP's multipliers and objective for P = diag(w), q; or that method's failure (or
/// OSQP's result when a weight is 0).
rossini_core::QpResult solveExactly(const CbfController::Problem& p, const Eigen::VectorXd& w,
                                    const rossini_core::QpResult& osqp) {
  if (!((w.array() > 0.0).all() && w.allFinite())) return osqp;  // a zero weight: no projection form
  const Eigen::VectorXd root = w.cwiseSqrt();
  const Eigen::VectorXd target = (-p.q.cwiseQuotient(w)).cwiseProduct(root);
  const Eigen::MatrixXd A = p.A * root.cwiseInverse().asDiagonal();
  rossini_core::QpResult r = rossini_core::solveProjectionQp(target, A, p.l, p.u);
  if (r.status != rossini_core::QpResult::Status::Solved) {
    r.message = "OSQP at its iteration limit, and " + r.message;
    if (r.status == rossini_core::QpResult::Status::Error) r.status = rossini_core::QpResult::Status::MaxIterations;
    return r;
  }
  r.x = r.x.cwiseQuotient(root);
  r.y *= 0.5;  // 2 (y - t) + A'^T y' = 0 is W x + q + A^T (y' / 2) = 0
  r.objective = 0.5 * r.x.dot(w.cwiseProduct(r.x)) + p.q.dot(r.x);
  return r;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rows (and slack columns after u) of the task QP: the three soft CBFs, then one hard safety row per link capsule.
constexpr std::size_t kFollow = 0, kOrientation = 1, kManipulability = 2, kFirstSafety = 3;
using Pattern = rossini_core::QpWorkspace::Pattern;

std::string finiteVector(const Eigen::VectorXd& v, std::size_t size, const std::string& name) {
  if (static_cast<std::size_t>(v.size()) != size)
    return name + " has " + std::to_string(v.size()) + " entries, expected " + std::to_string(size);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v(i))) return name + "[" + std::to_string(i) + "] is not finite";
  return "";
}

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

void CbfOptions::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("CBF option ") + name + " must be > 0 and finite");
  };
  positive(period, "period");
  positive(xi_follow, "xi_follow");
  positive(xi_safety, "xi_safety");
  positive(xi_orientation, "xi_orientation");
  positive(xi_manipulability, "xi_manipulability");
  positive(sfl_offset, "sfl_offset");
  positive(beta_follow, "beta_follow");
  positive(beta_orientation, "beta_orientation");
  positive(beta_manipulability, "beta_manipulability");
  positive(base_weight, "base_weight");
  positive(arm_weight, "arm_weight");
  if (!(safety_distance >= 0.0) || !std::isfinite(safety_distance))
    throw std::invalid_argument("CBF option safety_distance must be >= 0 and finite");
  if (!(min_manipulability >= 0.0) || !std::isfinite(min_manipulability))
    throw std::invalid_argument("CBF option min_manipulability must be >= 0 and finite");
  if (!tcp.allFinite()) throw std::invalid_argument("CBF option tcp must be finite");
  if (task_qp_max_iterations < 1) throw std::invalid_argument("CBF option task_qp_max_iterations must be >= 1");
}

CbfController::CbfController(const rossini_core::RobotModel& model, CbfOptions options)
    : chain_(model.chain()), options_(options) {
  if (model.kind != rossini_core::RobotKind::DiffDrive || !model.base)
    throw std::invalid_argument("CBF controller: model " + model.model +
                                " is not a differential-drive mobile manipulator (kind diff_drive with a base)");
  options_.validate();
  if (chain_.dof() < 5)
    throw std::invalid_argument("CBF controller: model " + model.model + " has fewer than 2 arm joints");
  na_ = chain_.dof() - 3;
  nu_ = 2 + na_;
  nlinks_ = chain_.linkCapsules().size();
  rows_ = kFirstSafety + nlinks_ + 3 + nu_;

  const Eigen::VectorXd acc = model.accelerationLimits();
  const Eigen::VectorXd& vel = chain_.velocityLimits();
  u_min_.resize(static_cast<Eigen::Index>(nu_));
  a_max_.resize(static_cast<Eigen::Index>(nu_));
  u_max_.resize(static_cast<Eigen::Index>(nu_));
  u_max_(0) = model.base->max_linear_velocity;
  u_max_(1) = std::min(model.base->max_angular_velocity, vel(2));
  a_max_(0) = model.base->max_linear_acceleration;
  a_max_(1) = acc(2);
  u_max_.tail(static_cast<Eigen::Index>(na_)) = vel.tail(static_cast<Eigen::Index>(na_));
  a_max_.tail(static_cast<Eigen::Index>(na_)) = acc.tail(static_cast<Eigen::Index>(na_));
  u_min_ = -u_max_;
  q_lower_ = chain_.lowerLimits();
  q_upper_ = chain_.upperLimits();

  // The fixed sparsity of the task QP over z = [u, delta_Hf, delta_o, delta_m] ...
  const auto nu = static_cast<Eigen::Index>(nu_), nl = static_cast<Eigen::Index>(nlinks_), ns = Eigen::Index{3};
  Pattern p_task = Pattern::Zero(nu + ns, nu + ns);
  p_task.diagonal().setConstant(true);
  Pattern a_task = Pattern::Zero(static_cast<Eigen::Index>(rows_), nu + ns);
  a_task.block(kFollow, 0, 1, nu).setConstant(true);
  a_task.block(kOrientation, 0, 1, 2).setConstant(true);
  a_task.block(kManipulability, 3, 1, static_cast<Eigen::Index>(na_) - 2).setConstant(true);
  a_task.block(kFirstSafety, 0, nl, nu).setConstant(true);
  for (Eigen::Index k = 0; k < ns; ++k) {
    a_task(k, nu + k) = true;                      // the CBF row's own slack
    a_task(kFirstSafety + nl + k, nu + k) = true;  // delta_k >= 0
  }
  for (Eigen::Index i = 0; i < nu; ++i) a_task(kFirstSafety + nl + ns + i, i) = true;
  // ... and of the safety QP over [u, delta_s].
  Pattern p_safety = Pattern::Zero(nu + nl, nu + nl);
  p_safety.diagonal().tail(nl).setConstant(true);
  Pattern a_safety = Pattern::Zero(2 * nl + nu, nu + nl);
  a_safety.topLeftCorner(nl, nu).setConstant(true);
  for (Eigen::Index k = 0; k < nl; ++k) a_safety(k, nu + k) = a_safety(nl + k, nu + k) = true;
  for (Eigen::Index i = 0; i < nu; ++i) a_safety(2 * nl + i, i) = true;
  rossini_core::QpSettings settings;
  settings.eps_abs = 1e-6;
  settings.eps_rel = 1e-6;
  settings.max_iterations = 4000;
  safety_qp_ = std::make_unique<rossini_core::QpWorkspace>(p_safety, a_safety, settings);
  settings.max_iterations = options_.task_qp_max_iterations;
  qp_ = std::make_unique<rossini_core::QpWorkspace>(p_task, a_task, settings);
}

CbfController::~CbfController() = default;

void CbfController::reset() {
  qp_->reset();
  safety_qp_->reset();
  last_u_.resize(0);
}

void CbfController::setOptions(const CbfOptions& options) {
  options.validate();
  options_ = options;
}

Eigen::VectorXd CbfController::jointVelocities(const Eigen::VectorXd& u, double theta) const {
  Eigen::VectorXd q_dot(static_cast<Eigen::Index>(3 + na_));
  q_dot(0) = std::cos(theta) * u(0);  // (6.26)
  q_dot(1) = std::sin(theta) * u(0);
  q_dot(2) = u(1);
  q_dot.tail(static_cast<Eigen::Index>(na_)) = u.tail(static_cast<Eigen::Index>(na_));
  return q_dot;
}

Vec3 CbfController::endEffector(const Eigen::VectorXd& q) const { return chain_.tipPose(q) * options_.tcp; }

Eigen::Vector2d CbfController::sflPoint(const Eigen::VectorXd& q) const {
  return {q(0) + options_.sfl_offset * std::cos(q(2)), q(1) + options_.sfl_offset * std::sin(q(2))};
}

double CbfController::manipulability(const Eigen::VectorXd& q) const {
  double mu = 0.0;
  for (std::size_t i = 1; i + 1 < na_; ++i) mu += std::pow(std::sin(q(static_cast<Eigen::Index>(3 + i))), 2);  // (6.32)
  return 0.5 * mu;
}

std::vector<double> CbfController::linkDistances(const Eigen::VectorXd& q,
                                                 const std::vector<rossini_core::Capsule>& human) const {
  std::vector<double> d;
  for (const rossini_core::Capsule& link : chain_.capsules(q)) {
    const auto closest = rossini_core::minimumDistance({link}, human);
    d.push_back(closest.valid ? closest.closest.distance : kInf);
  }
  return d;
}

std::string CbfController::checkInputs(const CbfInputs& in) const {
  std::string e = finiteVector(in.q, 3 + na_, "q");
  if (e.empty()) e = finiteVector(in.u_act, nu_, "u_act");
  if (e.empty()) e = finiteVector(in.u_des, nu_, "u_des");
  if (!e.empty()) return e;
  const CbfHuman& h = in.human;
  if (!finite(h.follow_center) || !finite(h.follow_velocity))
    return "human follow_center or follow_velocity is not finite";
  if (!(h.radius > 0.0) || !std::isfinite(h.radius))
    return "human radius R(t) = " + std::to_string(h.radius) + " must be > 0";
  if (!std::isfinite(h.radius_rate)) return "human radius_rate is not finite";
  const bool moving = !h.velocity_a.empty() || !h.velocity_b.empty();
  if (moving && (h.velocity_a.size() != h.capsules.size() || h.velocity_b.size() != h.capsules.size()))
    return "human velocity_a / velocity_b must be empty or one per capsule (" + std::to_string(h.capsules.size()) + ")";
  for (std::size_t k = 0; k < h.capsules.size(); ++k) {
    const rossini_core::Capsule& c = h.capsules[k];
    if (!finite(c.a) || !finite(c.b) || !(c.radius >= 0.0) || !std::isfinite(c.radius))
      return "human capsule " + std::to_string(k) + " is not finite or has a negative radius";
    if (moving && (!finite(h.velocity_a[k]) || !finite(h.velocity_b[k])))
      return "human capsule " + std::to_string(k) + " has a non-finite velocity";
  }
  if (!chain_.withinLimits(in.q, 1e-6)) return "q is outside the joint position limits";
  return "";
}

Eigen::VectorXd CbfController::brakingInput(const Eigen::VectorXd& u_act) const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nu_));
  if (u_act.size() != u.size() || !u_act.allFinite()) return u;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const double step = a_max_(i) * options_.period;
    u(i) = u_act(i) - std::clamp(u_act(i), -step, step);
  }
  return u;
}

void CbfController::inputBounds(const CbfInputs& in, Eigen::VectorXd& lo, Eigen::VectorXd& hi) const {
  const double T = options_.period;
  lo.resize(static_cast<Eigen::Index>(nu_));
  hi.resize(static_cast<Eigen::Index>(nu_));
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(nu_); ++i) {
    double v_lo = u_min_(i), v_hi = u_max_(i);
    if (i >= 1) {
      // The position rows of (6.34), q + T qdot within the limits, and no faster than the joint can still stop
      // at its limit (sqrt(2 a d)); base_x and base_y have no limits that bind (virtual joints).
      const Eigen::Index j = i == 1 ? 2 : i + 1;
      const double up = q_upper_(j) - in.q(j), down = in.q(j) - q_lower_(j);
      if (std::isfinite(up)) v_hi = std::min({v_hi, up / T, std::sqrt(2.0 * a_max_(i) * std::max(0.0, up))});
      if (std::isfinite(down)) v_lo = std::max({v_lo, -down / T, -std::sqrt(2.0 * a_max_(i) * std::max(0.0, down))});
    }
    const double a_lo = in.u_act(i) - a_max_(i) * T, a_hi = in.u_act(i) + a_max_(i) * T;
    lo(i) = std::max(v_lo, a_lo);
    hi(i) = std::min(v_hi, a_hi);
    if (lo(i) > hi(i)) lo(i) = hi(i) = a_lo > v_hi ? a_lo : a_hi;  // out of the velocity band: back at full rate
  }
}

void CbfController::safetyRows(const CbfInputs& in, CbfOutput& out, Eigen::MatrixXd& a, Eigen::VectorXd& l) const {
  const auto nu = static_cast<Eigen::Index>(nu_);
  a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nlinks_), nu);
  l = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(nlinks_), -kInf);
  const CbfHuman& h = in.human;
  if (h.capsules.empty()) return;
  // (6.24-6.25) at the link's point closest to the operator rather than its centre.
  const std::vector<Eigen::Isometry3d> poses = chain_.linkPoses(in.q);
  const std::vector<rossini_core::Capsule> links = chain_.capsules(in.q);
  for (std::size_t k = 0; k < nlinks_; ++k) {
    const auto closest = rossini_core::minimumDistance({links[k]}, h.capsules);
    const rossini_core::CapsuleDistance& d = closest.closest;
    CbfRow& row = out.safety[k];
    row.active = true;
    row.h = d.distance - options_.safety_distance;
    out.min_safety_h = std::min(out.min_safety_h, row.h);
    const Vec3 away = -d.direction;  // from the operator toward the link
    const std::size_t segment = chain_.linkCapsules()[k].segment;
    if (segment != rossini_core::LinkCapsule::kRoot)
      a.row(static_cast<Eigen::Index>(k)) =
          away.transpose() *
          inputJacobian(in.q, chain_.pointJacobian(in.q, segment, poses[segment].inverse() * d.on_first));
    Vec3 v_h = Vec3::Zero();
    if (!h.velocity_a.empty()) {
      // The operator's point: on his capsule's axis, moving with its end points.
      const rossini_core::Capsule& hc = h.capsules[closest.second];
      const Vec3 axis = hc.b - hc.a, on_axis = d.on_second + hc.radius * d.direction;
      const double t =
          axis.squaredNorm() > 1e-12 ? std::clamp((on_axis - hc.a).dot(axis) / axis.squaredNorm(), 0.0, 1.0) : 0.0;
      v_h = (1.0 - t) * h.velocity_a[closest.second] + t * h.velocity_b[closest.second];
    }
    l(static_cast<Eigen::Index>(k)) = -options_.xi_safety * row.h + away.dot(v_h);
  }
}

Eigen::MatrixXd CbfController::inputJacobian(const Eigen::VectorXd& q, const rossini_core::Matrix6X& J) const {
  // Chain jacobian (6 x (3 + n_a)) -> input jacobian (3 x nu): the base columns through (6.26).
  const auto nu = static_cast<Eigen::Index>(nu_);
  const double c = std::cos(q(2)), s = std::sin(q(2));
  Eigen::MatrixXd Ju(3, nu);
  Ju.col(0) = c * J.block<3, 1>(0, 0) + s * J.block<3, 1>(0, 1);
  Ju.col(1) = J.block<3, 1>(0, 2);
  Ju.rightCols(nu - 2) = J.topRightCorner(3, nu - 2);
  return Ju;
}

bool CbfController::minimumSafetySlack(const Eigen::MatrixXd& a, const Eigen::VectorXd& l, const Eigen::VectorXd& lo,
                                       const Eigen::VectorXd& hi, Eigen::VectorXd& slack, CbfOutput& out) {
  const auto nu = static_cast<Eigen::Index>(nu_), nl = static_cast<Eigen::Index>(nlinks_);
  slack = Eigen::VectorXd::Zero(nl);
  // A candidate that keeps every row proves the minimum 0: the last command, or braking (both within [lo, hi]).
  for (const Eigen::VectorXd& candidate : {last_u_, Eigen::VectorXd(Eigen::VectorXd::Zero(nu))}) {
    if (candidate.size() != nu) continue;
    const Eigen::VectorXd u = candidate.cwiseMax(lo).cwiseMin(hi);
    if (((a * u).array() >= l.array()).all()) return true;
  }
  out.safety_stage = true;
  Problem& p = safety_problem_;
  p.P = Eigen::MatrixXd::Zero(nu + nl, nu + nl);
  p.P.diagonal().tail(nl).setConstant(2.0);  // min sum delta_s^2
  p.q = Eigen::VectorXd::Zero(nu + nl);
  p.A = Eigen::MatrixXd::Zero(2 * nl + nu, nu + nl);
  p.A.topLeftCorner(nl, nu) = a;
  p.A.block(0, nu, nl, nl).setIdentity();
  p.A.block(nl, nu, nl, nl).setIdentity();
  p.A.bottomLeftCorner(nu, nu).setIdentity();
  p.l.resize(2 * nl + nu);
  p.u = Eigen::VectorXd::Constant(2 * nl + nu, kInf);
  p.l << l, Eigen::VectorXd::Zero(nl), lo;
  p.u.tail(nu) = hi;
  safety_solution_ = safety_qp_->solve(p.P, p.q, p.A, p.l, p.u);
  out.iterations += safety_solution_.iterations;
  if (!safety_solution_.ok()) return false;
  slack = safety_solution_.x.tail(nl).unaryExpr([](double d) { return d > 1e-6 ? d : 0.0; });  // 1e-6: OSQP's noise
  return true;
}

CbfOutput CbfController::step(const CbfInputs& in) {
  CbfOutput out;
  out.safety.assign(nlinks_, CbfRow{});
  out.min_safety_h = kInf;
  auto fail = [&](const std::string& error) {
    out.ok = false;
    out.error = error;
    out.u = brakingInput(in.u_act);
    out.q_dot = in.q.size() == static_cast<Eigen::Index>(3 + na_) && std::isfinite(in.q(2))
                    ? jointVelocities(out.u, in.q(2))
                    : Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 + na_));
    last_u_ = out.u;
    return out;
  };
  const std::string problem = checkInputs(in);
  if (!problem.empty()) return fail(problem);
  const auto nu = static_cast<Eigen::Index>(nu_), nl = static_cast<Eigen::Index>(nlinks_), ns = Eigen::Index{3};
  const Eigen::VectorXd& q = in.q;
  const double theta = q(2), c = std::cos(theta), s = std::sin(theta);
  const CbfHuman& h = in.human;
  Eigen::VectorXd lo, hi;
  inputBounds(in, lo, hi);

  // Safety first: its rows, and the least slack they need within the limits.
  Eigen::MatrixXd a_s;
  Eigen::VectorXd l_s, slack_s;
  safetyRows(in, out, a_s, l_s);
  if (!minimumSafetySlack(a_s, l_s, lo, hi, slack_s, out))
    return fail(std::string("the safety QP was not solved: ") + rossini_core::toString(safety_solution_.status) + " (" +
                safety_solution_.message + ")");

  Problem& p = problem_;
  p.A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows_), nu + ns);
  p.l = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(rows_), -kInf);
  p.u = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(rows_), kInf);
  for (Eigen::Index k = 0; k < ns; ++k) p.A(k, nu + k) = 1.0;

  // Human follow (6.22-6.23): R - |x - x_H| >= 0.
  const Vec3 r_ee = endEffector(q) - h.follow_center;
  out.follow.h = h.radius - r_ee.norm();
  out.follow.active = in.tasks.follow;
  if (out.follow.active) {
    const Vec3 n = r_ee.norm() > 1e-9 ? Vec3(r_ee.normalized()) : Vec3::Zero();
    const Eigen::MatrixXd J = inputJacobian(q, chain_.pointJacobian(q, chain_.linkNames().size() - 1, options_.tcp));
    p.A.block(kFollow, 0, 1, nu) = -n.transpose() * J;
    p.l(kFollow) = -options_.xi_follow * out.follow.h - h.radius_rate - n.dot(h.follow_velocity);
  }

  // Base orientation through I-O SFL (6.27-6.29): R - |x_I - x_HP| >= 0 on the floor.
  const Eigen::Vector2d r_i = sflPoint(q) - h.follow_center.head<2>();
  out.orientation.h = h.radius - r_i.norm();
  out.orientation.active = in.tasks.orientation;
  if (out.orientation.active) {
    const Eigen::Vector2d n = r_i.norm() > 1e-9 ? Eigen::Vector2d(r_i.normalized()) : Eigen::Vector2d::Zero();
    Eigen::Matrix2d T_BI;
    T_BI << c, -options_.sfl_offset * s, s, options_.sfl_offset * c;
    p.A.block(kOrientation, 0, 1, 2) = -n.transpose() * T_BI;
    p.l(kOrientation) =
        -options_.xi_orientation * out.orientation.h - h.radius_rate - n.dot(h.follow_velocity.head<2>());
  }

  // Manipulability (6.32-6.33): mu_sim - mu_min >= 0.
  out.manipulability.h = manipulability(q) - options_.min_manipulability;
  out.manipulability.active = in.tasks.manipulability;
  if (out.manipulability.active) {
    for (std::size_t i = 1; i + 1 < na_; ++i) {
      const double qi = q(static_cast<Eigen::Index>(3 + i));
      p.A(kManipulability, static_cast<Eigen::Index>(2 + i)) = std::sin(qi) * std::cos(qi);
    }
    p.l(kManipulability) = -options_.xi_manipulability * out.manipulability.h;
  }

  // Safety, hard at its minimum slack. After the safety QP every row gets 1e-3 m/s (+ 1 % of its slack) of room
  // (2 um of approach over a 2 ms cycle): that QP keeps the rows within OSQP's tolerance only, and the limits may
  // leave next to no other input (with 1e-4 m/s the task QP was declared infeasible in 1 of 300 random states).
  p.A.block(kFirstSafety, 0, nl, nu) = a_s;
  p.cbf_lower.resize(kFirstSafety + nl);
  p.cbf_lower << p.l.head(kFirstSafety), l_s;
  const double room = out.safety_stage ? 1e-3 : 0.0;
  p.l.segment(kFirstSafety, nl) = l_s - 1.01 * slack_s - Eigen::VectorXd::Constant(nl, room);
  for (std::size_t k = 0; k < nlinks_; ++k) out.safety[k].slack = slack_s(static_cast<Eigen::Index>(k));

  // delta >= 0, and the joined position / velocity / acceleration interval of each input.
  const Eigen::Index first_slack_row = kFirstSafety + nl, first_box_row = first_slack_row + ns;
  for (Eigen::Index k = 0; k < ns; ++k) {
    p.A(first_slack_row + k, nu + k) = 1.0;
    p.l(first_slack_row + k) = 0.0;
  }
  for (Eigen::Index i = 0; i < nu; ++i) p.A(first_box_row + i, i) = 1.0;
  p.l.tail(nu) = lo;
  p.u.tail(nu) = hi;

  // Cost 1/2 (u - u_des)' W (u - u_des) + sum beta_k delta_k^2 (6.34), with u_des for qdot_des.
  Eigen::VectorXd w(nu + ns);
  w.head(2).setConstant(options_.base_weight);
  w.segment(2, nu - 2).setConstant(options_.arm_weight);
  w(nu + kFollow) = 2.0 * options_.beta_follow;
  w(nu + kOrientation) = 2.0 * options_.beta_orientation;
  w(nu + kManipulability) = 2.0 * options_.beta_manipulability;
  p.P = w.asDiagonal();
  p.q = Eigen::VectorXd::Zero(nu + ns);
  p.q.head(nu) = -w.head(nu).cwiseProduct(in.u_des);

  solution_ = qp_->solve(p.P, p.q, p.A, p.l, p.u);
  out.iterations += solution_.iterations;
  if (solution_.status == rossini_core::QpResult::Status::MaxIterations) solution_ = solveExactly(p, w, solution_);
  if (!solution_.ok()) {
    const std::string error = std::string("the QP (6.34) was not solved: ") + rossini_core::toString(solution_.status) +
                              " (" + solution_.message + ")";
    if (!out.safety_stage) return fail(error);
    // The safety QP's input serves no task but keeps the safety rows as well as the limits allow: better than
    // braking, which may not.
    fail(error + "; the safety QP's input is used");
    out.u = safety_solution_.x.head(nu).cwiseMax(lo).cwiseMin(hi);
    out.q_dot = jointVelocities(out.u, theta);
    last_u_ = out.u;
    return out;
  }
  out.ok = true;
  out.u = solution_.x.head(nu).cwiseMax(lo).cwiseMin(hi);  // OSQP's tolerance must not exceed a limit
  out.q_dot = jointVelocities(out.u, theta);
  const Eigen::VectorXd delta = solution_.x.tail(ns).cwiseMax(0.0);
  out.follow.slack = out.follow.active ? delta(kFollow) : 0.0;
  out.orientation.slack = out.orientation.active ? delta(kOrientation) : 0.0;
  out.manipulability.slack = out.manipulability.active ? delta(kManipulability) : 0.0;
  last_u_ = out.u;
  return out;
}

}  // namespace rossini_mobile
