#include <rossini_mobile/predictable_optimizer.h>

#include <rossini_core/projection_qp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace rossini_mobile {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// [m] a QP solution counts as inside a cube's rows when it is no farther out than this (OSQP's polished residuals
/// are far below it; cube_margin keeps the cube itself a further 0.1 mm away).
constexpr double kFeasibilityTolerance = 1e-6;

/// How far u's displacement lies outside entry j of a disjunction [m] (0 inside).
double violation(const TubeDisjunction& d, std::size_t j, const Vec3& displacement) {
  const Vec3 below = d.lower[j] - displacement, above = displacement - d.upper[j];
  return std::max(0.0, std::max(below.maxCoeff(), above.maxCoeff()));
}

void checkProblem(const TubeQp& p, std::size_t n, std::size_t max_iso, std::size_t points) {
  if (static_cast<std::size_t>(p.target.size()) != n || static_cast<std::size_t>(p.lower.size()) != n ||
      static_cast<std::size_t>(p.upper.size()) != n)
    throw std::invalid_argument("tube QP: target and box must have " + std::to_string(n) + " entries");
  if (static_cast<std::size_t>(p.iso_rows.rows()) > max_iso || p.iso_rows.rows() != p.iso_limits.size() ||
      (p.iso_rows.rows() > 0 && static_cast<std::size_t>(p.iso_rows.cols()) != n))
    throw std::invalid_argument("tube QP: the ISO rows must be at most " + std::to_string(max_iso) + " rows of " +
                                std::to_string(n) + " columns with one limit each");
  if (p.points.size() != points)
    throw std::invalid_argument("tube QP: " + std::to_string(points) + " control points expected, got " +
                                std::to_string(p.points.size()));
  if (!p.target.allFinite() || !p.iso_rows.allFinite() || !p.iso_limits.allFinite() || p.lower.hasNaN() ||
      p.upper.hasNaN())
    throw std::invalid_argument("tube QP: non-finite data");
  for (std::size_t i = 0; i < points; ++i) {
    const TubeDisjunction& d = p.points[i];
    if (static_cast<std::size_t>(d.rows.cols()) != n || d.lower.size() != d.upper.size() ||
        d.cube.size() != d.lower.size() || !d.rows.allFinite())
      throw std::invalid_argument("tube QP: control point " + std::to_string(i) + " has inconsistent cube rows");
  }
}

}  // namespace

// ------------------------------------------------------------------ TubeQpSolver

struct TubeQpSolver::Impl {
  std::size_t n, max_iso, points;
  int budget;
  rossini_core::QpSettings settings;
  rossini_core::QpWorkspace workspace;
  Eigen::MatrixXd P, A;
  Eigen::VectorXd q, l, u;

  // the search
  const TubeQp* problem = nullptr;
  std::vector<long> assign;  ///< per control point: the fixed entry, or -1 (free: its rows are dropped)
  TubeQpSolution best;
  int solves = 0;
  bool complete = true;

  static rossini_core::QpWorkspace::Pattern aPattern(std::size_t n, std::size_t max_iso, std::size_t points) {
    rossini_core::QpWorkspace::Pattern pattern = rossini_core::QpWorkspace::Pattern::Constant(
        static_cast<Eigen::Index>(n + max_iso + 3 * points), static_cast<Eigen::Index>(n), true);
    pattern.topRows(static_cast<Eigen::Index>(n)).setConstant(false);
    pattern.topRows(static_cast<Eigen::Index>(n)).diagonal().setConstant(true);
    return pattern;
  }

  Impl(std::size_t n_, std::size_t max_iso_, std::size_t points_, const rossini_core::QpSettings& s, int budget_)
      : n(n_),
        max_iso(max_iso_),
        points(points_),
        budget(budget_),
        settings(s),
        workspace(
            rossini_core::QpWorkspace::Pattern::Identity(static_cast<Eigen::Index>(n_), static_cast<Eigen::Index>(n_)),
            aPattern(n_, max_iso_, points_), s) {
    const auto N = static_cast<Eigen::Index>(n), M = static_cast<Eigen::Index>(n + max_iso + 3 * points);
    P = 2.0 * Eigen::MatrixXd::Identity(N, N);
    A = Eigen::MatrixXd::Zero(M, N);
    A.topRows(N).setIdentity();
    l = Eigen::VectorXd::Constant(M, -kInf);
    u = Eigen::VectorXd::Constant(M, kInf);
  }

