#include "rossini_core/linear_program.h"
#include "rossini_core/projection_qp.h"
#include "rossini_core/quadratic_program.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

using rossini_core::LinearProgram;

TEST(LinearProgram, SolvesASmallLp) {
  // max 3x + 2y  s.t. x + y <= 4, x + 3y <= 6, x <= 3  -> x = 3, y = 1, objective 11
  LinearProgram lp(LinearProgram::Sense::Maximize);
  const auto x = lp.addVariable(0, LinearProgram::kInf, 3);
  const auto y = lp.addVariable(0, LinearProgram::kInf, 2);
  lp.addConstraint({{x, 1}, {y, 1}}, -LinearProgram::kInf, 4);
  lp.addConstraint({{x, 1}, {y, 3}}, -LinearProgram::kInf, 6);
  lp.addConstraint({{x, 1}}, -LinearProgram::kInf, 3);
  const auto r = lp.solve();
  ASSERT_EQ(r.status, LinearProgram::Status::Optimal);
  EXPECT_NEAR(r.objective, 11.0, 1e-9);
  EXPECT_NEAR(r.x[x], 3.0, 1e-9);
  EXPECT_NEAR(r.x[y], 1.0, 1e-9);
}

TEST(LinearProgram, SolvesAKnapsackMip) {
  // values 10, 13, 7, 8; weights 5, 7, 4, 3; capacity 10 -> items 0 and 2? (w 9, v 17) vs 1 and 3 (w 10, v 21)
  LinearProgram lp(LinearProgram::Sense::Maximize);
  const double v[] = {10, 13, 7, 8}, w[] = {5, 7, 4, 3};
  std::vector<std::pair<std::size_t, double>> cap;
  for (int i = 0; i < 4; ++i) cap.emplace_back(lp.addVariable(0, 1, v[i], true), w[i]);
  lp.addConstraint(cap, -LinearProgram::kInf, 10);
  const auto r = lp.solve(5.0);
  ASSERT_EQ(r.status, LinearProgram::Status::Optimal);
  EXPECT_NEAR(r.objective, 21.0, 1e-9);
  EXPECT_NEAR(r.x[1], 1.0, 1e-9);
  EXPECT_NEAR(r.x[3], 1.0, 1e-9);
}

TEST(LinearProgram, ReportsInfeasibleAndRejectsBadInput) {
  LinearProgram lp;
  const auto x = lp.addVariable(0, 1, 1, true);
  lp.addConstraint({{x, 1}}, 2, LinearProgram::kInf, "x_at_least_2");
  EXPECT_EQ(lp.solve().status, LinearProgram::Status::Infeasible);
  LinearProgram lp2(LinearProgram::Sense::Maximize);
  lp2.addVariable(0, LinearProgram::kInf, 1);
  EXPECT_EQ(lp2.solve().status, LinearProgram::Status::Unbounded);
  EXPECT_THROW(lp2.addConstraint({{0, 1}}, 1, 0.5), std::invalid_argument);  // lb > ub
  EXPECT_EQ(lp2.constraintCount(), 0u);
}

TEST(LinearProgram, InvalidArgumentsThrow) {
  LinearProgram lp;
  EXPECT_THROW(lp.addVariable(1, 0, 1), std::invalid_argument);
  EXPECT_THROW(lp.addVariable(0, 1, std::nan("")), std::invalid_argument);
  EXPECT_THROW(lp.addConstraint({{3, 1.0}}, 0, 1), std::invalid_argument);
}

TEST(QuadraticProgram, SolvesTheOsqpDemoProblem) {
  // OSQP's documented demo: P = [[4,1],[1,2]], q = [1,1], A = [[1,1],[1,0],[0,1]], l = [1,0,0], u = [1,.7,.7]
  // solution x = [0.3, 0.7], objective 1.88
  Eigen::MatrixXd P(2, 2), A(3, 2);
  P << 4, 1, 1, 2;
  A << 1, 1, 1, 0, 0, 1;
  Eigen::VectorXd q(2), l(3), u(3);
  q << 1, 1;
  l << 1, 0, 0;
  u << 1, 0.7, 0.7;
  const auto r = rossini_core::solveQuadraticProgram(P, q, A, l, u);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.x(0), 0.3, 1e-4);
  EXPECT_NEAR(r.x(1), 0.7, 1e-4);
  EXPECT_NEAR(r.objective, 1.88, 1e-3);
}

