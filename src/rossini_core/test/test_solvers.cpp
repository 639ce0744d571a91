#include "rossini_core/linear_program.h"
#include "rossini_core/quadratic_program.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
