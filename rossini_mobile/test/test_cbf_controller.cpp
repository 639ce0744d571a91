#include "rossini_mobile/cbf_controller.h"

#include "cbf_operator.h"

#include <rossini_core/description.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using rossini_core::Vec3;
using rossini_mobile::CbfController;
using rossini_mobile::CbfInputs;
using rossini_mobile::CbfOptions;
using rossini_mobile::CbfOutput;

const rossini_core::RobotModel& mobileModel() {
  static const rossini_core::RobotModel model = rossini_core::loadRobotModel(ROSSINI_DESCRIPTION_DIR, "mir100_ur10e");
  return model;
}
const rossini_core::HumanModel& humanModel() {
  static const rossini_core::HumanModel model =
      rossini_core::loadHumanModel(std::string(ROSSINI_DESCRIPTION_DIR) + "/human/human.yaml");
  return model;
}

/// A random state: the base near the origin, the arm anywhere within [-2.5, 2.5] rad (shoulder_lift and elbow
/// away from their stretched singularity), a walking operator 1.2-2.2 m in front of the base, a random actual
/// and desired input within the limits.
CbfInputs randomInputs(std::mt19937& rng, const CbfController& controller) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  CbfInputs in;
  in.q = Eigen::VectorXd(9);
  in.q << 0.3 * U(rng), 0.3 * U(rng), 0.5 * U(rng), 2.5 * U(rng), -1.6 + 0.8 * U(rng), 1.6 + 0.8 * U(rng), 2.5 * U(rng),
      2.5 * U(rng), 2.5 * U(rng);
  in.u_act = Eigen::VectorXd(8);
  in.u_act << 0.5 * U(rng), 0.5 * U(rng), 0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng),
      0.3 * U(rng);
  in.u_des = 0.5 * in.u_act.unaryExpr([&](double) { return U(rng); });
  const double bearing = in.q(2) + 0.6 * U(rng), range = 1.7 + 0.5 * U(rng);
  const Vec3 at(in.q(0) + range * std::cos(bearing), in.q(1) + range * std::sin(bearing), 0.0);
  const double yaw = bearing + M_PI + 0.4 * U(rng);
  const Vec3 walk(0.4 * U(rng), 0.4 * U(rng), 0.0);
  const double dt = 0.01;
  const auto now = rossini_mobile_test::operatorJoints(humanModel(), at, yaw);
  const auto before = rossini_mobile_test::operatorJoints(humanModel(), at - dt * walk, yaw);
  in.human =
      rossini_mobile_test::operatorState(humanModel(), now, before, dt, 0.6 + 0.3 * (U(rng) + 1.0), 0.1 * U(rng));
  (void)controller;
  return in;
}

/// The rows of (6.34) as the controller's output reports them, with their xi: (row index, h, xi).
struct RowH {
  Eigen::Index row;
  double h, xi;
};
std::vector<RowH> cbfRows(const CbfOutput& out, const CbfOptions& o) {
  std::vector<RowH> rows{{0, out.follow.h, o.xi_follow},
                         {1, out.orientation.h, o.xi_orientation},
                         {2, out.manipulability.h, o.xi_manipulability}};
  for (std::size_t k = 0; k < out.safety.size(); ++k)
    rows.push_back({static_cast<Eigen::Index>(3 + k), out.safety[k].h, o.xi_safety});
  return rows;
}

TEST(CbfController, BuildsOnTheMir100Ur10eAndRefusesAFixedArm) {
  CbfController controller(mobileModel(), {});
  EXPECT_EQ(controller.inputs(), 8u);
  EXPECT_EQ(controller.armJoints(), 6u);
  EXPECT_GE(controller.chain().linkCapsules().size(), 7u);  // the platform and the arm's links
  const auto arm = rossini_core::loadRobotModel(ROSSINI_DESCRIPTION_DIR, "ur10e");
  try {
    CbfController refused(arm, {});
    FAIL() << "a fixed arm was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("differential-drive"), std::string::npos) << e.what();
  }
  CbfOptions bad;
  bad.beta_follow = 0.0;
  try {
    CbfController refused(mobileModel(), bad);
    FAIL() << "beta_follow = 0 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("beta_follow"), std::string::npos) << e.what();
  }
}