TEST(QuadraticProgram, DetectsInfeasibilityAndBadDimensions) {
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(1, 1), A(2, 1);
  A << 1, 1;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(1), l(2), u(2);
  const double inf = std::numeric_limits<double>::infinity();
  l << 1, -inf;
  u << inf, -1;  // x >= 1 and x <= -1
  const auto r = rossini_core::solveQuadraticProgram(P, q, A, l, u);
  EXPECT_EQ(r.status, rossini_core::QpResult::Status::Infeasible);
  EXPECT_THROW(rossini_core::solveQuadraticProgram(P, Eigen::VectorXd::Zero(2), A, l, u), std::invalid_argument);
}

namespace {

/// A random strictly convex QP of 6 variables and 8 rows with the fixed pattern of QpWorkspaceTest: box rows
/// on every variable and two dense rows, some bounds infinite.
struct RandomQp {
  Eigen::MatrixXd P, A;
  Eigen::VectorXd q, l, u;
};

RandomQp randomQp(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  RandomQp p;
  Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(6, 6, [&]() { return U(rng); });
  p.P = M.transpose() * M + 0.5 * Eigen::MatrixXd::Identity(6, 6);
  p.q = scale * Eigen::VectorXd::NullaryExpr(6, [&]() { return U(rng); });
  p.A = Eigen::MatrixXd::Zero(8, 6);
  p.A.topRows(6).setIdentity();
  p.A.bottomRows(2) = Eigen::MatrixXd::NullaryExpr(2, 6, [&]() { return U(rng); });
  p.l = Eigen::VectorXd::Constant(8, -0.6);
  p.u = Eigen::VectorXd::Constant(8, 0.6);
  p.l(6) = -std::numeric_limits<double>::infinity();
  p.u(7) = 0.1 * U(rng);
  return p;
}

/// Largest violation of the KKT conditions of min 1/2 x'Px + q'x s.t. l <= Ax <= u at (x, y).
double kktResidual(const RandomQp& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  double r = (p.P * x + p.q + p.A.transpose() * y).cwiseAbs().maxCoeff();
  const Eigen::VectorXd ax = p.A * x;
  for (Eigen::Index i = 0; i < ax.size(); ++i) {
    r = std::max({r, p.l(i) - ax(i), ax(i) - p.u(i)});
    if (y(i) < 0) r = std::max(r, std::abs(y(i)) * std::min(1.0, std::abs(ax(i) - p.l(i))));  // y < 0 only at l
    if (y(i) > 0) r = std::max(r, y(i) * std::min(1.0, std::abs(ax(i) - p.u(i))));            // y > 0 only at u
  }
  return r;
}

}  // namespace

TEST(QpWorkspace, RepeatedSolvesMatchTheOneShotSolveAndSatisfyKkt) {
  std::mt19937 rng(7);
  RandomQp first = randomQp(rng, 1.0);
  rossini_core::QpWorkspace workspace(first.P.array() != 0.0, first.A.array() != 0.0);
  for (int k = 0; k < 50; ++k) {
    const RandomQp p = randomQp(rng, 1.0 + k % 3);
    const auto warm = workspace.solve(p.P, p.q, p.A, p.l, p.u);
    const auto cold = rossini_core::solveQuadraticProgram(p.P, p.q, p.A, p.l, p.u);
    ASSERT_TRUE(warm.ok()) << k << ": " << warm.message;
    ASSERT_TRUE(cold.ok()) << k << ": " << cold.message;
    EXPECT_LT((warm.x - cold.x).cwiseAbs().maxCoeff(), 1e-4) << k;
    EXPECT_LT(kktResidual(p, warm.x, warm.y), 1e-4) << k;
  }
}

TEST(QpWorkspace, WarmStartTakesFewerIterationsOnSlowlyChangingProblems) {
  std::mt19937 rng(11);
  RandomQp p = randomQp(rng, 1.0);
  rossini_core::QpSettings no_polish;
  no_polish.polish = false;
  rossini_core::QpWorkspace workspace(p.P.array() != 0.0, p.A.array() != 0.0, no_polish);
  long warm_iterations = 0, cold_iterations = 0;
  for (int k = 0; k < 100; ++k) {
    p.q(0) += 0.01;  // a control cycle: the data move a little
    p.A(7, 1) += 0.005;
    const auto warm = workspace.solve(p.P, p.q, p.A, p.l, p.u);
    const auto cold = rossini_core::solveQuadraticProgram(p.P, p.q, p.A, p.l, p.u, no_polish);
    ASSERT_TRUE(warm.ok() && cold.ok()) << k;
    if (k > 0) {
      warm_iterations += warm.iterations;
      cold_iterations += cold.iterations;
    }
  }
  EXPECT_LT(warm_iterations, cold_iterations);
}