  /// Fills A, l, u for the current assignment: free control points get their first entry's rows with infinite
  /// bounds (the pattern stays the same, the rows constrain nothing).
  void load(const TubeQp& p, const std::vector<long>& fixed) {
    const auto N = static_cast<Eigen::Index>(n);
    l.head(N) = p.lower;
    u.head(N) = p.upper;
    const Eigen::Index iso = p.iso_rows.rows();
    A.middleRows(N, static_cast<Eigen::Index>(max_iso)).setZero();
    l.segment(N, static_cast<Eigen::Index>(max_iso)).setConstant(-kInf);
    u.segment(N, static_cast<Eigen::Index>(max_iso)).setConstant(kInf);
    if (iso > 0) {
      A.middleRows(N, iso) = p.iso_rows;
      u.segment(N, iso) = p.iso_limits;
    }
    for (std::size_t i = 0; i < points; ++i) {
      const Eigen::Index r = N + static_cast<Eigen::Index>(max_iso + 3 * i);
      A.middleRows(r, 3) = p.points[i].rows;
      if (fixed[i] >= 0) {
        l.segment<3>(r) = p.points[i].lower[static_cast<std::size_t>(fixed[i])];
        u.segment<3>(r) = p.points[i].upper[static_cast<std::size_t>(fixed[i])];
      } else {
        l.segment<3>(r).setConstant(-kInf);
        u.segment<3>(r).setConstant(kInf);
      }
    }
    q = -2.0 * p.target;
  }

  void branch() {
    if (solves >= budget) {
      complete = false;
      return;
    }
    load(*problem, assign);
    // The exact active-set projection first; OSQP when it gives up (see projection_qp.h), and to confirm an
    // infeasible node, since a node dropped wrongly could lose the optimum.
    rossini_core::QpResult r = rossini_core::solveProjectionQp(problem->target, A, l, u);
    if (r.status != rossini_core::QpResult::Status::Solved) r = workspace.solve(P, q, A, l, u);
    ++solves;
    if (!r.ok()) {
      if (r.status != rossini_core::QpResult::Status::Infeasible) complete = false;
      return;
    }
    const double cost = (problem->target - r.x).squaredNorm();
    if (best.feasible && cost >= best.cost - 1e-12) return;  // the relaxation cannot beat the incumbent

    std::vector<std::size_t> choice(points, 0);
    long branch_on = -1;
    double worst = -1.0;
    std::vector<double> branch_violations;
    for (std::size_t i = 0; i < points; ++i) {
      const TubeDisjunction& d = problem->points[i];
      const Vec3 displacement = d.rows * r.x;
      if (assign[i] >= 0) {
        choice[i] = static_cast<std::size_t>(assign[i]);
        continue;
      }
      std::vector<double> v(d.lower.size());
      bool inside = false;
      for (std::size_t j = 0; j < v.size(); ++j) {
        v[j] = violation(d, j, displacement);
        if (v[j] <= kFeasibilityTolerance && !inside) {
          inside = true;
          choice[i] = j;
        }
      }
      if (inside) continue;
      const double nearest = v.empty() ? kInf : *std::min_element(v.begin(), v.end());
      if (nearest > worst) {
        worst = nearest;
        branch_on = static_cast<long>(i);
        branch_violations = std::move(v);
      }
    }
    if (branch_on < 0) {  // inside a cube of every control point: feasible for (6.10)
      best.feasible = true;
      best.u = r.x;
      best.cost = cost;
      best.choice = choice;
      return;
    }
    // Nearest cubes first: the first leaves found are the likely optimum, so the later ones are pruned early.
    std::vector<std::size_t> order(branch_violations.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return branch_violations[a] < branch_violations[b]; });
    for (std::size_t j : order) {
      assign[static_cast<std::size_t>(branch_on)] = static_cast<long>(j);
      branch();
    }
    assign[static_cast<std::size_t>(branch_on)] = -1;
  }
};

TubeQpSolver::TubeQpSolver(std::size_t variables, std::size_t max_iso_rows, std::size_t control_points,
                           const rossini_core::QpSettings& settings, int max_qp_solves) {
  if (variables == 0) throw std::invalid_argument("tube QP solver: no variables");
  if (max_qp_solves < 1) throw std::invalid_argument("tube QP solver: max_qp_solves must be >= 1");
  impl_ = std::make_unique<Impl>(variables, max_iso_rows, control_points, settings, max_qp_solves);
}