// The rows are (6.23), (6.25), (6.29) and (6.33): along any input u, dh/dt = a'u - l - xi h for each row, against
// h measured again after a short step of the robot, the operator and R.
TEST(CbfController, RowsAreTheTimeDerivativesOfTheBarrierFunctions) {
  std::mt19937 rng(5);
  CbfController controller(mobileModel(), {});
  const double eps = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    CbfInputs in = randomInputs(rng, controller);
    const CbfOutput now = controller.step(in);
    ASSERT_TRUE(now.ok) << now.error;
    const CbfController::Problem p = controller.lastProblem();
    const Eigen::VectorXd u = in.u_act;  // any input; the actual one is within the limits
    CbfInputs later = in;
    later.q += eps * controller.jointVelocities(u, in.q(2));
    for (std::size_t k = 0; k < later.human.capsules.size(); ++k) {
      later.human.capsules[k].a += eps * in.human.velocity_a[k];
      later.human.capsules[k].b += eps * in.human.velocity_b[k];
    }
    later.human.follow_center += eps * in.human.follow_velocity;
    later.human.radius += eps * in.human.radius_rate;
    const CbfOutput next = controller.step(later);
    ASSERT_TRUE(next.ok) << next.error;
    const auto rows_now = cbfRows(now, controller.options()), rows_next = cbfRows(next, controller.options());
    for (std::size_t r = 0; r < rows_now.size(); ++r) {
      const double measured = (rows_next[r].h - rows_now[r].h) / eps;
      const double modelled =
          p.A.row(rows_now[r].row).head(8).dot(u) - p.cbf_lower(rows_now[r].row) - rows_now[r].xi * rows_now[r].h;
      ASSERT_NEAR(measured, modelled, 1e-4 + 1e-3 * std::abs(modelled))
          << "trial " << trial << " row " << r << " h " << rows_now[r].h << " -> " << rows_next[r].h;
    }
  }
}

/// The largest violation of the KKT conditions of the controller's last task QP at its solution z and multipliers y:
/// stationarity (relative to |q|), primal feasibility, and complementarity on the rows whose multiplier exceeds
/// `active`.
double kktResidual(const CbfController& controller, double active) {
  const CbfController::Problem& p = controller.lastProblem();
  const Eigen::VectorXd &z = controller.lastSolution().x, &y = controller.lastSolution().y;
  double r = (p.P * z + p.q + p.A.transpose() * y).cwiseAbs().maxCoeff() / (1.0 + p.q.cwiseAbs().maxCoeff());
  const Eigen::VectorXd az = p.A * z;
  for (Eigen::Index i = 0; i < az.size(); ++i) {
    r = std::max({r, p.l(i) - az(i), az(i) - p.u(i)});
    if (y(i) < -active) r = std::max(r, std::min(1.0, std::abs(y(i))) * std::abs(az(i) - p.l(i)));
    if (y(i) > active) r = std::max(r, std::min(1.0, std::abs(y(i))) * std::abs(az(i) - p.u(i)));
  }
  return r;
}

// Checked independently of OSQP's status: the returned z and multipliers satisfy the KKT conditions of the
// problem the controller built (stationarity, primal feasibility, complementarity), so z is its optimum.
TEST(CbfController, SolutionsSatisfyTheKktConditionsOfProblem634) {
  std::mt19937 rng(9);
  CbfController controller(mobileModel(), {});
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const CbfInputs in = randomInputs(rng, controller);
    const CbfOutput out = controller.step(in);
    ASSERT_TRUE(out.ok) << out.error;
    const CbfController::Problem& p = controller.lastProblem();
    const double r = kktResidual(controller, 1e-6);
    worst = std::max(worst, r);
    ASSERT_LT(r, 1e-4) << "trial " << trial;
    // And the command is within the velocity and acceleration limits.
    for (Eigen::Index i = 0; i < 8; ++i) {
      ASSERT_LE(out.u(i), p.u(p.u.size() - 8 + i) + 1e-12);
      ASSERT_GE(out.u(i), p.l(p.l.size() - 8 + i) - 1e-12);
    }
  }
  std::printf("worst KKT residual over 300 random states: %.2e\n", worst);
}

