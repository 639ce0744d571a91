#include "rossini_core/quadratic_program.h"

extern "C" {
#include <osqp.h>
}

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rossini_core {
namespace {

c_float clampInf(double v) { return std::isinf(v) ? (v > 0 ? OSQP_INFTY : -OSQP_INFTY) : v; }

/// Column-compressed storage of a fixed pattern (optionally its upper triangle only); load() refills its values.
struct Csc {
  std::vector<c_float> x;
  std::vector<c_int> i, p;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> entries;  ///< (row, column) of x[k]
  Eigen::Index rows = 0, cols = 0;
  bool upper = false;
  csc matrix{};

  Csc(const QpWorkspace::Pattern& pattern, bool upper_only)
      : rows(pattern.rows()), cols(pattern.cols()), upper(upper_only) {
    p.push_back(0);
    for (Eigen::Index c = 0; c < cols; ++c) {
      for (Eigen::Index r = 0; r < rows && !(upper && r > c); ++r) {
        if (!pattern(r, c)) continue;
        entries.emplace_back(r, c);
        i.push_back(static_cast<c_int>(r));
      }
      p.push_back(static_cast<c_int>(entries.size()));
    }
    x.assign(entries.size(), 0.0);
    matrix.m = static_cast<c_int>(rows);
    matrix.n = static_cast<c_int>(cols);
    matrix.nzmax = static_cast<c_int>(x.size());
    matrix.x = x.data();
    matrix.i = i.data();
    matrix.p = p.data();
    matrix.nz = -1;
  }

  /// Copies m's values at the pattern into x; returns whether any changed. Throws naming an entry outside it.
  bool load(const Eigen::MatrixXd& m, const char* name, const QpWorkspace::Pattern& pattern) {
    for (Eigen::Index c = 0; c < cols; ++c)
      for (Eigen::Index r = 0; r < rows && !(upper && r > c); ++r)
        if (m(r, c) != 0.0 && !pattern(r, c))
          throw std::invalid_argument(std::string("QP: ") + name + "(" + std::to_string(r) + ", " + std::to_string(c) +
                                      ") is non-zero outside the workspace's sparsity pattern");
    bool changed = false;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const double v = m(entries[k].first, entries[k].second);
      changed = changed || v != x[k];
      x[k] = v;
    }
    return changed;
  }
};

void checkProblem(Eigen::Index n, Eigen::Index m, const Eigen::MatrixXd& P, const Eigen::VectorXd& q,
                  const Eigen::MatrixXd& A, const Eigen::VectorXd& l, const Eigen::VectorXd& u) {
  if (q.size() != n || P.rows() != n || P.cols() != n)
    throw std::invalid_argument("QP: P must be n x n with n = size of q");
  if (A.cols() != n || A.rows() != m || l.size() != m || u.size() != m)
    throw std::invalid_argument("QP: A must be m x n, l and u of size m");
  if (!P.allFinite() || !q.allFinite() || !A.allFinite()) throw std::invalid_argument("QP: P, q and A must be finite");
  for (Eigen::Index k = 0; k < m; ++k) {
    if (std::isnan(l(k)) || std::isnan(u(k))) throw std::invalid_argument("QP: NaN bound in row " + std::to_string(k));
    if (l(k) > u(k)) throw std::invalid_argument("QP: l > u in row " + std::to_string(k));
  }
}

}  // namespace

const char* toString(QpResult::Status status) {
  switch (status) {
    case QpResult::Status::Solved: return "solved";
    case QpResult::Status::SolvedInaccurate: return "solved_inaccurate";
    case QpResult::Status::Infeasible: return "infeasible";
    case QpResult::Status::MaxIterations: return "max_iterations";
    case QpResult::Status::Error: return "error";
  }
  return "unknown";
}

struct QpWorkspace::Impl {
  Pattern p_pattern, a_pattern;
  QpSettings settings;
  Csc p_csc, a_csc;
  std::vector<c_float> q, l, u;
  OSQPData data{};
  OSQPWorkspace* work = nullptr;

  Impl(const Pattern& pp, const Pattern& ap, const QpSettings& s)
      : p_pattern(pp), a_pattern(ap), settings(s), p_csc(pp, true), a_csc(ap, false) {}
  ~Impl() { clear(); }
  void clear() {
    if (work) osqp_cleanup(work);
    work = nullptr;
  }
  Eigen::Index n() const { return p_pattern.cols(); }
  Eigen::Index m() const { return a_pattern.rows(); }
};

QpWorkspace::QpWorkspace(const Pattern& p_pattern, const Pattern& a_pattern, const QpSettings& settings) {
  if (p_pattern.rows() != p_pattern.cols() || a_pattern.cols() != p_pattern.cols())
    throw std::invalid_argument("QP workspace: P's pattern must be n x n and A's m x n");
  impl_ = std::make_unique<Impl>(p_pattern, a_pattern, settings);
}

