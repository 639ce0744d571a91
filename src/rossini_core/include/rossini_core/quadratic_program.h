/// @file quadratic_program.h
/// Convex quadratic programs solved with OSQP (fetched at setup time, linked static):
///   min 1/2 x^T P x + q^T x   s.t.  l <= A x <= u.
/// Used by the predictable planner's refinement (section 6.1) and the CBF controller (section 6.2).
#pragma once

#include <Eigen/Core>

#include <memory>
#include <string>

namespace rossini_core {

struct QpSettings {
  double eps_abs = 1e-6;
  double eps_rel = 1e-6;
  int max_iterations = 10000;
  double time_limit_seconds = 0.0;  ///< 0 = none
  bool polish = true;
};

struct QpResult {
  enum class Status { Solved, SolvedInaccurate, Infeasible, MaxIterations, Error };
  Status status = Status::Error;
  Eigen::VectorXd x;
  /// Multipliers of l <= A x <= u (OSQP's sign: y_i < 0 where row i is at its lower bound, > 0 at its upper
  /// bound, 0 where it is inactive), so that P x + q + A^T y = 0 at the optimum.
  Eigen::VectorXd y;
  double objective = 0.0;
  int iterations = 0;
  std::string message;
  bool ok() const { return status == Status::Solved || status == Status::SolvedInaccurate; }
};

/// Solves the QP. P must be symmetric positive semidefinite (only its upper triangle is used).
/// Throws std::invalid_argument for inconsistent dimensions or non-finite data (infinite bounds are allowed).
QpResult solveQuadraticProgram(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A,
                               const Eigen::VectorXd& l, const Eigen::VectorXd& u, const QpSettings& settings = {});

const char* toString(QpResult::Status status);

/// A QP of fixed dimensions and sparsity solved again and again, one control cycle each (the CBF controller
/// of section 6.2 at 500 Hz): OSQP's workspace and the KKT factorisation are set up once, and each solve()
/// updates the values in place and starts from the previous solution (warm start).
/// The sparsity patterns are given once: entries outside them must be zero in every solve (an entry inside
/// may be zero in some solves). Not thread-safe.
class QpWorkspace {
 public:
  using Pattern = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>;
  /// n variables, P's pattern n x n (its upper triangle is used), A's pattern m x n. Throws
  /// std::invalid_argument for inconsistent dimensions.
  QpWorkspace(const Pattern& p_pattern, const Pattern& a_pattern, const QpSettings& settings = {});
  ~QpWorkspace();
  QpWorkspace(const QpWorkspace&) = delete;
  QpWorkspace& operator=(const QpWorkspace&) = delete;

  /// Solves with these values; the same checks as solveQuadraticProgram(), and std::invalid_argument naming the
  /// entry when a non-zero lies outside the pattern.
  QpResult solve(const Eigen::MatrixXd& P, const Eigen::VectorXd& q, const Eigen::MatrixXd& A, const Eigen::VectorXd& l,
                 const Eigen::VectorXd& u);

  /// Forgets the previous solution: the next solve() starts cold (e.g. after the controller was off).
  void reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rossini_core