// Where OSQP stops at its iteration limit (here after 1 iteration, in every cycle), the task QP is solved exactly by
// the active-set projection: its solution satisfies the same KKT conditions, tighter, and the command is OSQP's
// optimum (the same controller with the default limit on the same states, within OSQP's tolerance).
TEST(CbfController, ATaskQpAtOsqpsIterationLimitIsSolvedExactly) {
  std::mt19937 rng(9);
  CbfOptions one_iteration;
  one_iteration.task_qp_max_iterations = 1;
  CbfController exact(mobileModel(), one_iteration), osqp(mobileModel(), {});
  double worst = 0.0, worst_difference = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const CbfInputs in = randomInputs(rng, exact);
    const CbfOutput out = exact.step(in);
    ASSERT_TRUE(out.ok) << trial << ": " << out.error;
    const double r = kktResidual(exact, 1e-9);
    worst = std::max(worst, r);
    ASSERT_LT(r, 1e-7) << "trial " << trial;
    const CbfOutput reference = osqp.step(in);
    ASSERT_TRUE(reference.ok) << trial << ": " << reference.error;
    worst_difference = std::max(worst_difference, (out.u - reference.u).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_difference, 1e-3);
  std::printf(
      "300 random states with OSQP stopped after 1 iteration: worst KKT residual %.2e, largest difference "
      "from OSQP's command %.2e\n",
      worst, worst_difference);
}

/// The operator walks away: the end effector is about to leave the sphere (h_Hf ~ 0.05 m), so the robot must move.
CbfInputs operatorWalkingAway(double speed) {
  CbfInputs in;
  in.q = mobileModel().home;
  in.u_act = Eigen::VectorXd::Zero(8);
  in.u_des = Eigen::VectorXd::Zero(8);
  CbfController probe(mobileModel(), {});
  const Vec3 ee = probe.endEffector(in.q);
  const Vec3 at = ee + Vec3(0.5 + 0.65, 0.21, 0.0);  // the wrist 0.65 m ahead of the end effector
  const double dt = 0.01;
  const auto now = rossini_mobile_test::operatorJoints(humanModel(), Vec3(at.x(), at.y(), 0.0), M_PI);
  const auto before = rossini_mobile_test::operatorJoints(humanModel(), Vec3(at.x() - speed * dt, at.y(), 0.0), M_PI);
  in.human = rossini_mobile_test::operatorState(humanModel(), now, before, dt, 0.7, 0.0);
  in.tasks.manipulability = false;
  return in;
}

TEST(CbfController, WeightsChooseBetweenTheBaseAndTheArm) {
  CbfOptions base_moves;
  base_moves.arm_weight = 1e4;  // w_m >> w_b: the approach of section 6.2.5
  CbfOptions arm_moves;
  arm_moves.base_weight = 1e4;
  const CbfInputs in = operatorWalkingAway(0.8);
  CbfController a(mobileModel(), base_moves), b(mobileModel(), arm_moves);
  // Several cycles from rest, so that the acceleration limits let the robot speed up.
  CbfInputs ia = in, ib = in;
  CbfOutput oa, ob;
  for (int k = 0; k < 100; ++k) {
    oa = a.step(ia);
    ob = b.step(ib);
    ASSERT_TRUE(oa.ok && ob.ok) << oa.error << ob.error;
    ia.u_act = oa.u;
    ib.u_act = ob.u;
  }
  EXPECT_GT(oa.u(0), 0.3) << "w_m >> w_b: the base drives after the operator";
  EXPECT_LT(oa.u.tail(6).cwiseAbs().maxCoeff(), 0.01 * std::abs(oa.u(0))) << oa.u.transpose();
  EXPECT_LT(std::abs(ob.u(0)) + std::abs(ob.u(1)), 0.01 * ob.u.tail(6).cwiseAbs().maxCoeff()) << ob.u.transpose();
  EXPECT_GT(ob.u.tail(6).cwiseAbs().maxCoeff(), 0.1) << "w_b >> w_m: the arm reaches after him";
}

