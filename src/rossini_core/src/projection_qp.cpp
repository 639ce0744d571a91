#include "rossini_core/projection_qp.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rossini_core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// A primal direction shorter than this (rows are unit vectors) means the new row is in the span of the active ones.
constexpr double kZeroDirection = 1e-12;
/// A dual direction entry at most this is not positive (no ratio test on it).
constexpr double kZeroDual = 1e-12;

/// One side of a row as n^T x >= b with |n| = 1.
struct Side {
  Eigen::VectorXd normal;
  double bound;
  Eigen::Index row;
  double sign;  ///< +1 for the lower bound, -1 for the upper one
};

}  // namespace

QpResult solveProjectionQp(const Eigen::VectorXd& target, const Eigen::MatrixXd& A, const Eigen::VectorXd& lower,
                           const Eigen::VectorXd& upper, int max_iterations, double feasibility_tolerance) {
  const Eigen::Index n = target.size(), m = A.rows();
  if (A.cols() != n || lower.size() != m || upper.size() != m)
    throw std::invalid_argument("projection QP: A must be " + std::to_string(m) + " x " + std::to_string(n) +
                                " with one lower and one upper bound per row");
  if (!target.allFinite() || !A.allFinite() || lower.hasNaN() || upper.hasNaN())
    throw std::invalid_argument("projection QP: non-finite target or A, or a NaN bound");
  for (Eigen::Index i = 0; i < m; ++i)
    if (lower(i) > upper(i))
      throw std::invalid_argument("projection QP: row " + std::to_string(i) + " has its lower bound above the upper");

  QpResult result;
  result.y = Eigen::VectorXd::Zero(m);
  std::vector<Side> sides;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double norm = A.row(i).norm();
    if (norm == 0.0) {
      if (lower(i) > 0.0 || upper(i) < 0.0) {
        result.status = QpResult::Status::Infeasible;
        result.message = "row " + std::to_string(i) + " is zero and its bounds exclude 0";
        return result;
      }
      continue;
    }
    if (std::isfinite(lower(i))) sides.push_back({A.row(i).transpose() / norm, lower(i) / norm, i, 1.0});
    if (std::isfinite(upper(i))) sides.push_back({-A.row(i).transpose() / norm, -upper(i) / norm, i, -1.0});
  }
  const int cap = max_iterations > 0 ? max_iterations : 10 * static_cast<int>(sides.size() + n) + 10;

  Eigen::VectorXd x = target;
  std::vector<std::size_t> active;  // indices into sides
  std::vector<double> multiplier;   // of the active sides, >= 0
  std::vector<bool> is_active(sides.size(), false);
  int iterations = 0;

  for (;;) {
    // Step 1: the most violated side; none: x is optimal.
    std::size_t p = sides.size();
    double worst = -feasibility_tolerance;
    for (std::size_t k = 0; k < sides.size(); ++k) {
      if (is_active[k]) continue;
      const double s = sides[k].normal.dot(x) - sides[k].bound;
      if (s < worst) {
        worst = s;
        p = k;
      }
    }
    if (p == sides.size()) break;

    double u_p = 0.0;
    for (;;) {  // Step 2: move toward satisfying side p.
      if (++iterations > cap) {
        result.status = QpResult::Status::Error;
        result.message = "projection QP: no optimum after " + std::to_string(cap) + " active-set changes";
        return result;
      }
      const Eigen::Index q = static_cast<Eigen::Index>(active.size());
      const Eigen::VectorXd& np = sides[p].normal;
      Eigen::VectorXd z = np;  // primal direction: np's part orthogonal to the active normals
      Eigen::VectorXd r;       // dual direction: np's coordinates on the active normals
      if (q > 0) {
        Eigen::MatrixXd N(n, q);
        for (Eigen::Index j = 0; j < q; ++j) N.col(j) = sides[active[static_cast<std::size_t>(j)]].normal;
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(N);
        const Eigen::MatrixXd Q = qr.householderQ();
        const Eigen::MatrixXd R = qr.matrixQR().topLeftCorner(q, q).triangularView<Eigen::Upper>();
        for (Eigen::Index j = 0; j < q; ++j)
          if (std::abs(R(j, j)) < kZeroDirection) {
            result.status = QpResult::Status::Error;
            result.message = "projection QP: the active rows became linearly dependent";
            return result;
          }
        const Eigen::VectorXd d = Q.transpose() * np;
        z = Q.rightCols(n - q) * d.tail(n - q);
        r = R.triangularView<Eigen::Upper>().solve(d.head(q));
      }
      // The largest dual step that keeps every active multiplier >= 0, and which side it drops.
      double t1 = kInf;
      Eigen::Index drop = -1;
      for (Eigen::Index j = 0; j < q; ++j)
        if (r(j) > kZeroDual && multiplier[static_cast<std::size_t>(j)] / r(j) < t1) {
          t1 = multiplier[static_cast<std::size_t>(j)] / r(j);
          drop = j;
        }
      // The full primal step that makes side p hold with equality.
      const double s_p = np.dot(x) - sides[p].bound;
      const double t2 = z.norm() > kZeroDirection ? -s_p / z.dot(np) : kInf;
      if (std::isinf(t1) && std::isinf(t2)) {
        result.status = QpResult::Status::Infeasible;
        result.message = "projection QP: row " + std::to_string(sides[p].row) + " (" +
                         (sides[p].sign > 0 ? "lower" : "upper") + " bound) cannot hold with the active rows";
        return result;
      }
      const double t = std::min(t1, t2);
      if (!std::isinf(t2)) x += t * z;
      for (Eigen::Index j = 0; j < q; ++j) multiplier[static_cast<std::size_t>(j)] -= t * r(j);
      u_p += t;
      if (t2 <= t1) {  // full step: p joins the active set
        active.push_back(p);
        multiplier.push_back(u_p);
        is_active[p] = true;
        break;
      }
      // partial step: drop the side whose multiplier reached 0, then try p again
      is_active[active[static_cast<std::size_t>(drop)]] = false;
      active.erase(active.begin() + drop);
      multiplier.erase(multiplier.begin() + drop);
    }
  }

  // KKT check: stationarity x - target = sum u_k n_k, the active sides tight, every side held.
  Eigen::VectorXd stationarity = x - target;
  for (std::size_t j = 0; j < active.size(); ++j) {
    const Side& s = sides[active[j]];
    stationarity -= multiplier[j] * s.normal;
    if (multiplier[j] < -kZeroDual || std::abs(s.normal.dot(x) - s.bound) > 1e3 * feasibility_tolerance) {
      result.status = QpResult::Status::Error;
      result.message = "projection QP: an active row is not tight or has a negative multiplier";
      return result;
    }
    // OSQP's sign: y = -2 u on a lower bound, +2 u on an upper one, in A's (unnormalised) row scale.
    result.y(s.row) += -2.0 * s.sign * multiplier[j] / A.row(s.row).norm();
  }
  if (stationarity.norm() > 1e-8 * (1.0 + target.norm())) {
    result.status = QpResult::Status::Error;
    result.message = "projection QP: stationarity residual " + std::to_string(stationarity.norm());
    return result;
  }
  result.status = QpResult::Status::Solved;
  result.x = x;
  result.objective = (x - target).squaredNorm();
  result.iterations = iterations;
  return result;
}

}  // namespace rossini_core
