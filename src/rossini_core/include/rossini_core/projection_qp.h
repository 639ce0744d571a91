/// @file projection_qp.h
/// The Euclidean projection onto a polytope, solved exactly by a dense dual active-set method:
///   min ||x - target||^2   s.t.  lower <= A x <= upper.
/// For small problems (tens of variables and rows) whose optimum may sit on a degenerate vertex, where OSQP's ADMM
/// needs thousands of iterations for a tight tolerance: the tree nodes of the predictable planner's problem (6.10).
#pragma once

#include "rossini_core/quadratic_program.h"

#include <Eigen/Core>

namespace rossini_core {

/// Goldfarb and Idnani's dual active-set method (Math. Programming 27, 1983) with the Hessian 2 I: start at the
/// unconstrained optimum x = target, add the most violated constraint, drop those whose multiplier would turn
/// negative, until every row holds. Rows are normalised, so `feasibility_tolerance` is a distance in x's space.
///
/// Returns Status::Solved with x, y (OSQP's convention: 2 (x - target) + A^T y = 0, y < 0 at a lower bound, > 0 at
/// an upper one), objective = ||x - target||^2 and the number of active-set changes as `iterations`, after checking
/// the result's KKT conditions; Status::Infeasible when a violated row lies in the span of active rows that
/// cannot be relaxed; Status::Error (naming why) when it ran past `max_iterations` (0: 10 (rows + variables)) or the
/// KKT check failed: the caller may fall back to OSQP. Throws std::invalid_argument for inconsistent dimensions,
/// non-finite target or A, NaN bounds, or a lower bound above its upper one.
QpResult solveProjectionQp(const Eigen::VectorXd& target, const Eigen::MatrixXd& A, const Eigen::VectorXd& lower,
                           const Eigen::VectorXd& upper, int max_iterations = 0, double feasibility_tolerance = 1e-10);

}  // namespace rossini_core