TEST(CbfController, ALinkTheOperatorWalksTowardMovesAway) {
  CbfController controller(mobileModel(), {});
  CbfInputs in;
  in.q = mobileModel().home;
  in.u_act = Eigen::VectorXd::Zero(8);
  in.u_des = Eigen::VectorXd::Zero(8);
  // He walks toward the platform's front at 0.5 m/s, 0.05 m beyond d_safe from it: xi h = 0.2 m/s < 0.5 m/s.
  double x = 3.0;
  auto h_min = [&](double at) {
    const auto d = controller.linkDistances(
        in.q, humanModel().capsulesAt(rossini_mobile_test::operatorJoints(humanModel(), Vec3(at, 0.6, 0.0), M_PI)));
    return *std::min_element(d.begin(), d.end()) - controller.options().safety_distance;
  };
  while (h_min(x) > 0.05) x -= 0.002;
  const double dt = 0.01;
  const auto now = rossini_mobile_test::operatorJoints(humanModel(), Vec3(x, 0.6, 0.0), M_PI);
  const auto before = rossini_mobile_test::operatorJoints(humanModel(), Vec3(x + 0.5 * dt, 0.6, 0.0), M_PI);
  in.human = rossini_mobile_test::operatorState(humanModel(), now, before, dt, 3.0, 0.0);
  CbfOutput out;
  for (int k = 0; k < 200; ++k) {
    out = controller.step(in);
    ASSERT_TRUE(out.ok) << out.error;
    in.u_act = out.u;
  }
  // His approach (0.5 m/s) is faster than the CBF allows at h = 0.05 m (xi h = 0.2 m/s): the robot gives way at
  // 0.3 m/s or more, mostly with the base, and needs no slack.
  EXPECT_LT(out.u(0), -0.1) << "the base backs away from him; u " << out.u.transpose();
  const CbfController::Problem& p = controller.lastProblem();
  for (std::size_t k = 0; k < out.safety.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(3 + k);
    EXPECT_GE(p.A.row(r).head(8).dot(out.u), p.cbf_lower(r) - 1.1e-3) << "safety row " << k;  // the 1e-3 room
    EXPECT_EQ(out.safety[k].slack, 0.0) << "safety row " << k;
  }
  EXPECT_GE(out.min_safety_h, 0.0);
}

TEST(CbfController, BadInputBrakesAndNamesTheField) {
  CbfController controller(mobileModel(), {});
  CbfInputs in = operatorWalkingAway(0.0);
  in.u_act = Eigen::VectorXd::Constant(8, 0.4);
  CbfInputs nan_q = in;
  nan_q.q(4) = std::numeric_limits<double>::quiet_NaN();
  CbfOutput out = controller.step(nan_q);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("q[4]"), std::string::npos) << out.error;
  // Braking: every input toward zero by at most its acceleration limit over one period, never past zero.
  for (Eigen::Index i = 0; i < 8; ++i) {
    EXPECT_LT(out.u(i), 0.4);
    EXPECT_GE(out.u(i), 0.0);
  }
  CbfInputs bad_r = in;
  bad_r.human.radius = 0.0;
  out = controller.step(bad_r);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("radius"), std::string::npos) << out.error;
  CbfInputs bad_capsule = in;
  bad_capsule.human.capsules[2].b.x() = std::numeric_limits<double>::infinity();
  out = controller.step(bad_capsule);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("capsule 2"), std::string::npos) << out.error;
  CbfInputs short_u = in;
  short_u.u_des = Eigen::VectorXd::Zero(7);
  out = controller.step(short_u);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("u_des"), std::string::npos) << out.error;
  // And the next good input is served again.
  EXPECT_TRUE(controller.step(in).ok);
}

}  // namespace