TubeQpSolver::~TubeQpSolver() = default;

TubeQpSolution TubeQpSolver::solve(const TubeQp& problem) {
  Impl& s = *impl_;
  checkProblem(problem, s.n, s.max_iso, s.points);
  s.best = TubeQpSolution{};
  s.solves = 0;
  s.complete = true;
  s.problem = &problem;
  s.assign.assign(s.points, -1);
  for (std::size_t i = 0; i < s.points; ++i)
    if (problem.points[i].lower.empty()) {
      s.best.message = "control point " + std::to_string(i) + " has no cube";
      return s.best;
    }
  // u = 0 (a stop) is feasible whenever the box allows it and every control point is inside one of its cubes now
  // (the ISO limits are >= 0): it is the first incumbent, so a QP that OSQP cannot finish never leaves the cycle
  // without an admissible input.
  if ((problem.lower.array() <= 0.0).all() && (problem.upper.array() >= 0.0).all()) {
    std::vector<std::size_t> choice(s.points, 0);
    bool inside = true;
    for (std::size_t i = 0; i < s.points && inside; ++i) {
      const TubeDisjunction& d = problem.points[i];
      std::size_t j = 0;
      while (j < d.lower.size() && !((d.lower[j].array() <= 0.0).all() && (d.upper[j].array() >= 0.0).all())) ++j;
      inside = j < d.lower.size();
      choice[i] = j;
    }
    if (inside) {
      s.best.feasible = true;
      s.best.u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(s.n));
      s.best.cost = problem.target.squaredNorm();
      s.best.choice = choice;
    }
  }
  s.branch();
  s.problem = nullptr;
  s.best.qp_solves = s.solves;
  s.best.complete = s.complete;
  if (!s.best.feasible)
    s.best.message = s.complete ? "no input keeps every control point in a cube with the ISO and velocity rows"
                                : "the branch and bound ran out of its budget of " + std::to_string(s.budget) +
                                      " QPs without a feasible input";
  return s.best;
}

TubeQpSolution TubeQpSolver::solveLeaf(const TubeQp& p, const std::vector<std::size_t>& choice,
                                       const rossini_core::QpSettings& settings) {
  const auto N = p.target.size();
  const Eigen::Index iso = p.iso_rows.rows();
  const Eigen::Index M = N + iso + 3 * static_cast<Eigen::Index>(p.points.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(M, N);
  Eigen::VectorXd l(M), u(M);
  A.topRows(N).setIdentity();
  l.head(N) = p.lower;
  u.head(N) = p.upper;
  if (iso > 0) {
    A.middleRows(N, iso) = p.iso_rows;
    l.segment(N, iso).setConstant(-kInf);
    u.segment(N, iso) = p.iso_limits;
  }
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const Eigen::Index r = N + iso + 3 * static_cast<Eigen::Index>(i);
    A.middleRows(r, 3) = p.points[i].rows;
    l.segment<3>(r) = p.points[i].lower.at(choice.at(i));
    u.segment<3>(r) = p.points[i].upper.at(choice.at(i));
  }
  const rossini_core::QpResult r =
      rossini_core::solveQuadraticProgram(2.0 * Eigen::MatrixXd::Identity(N, N), -2.0 * p.target, A, l, u, settings);
  TubeQpSolution out;
  out.qp_solves = 1;
  out.feasible = r.ok();
  out.choice = choice;
  if (out.feasible) {
    out.u = r.x;
    out.cost = (p.target - r.x).squaredNorm();
  } else {
    out.message = r.message;
  }
  return out;
}

// ------------------------------------------------------------------ PredictableOptimizer

void PredictableOptions::validate() const {
  const auto bad = [](const char* field, const std::string& why) {
    throw std::invalid_argument(std::string("predictable optimizer: ") + field + " " + why);
  };
  if (!(std::isfinite(period) && period > 0.0)) bad("period", "must be > 0 [s]");
  if (!(std::isfinite(position_gain) && position_gain >= 0.0)) bad("position_gain", "must be >= 0 [1/s]");
  if (!(std::isfinite(velocity_gain) && velocity_gain >= 0.0)) bad("velocity_gain", "must be >= 0");
  if (!(std::isfinite(cube_margin) && cube_margin >= 0.0)) bad("cube_margin", "must be >= 0 [m]");
  if (!(std::isfinite(cube_horizon) && cube_horizon >= period)) bad("cube_horizon", "must be >= period [s]");
  if (max_qp_solves < 1) bad("max_qp_solves", "must be >= 1");
  if (velocity_limits.size() && (!velocity_limits.allFinite() || (velocity_limits.array() <= 0.0).any()))
    bad("velocity_limits", "must be finite and > 0");
  ssm.validate();
}

