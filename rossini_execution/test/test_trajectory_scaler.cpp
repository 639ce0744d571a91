// Trajectory scaling (3.16): the closed form equals a generic LP solver (GLPK) whenever the LP is feasible,
// the speed toward the human never exceeds v_max, and bad input stops the robot.
#include "rossini_execution/trajectory_scaler.h"

#include "rossini_core/description.h"
#include "rossini_core/linear_program.h"

#include <gtest/gtest.h>

#include <random>

using rossini_execution::ControlPoint;
using rossini_execution::ScalingInput;
using rossini_execution::ScalingLimits;
using rossini_execution::TrajectoryScaler;

namespace {

ScalingLimits limits(int n) {
  ScalingLimits l;  // Table 4.3: 3.14 rad/s, 6.28 rad/s^2
  l.qd_max = Eigen::VectorXd::Constant(n, 3.14);
  l.qd_min = -l.qd_max;
  l.qdd_max = Eigen::VectorXd::Constant(n, 6.28);
  l.qdd_min = -l.qdd_max;
  l.T_r = 0.002;
  return l;
}

/// (3.16) handed to GLPK as it is written (exact rational simplex: the rows are narrow).
rossini_core::LinearProgram::Result solveWithLp(const ScalingLimits& l, const ScalingInput& in) {
  using rossini_core::LinearProgram;
  LinearProgram lp(LinearProgram::Sense::Maximize);
  lp.setExact(true);
  const auto a = lp.addVariable(0.0, std::max(0.0, std::min(1.0, in.delta_s)), 1.0);
  const Eigen::VectorXd d = in.q_prime * in.s_dot;
  for (const auto& p : in.points) lp.addConstraint({{a, p.jacobian.dot(d)}}, -LinearProgram::kInf, p.v_max);
  for (Eigen::Index j = 0; j < d.size(); ++j) {
    lp.addConstraint({{a, d(j)}}, l.qd_min(j), l.qd_max(j));
    lp.addConstraint({{a, d(j)}}, in.q_dot(j) + l.T_r * l.qdd_min(j), in.q_dot(j) + l.T_r * l.qdd_max(j));
  }
  return lp.solve();
}

ScalingInput randomInput(std::mt19937& rng, int n, int points) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  ScalingInput in;
  in.q_prime = Eigen::VectorXd::NullaryExpr(n, [&] { return u(rng); }).normalized();
  in.s_dot = 0.5 + 2.5 * pos(rng);
  const double alpha0 = pos(rng);  // the robot currently moves along the path at some alpha
  in.q_dot = in.q_prime * in.s_dot * alpha0 + Eigen::VectorXd::NullaryExpr(n, [&] { return 0.005 * u(rng); });
  in.delta_s = pos(rng) < 0.1 ? 0.0 : 1.0;
  for (int k = 0; k < points; ++k) {
    ControlPoint p;
    p.name = "p" + std::to_string(k);
    p.jacobian = Eigen::RowVectorXd::NullaryExpr(n, [&] { return u(rng); });
    p.v_max = 2.0 * pos(rng);
    in.points.push_back(p);
  }
  return in;
}

}  // namespace

TEST(TrajectoryScaler, ClosedFormEqualsTheLpOptimum) {
  std::mt19937 rng(316);
  const TrajectoryScaler scaler(limits(6));
  int compared = 0, relaxed = 0;
  for (int k = 0; k < 2000; ++k) {
    const ScalingInput in = randomInput(rng, 6, 1 + k % 7);
    const auto r = scaler.solve(in);
    const auto lp = solveWithLp(scaler.limits(), in);
    if (lp.status == rossini_core::LinearProgram::Status::Optimal) {
      ASSERT_FALSE(r.acceleration_relaxed) << "case " << k;
      EXPECT_NEAR(r.alpha, lp.x[0], 1e-7) << "case " << k << " binding " << r.binding;
      ++compared;
    } else {
      EXPECT_TRUE(r.acceleration_relaxed) << "case " << k;  // only the acceleration rows can conflict
      ++relaxed;
    }
  }
  EXPECT_GT(compared, 1000);  // the rest are cases where the LP is infeasible (checked above)
  RecordProperty("relaxed_cases", relaxed);
}

TEST(TrajectoryScaler, NeverExceedsTheSpeedLimitTowardTheHuman) {
  std::mt19937 rng(317);
  const TrajectoryScaler scaler(limits(7));
  for (int k = 0; k < 5000; ++k) {
    ScalingInput in = randomInput(rng, 7, 1 + k % 5);
    // also robots that move fast and cannot brake in one period
    if (k % 3 == 0) in.q_dot *= 5.0;
    const auto r = scaler.solve(in);
    ASSERT_GE(r.alpha, 0.0);
    ASSERT_LE(r.alpha, std::max(0.0, in.delta_s) + 1e-12);
    for (std::size_t i = 0; i < in.points.size(); ++i)
      ASSERT_LE(r.velocity_toward_human[i], in.points[i].v_max + 1e-9) << "case " << k << " point " << i;
    ASSERT_TRUE(((r.q_dot_cmd.array() <= scaler.limits().qd_max.array() + 1e-9) &&
                 (r.q_dot_cmd.array() >= scaler.limits().qd_min.array() - 1e-9))
                    .all());
  }
}

