#include "rossini_core/quadratic_program.h"

extern "C" {
#include <osqp.h>
}

#include <cmath>
#include <stdexcept>
#include <vector>

namespace rossini_core {
namespace {

/// Column-compressed copy of a dense matrix (optionally upper triangle only).
struct Csc {
  std::vector<c_float> x;
  std::vector<c_int> i, p;
  csc matrix{};
  Csc(const Eigen::MatrixXd& m, bool upper) {
    p.push_back(0);
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      for (Eigen::Index r = 0; r < m.rows(); ++r) {
        if (upper && r > c) break;
        if (m(r, c) != 0.0) {
          x.push_back(m(r, c));
          i.push_back(static_cast<c_int>(r));
        }
      }
      p.push_back(static_cast<c_int>(x.size()));
    }
    matrix.m = static_cast<c_int>(m.rows());
    matrix.n = static_cast<c_int>(m.cols());
    matrix.nzmax = static_cast<c_int>(x.size());
    matrix.x = x.data();
    matrix.i = i.data();
    matrix.p = p.data();
    matrix.nz = -1;
  }
};

c_float clampInf(double v) { return std::isinf(v) ? (v > 0 ? OSQP_INFTY : -OSQP_INFTY) : v; }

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

QpResult solveQuadraticProgram(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                               const Eigen::VectorXd& l, const Eigen::VectorXd& u, const QpSettings& settings) {
  const Eigen::Index n = q.size(), m = l.size();
  if (P.rows() != n || P.cols() != n) throw std::invalid_argument("QP: P must be n x n with n = size of q");
  if (A.cols() != n || A.rows() != m || u.size() != m)
    throw std::invalid_argument("QP: A must be m x n, l and u of size m");
  if (!P.allFinite() || !q.allFinite() || !A.allFinite()) throw std::invalid_argument("QP: P, q and A must be finite");
  for (Eigen::Index k = 0; k < m; ++k) {
    if (std::isnan(l(k)) || std::isnan(u(k))) throw std::invalid_argument("QP: NaN bound in row " + std::to_string(k));
    if (l(k) > u(k)) throw std::invalid_argument("QP: l > u in row " + std::to_string(k));
  }

  Csc p_csc(P, true), a_csc(A, false);
  std::vector<c_float> qv(q.data(), q.data() + n), lv(m), uv(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    lv[static_cast<std::size_t>(k)] = clampInf(l(k));
    uv[static_cast<std::size_t>(k)] = clampInf(u(k));
  }
  OSQPData data{};
  data.n = static_cast<c_int>(n);
  data.m = static_cast<c_int>(m);
  data.P = &p_csc.matrix;
  data.A = &a_csc.matrix;
  data.q = qv.data();
  data.l = lv.data();
  data.u = uv.data();

  OSQPSettings s{};
  osqp_set_default_settings(&s);
  s.verbose = 0;
  s.eps_abs = settings.eps_abs;
  s.eps_rel = settings.eps_rel;
  s.max_iter = settings.max_iterations;
  s.polish = settings.polish ? 1 : 0;
  s.time_limit = settings.time_limit_seconds;

  QpResult result;
  OSQPWorkspace* work = nullptr;
  const c_int setup = osqp_setup(&work, &data, &s);
  if (setup != 0 || !work) {
    result.status = QpResult::Status::Error;
    result.message = "osqp_setup failed with code " + std::to_string(setup) + " (is P positive semidefinite?)";
    if (work) osqp_cleanup(work);
    return result;
  }
  osqp_solve(work);
  const c_int st = work->info->status_val;
  switch (st) {
    case OSQP_SOLVED: result.status = QpResult::Status::Solved; break;
    case OSQP_SOLVED_INACCURATE: result.status = QpResult::Status::SolvedInaccurate; break;
    case OSQP_PRIMAL_INFEASIBLE:
    case OSQP_PRIMAL_INFEASIBLE_INACCURATE: result.status = QpResult::Status::Infeasible; break;
    case OSQP_MAX_ITER_REACHED:
    case OSQP_TIME_LIMIT_REACHED: result.status = QpResult::Status::MaxIterations; break;
    default: result.status = QpResult::Status::Error; break;
  }
  result.message = work->info->status;
  result.iterations = static_cast<int>(work->info->iter);
  if (result.ok()) {
    result.x = Eigen::Map<const Eigen::VectorXd>(work->solution->x, n);
    result.objective = work->info->obj_val;
  }
  osqp_cleanup(work);
  return result;
}

}  // namespace rossini_core