PredictableOptimizer::PredictableOptimizer(rossini_core::KinematicChain chain,
                                           std::vector<PredictableControlPoint> points,
                                           Eigen::VectorXd acceleration_limits, PredictableOptions options)
    : chain_(std::move(chain)),
      points_(std::move(points)),
      qdd_max_(std::move(acceleration_limits)),
      options_(std::move(options)) {
  options_.validate();
  const std::size_t n = chain_.dof();
  if (points_.empty()) throw std::invalid_argument("predictable optimizer: no control point");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (points_[i].capsule >= chain_.linkCapsules().size())
      throw std::invalid_argument("predictable optimizer: control point " + std::to_string(i) + " names capsule " +
                                  std::to_string(points_[i].capsule) + ", the chain has " +
                                  std::to_string(chain_.linkCapsules().size()));
    if (points_[i].tube.cubes.empty())
      throw std::invalid_argument("predictable optimizer: control point " + std::to_string(i) + " (" +
                                  chain_.linkCapsules()[points_[i].capsule].link + ") has an empty tube");
  }
  if (options_.velocity_limits.size() == 0) options_.velocity_limits = chain_.velocityLimits();
  if (static_cast<std::size_t>(options_.velocity_limits.size()) != n)
    throw std::invalid_argument("predictable optimizer: velocity_limits must have " + std::to_string(n) + " entries");
  if (static_cast<std::size_t>(qdd_max_.size()) != n || !qdd_max_.allFinite() || (qdd_max_.array() <= 0.0).any())
    throw std::invalid_argument("predictable optimizer: " + std::to_string(n) +
                                " acceleration limits > 0 are required, one per joint");
  solver_ = std::make_unique<TubeQpSolver>(n, chain_.linkCapsules().size(), points_.size(), options_.qp,
                                           options_.max_qp_solves);
}

PredictableOptimizer::~PredictableOptimizer() = default;
PredictableOptimizer::PredictableOptimizer(PredictableOptimizer&&) noexcept = default;
PredictableOptimizer& PredictableOptimizer::operator=(PredictableOptimizer&&) noexcept = default;

void PredictableOptimizer::reset(const Eigen::VectorXd& q) {
  if (static_cast<std::size_t>(q.size()) != chain_.dof() || !q.allFinite())
    throw std::invalid_argument("predictable optimizer: reset needs a finite configuration of " +
                                std::to_string(chain_.dof()) + " joints");
  q_v_ = q;
  u_prev_ = Eigen::VectorXd::Zero(q.size());
  initialised_ = true;
}

Vec3 PredictableOptimizer::pointPosition(const Eigen::VectorXd& q, std::size_t i) const {
  const rossini_core::LinkCapsule& lc = chain_.linkCapsules().at(points_.at(i).capsule);
  const Vec3 centre = (lc.a + lc.b) / 2.0;
  if (lc.segment == rossini_core::LinkCapsule::kRoot) return centre;
  return chain_.linkPoses(q)[lc.segment] * centre;
}

std::string PredictableOptimizer::checkInput(const PredictableInput& in) const {
  const auto n = static_cast<Eigen::Index>(chain_.dof());
  if (!initialised_) return "no reset() yet: the virtual state q^v is not initialised";
  if (in.q_des.size() != n || in.qd_des.size() != n)
    return "q_des and qd_des must have " + std::to_string(n) + " entries";
  if (!in.q_des.allFinite() || !in.qd_des.allFinite()) return "q_des or qd_des is not finite";
  if (in.human_velocities.size() != in.human.size()) return "one velocity per human capsule is required";
  for (std::size_t k = 0; k < in.human.size(); ++k)
    if (!in.human[k].a.allFinite() || !in.human[k].b.allFinite() || !std::isfinite(in.human[k].radius) ||
        !in.human_velocities[k].allFinite())
      return "human capsule " + std::to_string(k) + " is not finite";
  return {};
}