TEST(TrajectoryScaler, ScalesOnlyTowardTheHumanAndStopsOnDeltaS) {
  const TrajectoryScaler scaler(limits(2));
  ScalingInput in;
  in.q_prime = Eigen::Vector2d(1.0, 0.0);
  in.s_dot = 1.0;
  in.q_dot = Eigen::Vector2d(0.5, 0.0);                                // moving at alpha 0.5
  ControlPoint toward{"ee", Eigen::RowVector2d(0.5, 0.0), 0.25, 1.0};  // 0.5 m/s toward the human at alpha 1
  in.points = {toward};
  auto r = scaler.solve(in);
  EXPECT_NEAR(r.alpha, 0.5, 1e-12);
  EXPECT_EQ(r.binding, "iso:ee");
  EXPECT_NEAR(r.velocity_toward_human[0], 0.25, 1e-12);
  EXPECT_FALSE(r.beta);
  // Moving away from the human: no ISO limit, alpha rises as fast as the acceleration limit allows.
  in.points[0].jacobian = Eigen::RowVector2d(-0.5, 0.0);
  r = scaler.solve(in);
  EXPECT_NEAR(r.alpha, 0.5 + 0.002 * 6.28, 1e-12);
  EXPECT_EQ(r.binding, "acceleration:0");
  in.q_dot = Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(scaler.solve(in).alpha, 1.0, 1e-12);
  // delta_s = 0 (RS4 stop) gives alpha = 0 even though the robot cannot brake in one period.
  in.delta_s = 0.0;
  r = scaler.solve(in);
  EXPECT_EQ(r.alpha, 0.0);
  EXPECT_TRUE(r.beta);
  EXPECT_TRUE(r.acceleration_relaxed);
  // v_max = 0 toward the human: stop toward it.
  in.delta_s = 1.0;
  in.points[0] = {"ee", Eigen::RowVector2d(0.5, 0.0), 0.0, 0.1};
  EXPECT_EQ(scaler.solve(in).alpha, 0.0);
  // beta below alpha_min
  in.points[0].v_max = 0.05;  // alpha 0.1
  r = scaler.solve(in);
  EXPECT_NEAR(r.alpha, 0.1, 1e-12);
  EXPECT_TRUE(r.beta);
  EXPECT_DOUBLE_EQ(TrajectoryScaler::advance(1.0, 2.0, 0.5, 0.002), 1.002);
}

TEST(TrajectoryScaler, BadInputFailsSafe) {
  const TrajectoryScaler scaler(limits(2));
  ScalingInput in;
  in.q_prime = Eigen::Vector2d(1.0, 0.0);
  in.s_dot = 1.0;
  in.q_dot = Eigen::Vector2d(0.0, 0.0);
  in.points = {{"ee", Eigen::RowVector2d(std::nan(""), 0.0), 1.0, 1.0}};
  auto r = scaler.solve(in);
  EXPECT_EQ(r.alpha, 0.0);
  EXPECT_NE(r.binding.find("fail-safe"), std::string::npos);
  EXPECT_EQ(r.q_dot_cmd.norm(), 0.0);
  in.points.clear();
  in.q_prime = Eigen::Vector3d(1, 0, 0);
  EXPECT_EQ(scaler.solve(in).alpha, 0.0);
  in.q_prime = Eigen::Vector2d(1, 0);
  in.s_dot = std::numeric_limits<double>::infinity();
  EXPECT_EQ(scaler.solve(in).alpha, 0.0);
  ScalingLimits bad = limits(2);
  bad.qdd_max(0) = 0.0;
  EXPECT_THROW(TrajectoryScaler{bad}, std::invalid_argument);
}

TEST(ControlPoints, FromTheUr10eAndAHumanInFront) {
  const std::string dir = ROSSINI_DESCRIPTION_DIR;
  const auto model = rossini_core::loadRobotModel(dir, "ur10e");
  const auto chain = model.chain();
  const Eigen::VectorXd q = model.home;
  // The tool's position in the base frame; a standing human 0.6 m away along the base x axis from it.
  const rossini_core::Vec3 tool = chain.tipPose(q).translation();
  const rossini_core::Vec3 h = tool + rossini_core::Vec3(0.6, 0.0, 0.0);
  const std::vector<rossini_core::Capsule> human{
      {h - rossini_core::Vec3(0, 0, 0.3), h + rossini_core::Vec3(0, 0, 0.3), 0.1}};
  const auto ssm = rossini_core::ssmPreset("table4_3");
  auto still = rossini_execution::controlPoints(chain, q, human, {rossini_core::Vec3::Zero()}, ssm);
  auto coming = rossini_execution::controlPoints(chain, q, human, {rossini_core::Vec3(-1.0, 0, 0)},
                                                 ssm);  // walking toward the tool
  ASSERT_FALSE(still.empty());
  double d_min = 1e9;
  for (std::size_t i = 0; i < still.size(); ++i) {
    d_min = std::min(d_min, still[i].distance);
    EXPECT_NEAR(still[i].v_max, rossini_core::maxRobotSpeed(still[i].distance, 0.0, ssm), 1e-12);
    EXPECT_LE(coming[i].v_max, still[i].v_max);  // a human walking toward the robot lowers every limit
  }
  EXPECT_LT(d_min, 0.6);
  // J_ri q_dot is the speed of the closest point toward the human: a joint motion that moves the tool along
  // +x (toward the human) gives a positive row product for the tool link.
  const auto& tool_point = still.back();
  const auto J = chain.pointJacobian(q, chain.linkNames().size() - 1, rossini_core::Vec3::Zero());
  Eigen::VectorXd qd = J.topRows<3>().completeOrthogonalDecomposition().solve(Eigen::Vector3d(0.1, 0, 0));
  EXPECT_GT(tool_point.jacobian.dot(qd), 0.0);
}