TEST(QpWorkspace, RefusesValuesOutsideThePatternAndRecoversAfterInfeasibility) {
  std::mt19937 rng(3);
  RandomQp p = randomQp(rng, 1.0);
  rossini_core::QpWorkspace workspace(p.P.array() != 0.0, p.A.array() != 0.0);
  ASSERT_TRUE(workspace.solve(p.P, p.q, p.A, p.l, p.u).ok());
  Eigen::MatrixXd A = p.A;
  A(0, 3) = 1.0;  // the box row of x0 has no x3 entry in the pattern
  try {
    workspace.solve(p.P, p.q, A, p.l, p.u);
    FAIL() << "a value outside the pattern was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("A(0, 3)"), std::string::npos) << e.what();
  }
  Eigen::VectorXd l = p.l, u = p.u;
  l(6) = 1e3;  // a dense row of entries |a| <= 1 cannot reach 1e3 inside the boxes |x| <= 0.6
  u(6) = 1e3;
  EXPECT_EQ(workspace.solve(p.P, p.q, p.A, l, u).status, rossini_core::QpResult::Status::Infeasible);
  const auto again = workspace.solve(p.P, p.q, p.A, p.l, p.u);
  ASSERT_TRUE(again.ok()) << again.message;
  EXPECT_LT(kktResidual(p, again.x, again.y), 1e-4);
}

namespace {

/// A projection problem min |x - t|^2, l <= A x <= u around a feasible point x0; with `degenerate`, many rows pass
/// through x0 with a bound there (a point on the faces of its cubes, an ISO row at 0: the predictable planner's nodes).
struct Projection {
  Eigen::VectorXd target, x0;
  Eigen::MatrixXd A;
  Eigen::VectorXd l, u;
};

Projection randomProjection(std::mt19937& rng, bool degenerate) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_int_distribution<int> N(2, 12), M(1, 30);
  Projection p;
  const int n = N(rng), m = M(rng);
  p.x0 = Eigen::VectorXd::NullaryExpr(n, [&]() { return 0.1 * U(rng); });
  p.target = Eigen::VectorXd::NullaryExpr(n, [&]() { return 2.0 * U(rng); });
  p.A = Eigen::MatrixXd::NullaryExpr(m, n, [&]() { return U(rng); });
  for (int i = 0; i < m; ++i) p.A.row(i) *= std::pow(10.0, -3.0 * (U(rng) + 1.0) / 2.0);  // norms 1e-3 .. 1
  if (degenerate && m > 3) p.A.row(m - 1) = p.A.row(0) + p.A.row(1);                      // a dependent row
  const Eigen::VectorXd ax = p.A * p.x0;
  p.l.resize(m);
  p.u.resize(m);
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < m; ++i) {
    const double w = std::abs(U(rng)) * p.A.row(i).norm();
    const int kind = static_cast<int>((U(rng) + 1.0) * 2.0);  // 0..3
    const bool tight = degenerate && U(rng) > -0.2;
    p.l(i) = kind == 0 ? -inf : ax(i) - (tight ? 0.0 : w);
    p.u(i) = kind == 1 ? inf : ax(i) + (tight && kind != 2 ? 0.0 : w);
    if (p.l(i) > p.u(i)) std::swap(p.l(i), p.u(i));
  }
  return p;
}

double maxViolation(const Projection& p, const Eigen::VectorXd& x) {
  const Eigen::VectorXd ax = p.A * x;
  double v = 0.0;
  for (Eigen::Index i = 0; i < ax.size(); ++i) v = std::max({v, p.l(i) - ax(i), ax(i) - p.u(i)});
  return v;
}

}  // namespace