PredictableOutput PredictableOptimizer::stop(std::string reason) {
  PredictableOutput out;
  out.stopped = true;
  out.reason = std::move(reason);
  out.u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(chain_.dof()));
  if (initialised_) {
    u_prev_.setZero();
    out.q_v = q_v_;
    for (std::size_t i = 0; i < points_.size(); ++i) out.points.push_back(pointPosition(q_v_, i));
  }
  return out;
}

PredictableOutput PredictableOptimizer::step(const PredictableInput& in) {
  const std::string refused = checkInput(in);
  if (!refused.empty()) return stop(refused);
  const double dt = options_.period;
  const Eigen::VectorXd& v_max = options_.velocity_limits;

  TubeQp& p = problem_;
  // (6.11) with qd^v = the last input (the model qd = u of (6.1)); the attracting sign, see the header.
  p.target = in.qd_des + options_.position_gain * (in.q_des - q_v_) + options_.velocity_gain * (in.qd_des - u_prev_);
  const Eigen::VectorXd vel_lo = -v_max, vel_hi = v_max;
  p.lower = vel_lo.cwiseMax(u_prev_ - qdd_max_ * dt);
  p.upper = vel_hi.cwiseMin(u_prev_ + qdd_max_ * dt);

  std::vector<rossini_execution::ControlPoint> iso;
  try {
    iso = rossini_execution::controlPoints(chain_, q_v_, in.human, in.human_velocities, options_.ssm);
  } catch (const std::exception& e) {
    return stop(std::string("the ISO rows could not be formed: ") + e.what());
  }
  p.iso_rows.resize(static_cast<Eigen::Index>(iso.size()), static_cast<Eigen::Index>(chain_.dof()));
  p.iso_limits.resize(static_cast<Eigen::Index>(iso.size()));
  for (std::size_t k = 0; k < iso.size(); ++k) {
    p.iso_rows.row(static_cast<Eigen::Index>(k)) = iso[k].jacobian;
    p.iso_limits(static_cast<Eigen::Index>(k)) = iso[k].v_max;
  }

  // (6.5)-(6.7): one disjunction per control point over the cubes that hold it now.
  const std::vector<Eigen::Isometry3d> poses = chain_.linkPoses(q_v_);
  p.points.resize(points_.size());
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const rossini_core::LinkCapsule& lc = chain_.linkCapsules()[points_[i].capsule];
    const Vec3 centre = (lc.a + lc.b) / 2.0;
    TubeDisjunction& d = p.points[i];
    Vec3 x = centre;
    d.rows = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, static_cast<Eigen::Index>(chain_.dof()));
    if (lc.segment != rossini_core::LinkCapsule::kRoot) {
      x = poses[lc.segment] * centre;
      d.rows = options_.cube_horizon * chain_.pointJacobian(q_v_, lc.segment, centre).topRows<3>();
    }
    d.lower.clear();
    d.upper.clear();
    d.cube.clear();
    const auto& cubes = points_[i].tube.cubes;
    for (std::size_t j = 0; j < cubes.size(); ++j) {
      const Vec3 lo = (cubes[j].min().array() + options_.cube_margin).matrix() - x,
                 hi = (cubes[j].max().array() - options_.cube_margin).matrix() - x;
      if ((lo.array() > hi.array()).any()) continue;  // a cube smaller than twice the margin
      if (!cubes[j].contains(x)) continue;            // see the header: only the cubes that hold the point now
      d.lower.push_back(lo);
      d.upper.push_back(hi);
      d.cube.push_back(j);
    }
    if (d.cube.empty())
      return stop("control point " + std::to_string(i) + " (" + lc.link + ") is outside its tube: no cube holds it");
  }

  TubeQpSolution sol = solver_->solve(p);
  int solves = sol.qp_solves;
  bool relaxed = false;
  if (!sol.feasible) {  // the acceleration rows conflict with the hard ones: drop them (safety first)
    p.lower = vel_lo;
    p.upper = vel_hi;
    sol = solver_->solve(p);
    solves += sol.qp_solves;
    relaxed = true;
  }
  if (!sol.feasible) {
    PredictableOutput out = stop(sol.message);
    out.qp_solves = solves;
    out.iso = std::move(iso);
    out.target = p.target;
    return out;
  }

  PredictableOutput out;
  out.u = sol.u;
  out.target = p.target;
  out.acceleration_relaxed = relaxed;
  out.qp_solves = solves;
  out.complete = sol.complete;
  q_v_ += dt * sol.u;
  u_prev_ = sol.u;
  out.q_v = q_v_;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    out.cube.push_back(p.points[i].cube[sol.choice[i]]);
    out.points.push_back(pointPosition(q_v_, i));
  }
  for (const auto& row : iso) out.toward_human.push_back(row.jacobian.dot(sol.u));
  out.iso = std::move(iso);
  return out;
}