QpWorkspace::~QpWorkspace() = default;

void QpWorkspace::reset() { impl_->clear(); }

QpResult QpWorkspace::solve(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                            const Eigen::VectorXd& l, const Eigen::VectorXd& u) {
  Impl& w = *impl_;
  const Eigen::Index n = w.n(), m = w.m();
  checkProblem(n, m, P, q, A, l, u);
  const bool p_changed = w.p_csc.load(P, "P", w.p_pattern);
  const bool a_changed = w.a_csc.load(A, "A", w.a_pattern);
  w.q.assign(q.data(), q.data() + n);
  w.l.resize(static_cast<std::size_t>(m));
  w.u.resize(static_cast<std::size_t>(m));
  for (Eigen::Index k = 0; k < m; ++k) {
    w.l[static_cast<std::size_t>(k)] = clampInf(l(k));
    w.u[static_cast<std::size_t>(k)] = clampInf(u(k));
  }

  QpResult result;
  c_int code = 0;
  if (!w.work) {
    w.data.n = static_cast<c_int>(n);
    w.data.m = static_cast<c_int>(m);
    w.data.P = &w.p_csc.matrix;
    w.data.A = &w.a_csc.matrix;
    w.data.q = w.q.data();
    w.data.l = w.l.data();
    w.data.u = w.u.data();
    OSQPSettings s{};
    osqp_set_default_settings(&s);
    s.verbose = 0;
    s.eps_abs = w.settings.eps_abs;
    s.eps_rel = w.settings.eps_rel;
    s.max_iter = w.settings.max_iterations;
    s.polish = w.settings.polish ? 1 : 0;
    s.time_limit = w.settings.time_limit_seconds;
    // OSQP's default (0) times its setup to decide when to adapt rho, so the same problem took 33.4 or 33.9 mean
    // iterations in two runs: a fixed interval makes every solve repeatable.
    s.adaptive_rho_interval = 25;
    code = osqp_setup(&w.work, &w.data, &s);
    if (code != 0 || !w.work) {
      w.clear();
      result.message = "osqp_setup failed with code " + std::to_string(code) + " (is P positive semidefinite?)";
      return result;
    }
  } else {
    // Values only: the patterns, and so the symbolic factorisation, stay those of the first solve.
    if (p_changed && a_changed)
      code = osqp_update_P_A(w.work, w.p_csc.x.data(), OSQP_NULL, static_cast<c_int>(w.p_csc.x.size()),
                             w.a_csc.x.data(), OSQP_NULL, static_cast<c_int>(w.a_csc.x.size()));
    else if (p_changed)
      code = osqp_update_P(w.work, w.p_csc.x.data(), OSQP_NULL, static_cast<c_int>(w.p_csc.x.size()));
    else if (a_changed)
      code = osqp_update_A(w.work, w.a_csc.x.data(), OSQP_NULL, static_cast<c_int>(w.a_csc.x.size()));
    if (code == 0) code = osqp_update_lin_cost(w.work, w.q.data());
    if (code == 0) code = osqp_update_bounds(w.work, w.l.data(), w.u.data());
    if (code != 0) {
      w.clear();
      result.message = "OSQP update failed with code " + std::to_string(code);
      return result;
    }
  }
  osqp_solve(w.work);
  switch (w.work->info->status_val) {
    case OSQP_SOLVED: result.status = QpResult::Status::Solved; break;
    case OSQP_SOLVED_INACCURATE: result.status = QpResult::Status::SolvedInaccurate; break;
    case OSQP_PRIMAL_INFEASIBLE:
    case OSQP_PRIMAL_INFEASIBLE_INACCURATE: result.status = QpResult::Status::Infeasible; break;
    case OSQP_MAX_ITER_REACHED:
    case OSQP_TIME_LIMIT_REACHED: result.status = QpResult::Status::MaxIterations; break;
    default: result.status = QpResult::Status::Error; break;
  }
  result.message = w.work->info->status;
  result.iterations = static_cast<int>(w.work->info->iter);
  if (result.ok()) {
    result.x = Eigen::Map<const Eigen::VectorXd>(w.work->solution->x, n);
    result.y = Eigen::Map<const Eigen::VectorXd>(w.work->solution->y, m);
    result.objective = w.work->info->obj_val;
  } else {
    w.clear();  // an infeasible or unfinished iterate is no start for the next cycle
  }
  return result;
}

QpResult solveQuadraticProgram(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                               const Eigen::VectorXd& l, const Eigen::VectorXd& u, const QpSettings& settings) {
  checkProblem(q.size(), l.size(), P, q, A, l, u);
  QpWorkspace workspace(P.array() != 0.0, A.array() != 0.0, settings);
  return workspace.solve(P, q, A, l, u);
}

}  // namespace rossini_core