TEST(ProjectionQp, MatchesOsqpAndSatisfiesKktOnRandomAndDegenerateProblems) {
  std::mt19937 rng(2026);
  rossini_core::QpSettings tight;
  tight.eps_abs = tight.eps_rel = 1e-9;
  tight.max_iterations = 200000;
  int osqp_slower = 0, osqp_failed = 0;
  for (int k = 0; k < 400; ++k) {
    const Projection p = randomProjection(rng, k % 2 == 1);
    const Eigen::Index n = p.target.size();
    const auto exact = rossini_core::solveProjectionQp(p.target, p.A, p.l, p.u);
    ASSERT_EQ(exact.status, rossini_core::QpResult::Status::Solved) << k << ": " << exact.message;
    EXPECT_LE(maxViolation(p, exact.x), 1e-9) << k;
    // KKT with OSQP's sign convention, checked here independently of the solver's own check
    const Eigen::VectorXd grad = 2.0 * (exact.x - p.target) + p.A.transpose() * exact.y;
    EXPECT_LT(grad.cwiseAbs().maxCoeff(), 1e-7) << k;
    const Eigen::VectorXd ax = p.A * exact.x;
    for (Eigen::Index i = 0; i < ax.size(); ++i) {
      if (exact.y(i) < -1e-12) {
        EXPECT_NEAR(ax(i), p.l(i), 1e-8) << k << " row " << i;
      }
      if (exact.y(i) > 1e-12) {
        EXPECT_NEAR(ax(i), p.u(i), 1e-8) << k << " row " << i;
      }
    }
    EXPECT_NEAR(exact.objective, (exact.x - p.target).squaredNorm(), 1e-12);
    const auto osqp = rossini_core::solveQuadraticProgram(2.0 * Eigen::MatrixXd::Identity(n, n), -2.0 * p.target, p.A,
                                                          p.l, p.u, tight);
    // x0 is feasible, so the projection is no farther from the target (the KKT conditions above prove optimality).
    EXPECT_LE(exact.objective, (p.x0 - p.target).squaredNorm() + 1e-12) << k;
    if (!osqp.ok()) {  // on degenerate vertices OSQP may stop at its limit or call a feasible problem infeasible
      ++osqp_failed;
      continue;
    }
    // The projection is unique: OSQP's answer is the same point within its tolerance, and no better.
    EXPECT_LT((exact.x - osqp.x).norm(), 1e-4) << k;
    EXPECT_LE(exact.objective, (osqp.x - p.target).squaredNorm() + 1e-6) << k;
    osqp_slower += osqp.iterations > 1000;
  }
  EXPECT_LT(osqp_failed, 40) << "the comparison with OSQP ran on too few problems";
  std::printf("[          ] 400 projections: OSQP (eps 1e-9) failed on %d, above 1000 iterations on %d\n", osqp_failed,
              osqp_slower);
}

TEST(ProjectionQp, ReportsInfeasibilityAndRefusesBadInput) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd A(3, 2);
  A << 1, 0, 0, 1, 1, 1;
  Eigen::VectorXd l(3), u(3);
  l << 0.0, 0.0, 3.0;  // x >= 0, y >= 0, x + y in [3, inf) and x, y <= 1: x + y <= 2
  u << 1.0, 1.0, inf;
  const Eigen::Vector2d t(0.5, 0.5);
  EXPECT_EQ(rossini_core::solveProjectionQp(t, A, l, u).status, rossini_core::QpResult::Status::Infeasible);
  l(2) = 1.5;  // feasible now: the projection of (0.5, 0.5) onto x + y >= 1.5 is (0.75, 0.75)
  const auto r = rossini_core::solveProjectionQp(t, A, l, u);
  ASSERT_EQ(r.status, rossini_core::QpResult::Status::Solved) << r.message;
  EXPECT_NEAR(r.x(0), 0.75, 1e-12);
  EXPECT_NEAR(r.x(1), 0.75, 1e-12);
  EXPECT_NEAR(r.y(2), -2.0 * 0.25, 1e-12);  // 2 (x - t) = -A^T y: y = -0.5 on the lower bound of row 2

  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(1, 2);
  EXPECT_EQ(rossini_core::solveProjectionQp(t, Z, Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Constant(1, 1.0))
                .status,
            rossini_core::QpResult::Status::Infeasible);
  EXPECT_THROW(rossini_core::solveProjectionQp(Eigen::Vector3d::Zero(), A, l, u), std::invalid_argument);
  Eigen::VectorXd bad = l;
  bad(0) = std::nan("");
  EXPECT_THROW(rossini_core::solveProjectionQp(t, A, bad, u), std::invalid_argument);
  bad = u;
  bad(1) = -1.0;  // below its lower bound 0
  EXPECT_THROW(rossini_core::solveProjectionQp(t, A, l, bad), std::invalid_argument);
}