std::vector<Vec3> capsuleCentrePath(const rossini_core::KinematicChain& chain, std::size_t capsule,
                                    const std::vector<Eigen::VectorXd>& configurations) {
  if (capsule >= chain.linkCapsules().size())
    throw std::invalid_argument("capsule centre path: capsule " + std::to_string(capsule) + " is not in the chain");
  std::vector<Vec3> path;
  path.reserve(configurations.size());
  for (const Eigen::VectorXd& q : configurations) {
    const rossini_core::Capsule c = chain.capsules(q)[capsule];
    path.push_back((c.a + c.b) / 2.0);
  }
  return path;
}

std::size_t capsuleIndex(const rossini_core::KinematicChain& chain, const std::string& link) {
  for (std::size_t k = 0; k < chain.linkCapsules().size(); ++k)
    if (chain.linkCapsules()[k].link == link) return k;
  throw std::invalid_argument("link '" + link + "' has no capsule in the chain");
}

PredictablePlan makePredictablePlan(const rossini_core::KinematicChain& chain, const std::vector<Eigen::VectorXd>& path,
                                    const Eigen::VectorXd& qdd_max, const std::vector<std::size_t>& capsules,
                                    const std::vector<ObstacleBox>& obstacles, const CubeTubeOptions& tube_options,
                                    double blend, double sample_period, const Eigen::VectorXd& qd_max) {
  if (!(std::isfinite(sample_period) && sample_period > 0.0))
    throw std::invalid_argument("predictable plan: sample_period must be > 0 [s]");
  PredictablePlan plan;
  plan.trajectory = std::make_shared<const rossini_execution::TimedPath>(rossini_execution::TimedPath::compute(
      rossini_core::BlendedPath(path, blend), qd_max.size() ? qd_max : chain.velocityLimits(), qdd_max));
  std::vector<Eigen::VectorXd> samples;
  const double duration = plan.trajectory->duration();
  for (double t = 0.0; t < duration; t += sample_period) samples.push_back(plan.trajectory->position(t));
  samples.push_back(plan.trajectory->position(duration));
  for (std::size_t c : capsules) {
    CubeTubeOptions o = tube_options;
    o.clearance += chain.linkCapsules().at(c).radius;
    plan.points.push_back({c, buildCubeTube(capsuleCentrePath(chain, c, samples), obstacles, o)});
  }
  return plan;
}

PredictableInput nominalInput(const rossini_execution::TimedPath& trajectory, double t) {
  PredictableInput in;
  const double end = trajectory.duration();
  in.q_des = trajectory.position(std::min(std::max(t, 0.0), end));
  in.qd_des = t < end ? trajectory.velocity(std::max(t, 0.0)) : Eigen::VectorXd::Zero(in.q_des.size());
  return in;
}

TimeLaw timeLawFromString(const std::string& name) {
  for (TimeLaw law : {TimeLaw::Nominal, TimeLaw::Progress})
    if (name == toString(law)) return law;
  throw std::invalid_argument("unknown time law '" + name + "' (nominal or progress)");
}

const char* toString(TimeLaw law) { return law == TimeLaw::Nominal ? "nominal" : "progress"; }

void TrajectoryClock::record(const Eigen::VectorXd& qd_des, const Eigen::VectorXd& u) {
  if (law_ == TimeLaw::Nominal) return;
  if (qd_des.size() != u.size() || !qd_des.allFinite() || !u.allFinite()) {
    rate_ = 0.0;
    return;
  }
  const double nominal = qd_des.squaredNorm();
  // Below 1e-12 (|qd_des| < 1 um/s) q_des is at rest (its start and end): nothing to wait for.
  rate_ = nominal < 1e-12 ? 1.0 : std::clamp(u.dot(qd_des) / nominal, 0.0, 1.0);
}

void TrajectoryClock::advance(double dt) {
  if (std::isfinite(dt) && dt > 0.0) tau_ += dt * rate_;
}

}  // namespace rossini_mobile
