// Alg. 4-5 on the lab cell: a human stepping into the planned motion triggers a replan from the last
// feasible horizon configuration; the merged trajectory is continuous in position, velocity and acceleration, avoids
// the human, and reaches the goal. MotionSupervisor: the horizon and planning paddings (horizon_clearance).
#include "rossini_execution/dynamic_planner.h"
#include "rossini_execution/motion_supervisor.h"

#include "lab_fixture.h"

#include <gtest/gtest.h>

using namespace rossini_execution;

namespace {

using rossini_execution_test::Lab;

DynamicPlannerOptions limits() {
  DynamicPlannerOptions o;
  o.qd_max = Eigen::VectorXd::Constant(6, 3.14);  // Table 4.3
  o.qdd_max = Eigen::VectorXd::Constant(6, 6.28);
  return o;
}

}  // namespace

TEST(DynamicPlanner, ReplansWhenTheHumanStepsIntoTheHorizon) {
  Lab lab;
  seedPlanner(7);
  JointSpacePlanner planner(lab.checker, {2.0, 0.005, true});
  DynamicPlanner dp(lab.checker, planner, limits());
  const Eigen::VectorXd a = lab.cell.task("4").goals.back(), b = lab.cell.task("8").goals.back();
  ASSERT_EQ(dp.start(a, b), "");
  const double T = dp.endTime();
  ASSERT_GT(T, 0.1);
  // Nothing in the way: the horizon stays feasible.
  EXPECT_FALSE(dp.update(0.0, false).replanned);
  // At t = 0.1 T a human hand appears at the tool position the trajectory reaches at 0.6 T: the horizon
  // sees it early enough for the robot to slow down along the free part of its old path.
  const double t_now = 0.1 * T;
  const rossini_core::Vec3 p =
      lab.arm.base_pose.isometry() * lab.checker.chain().tipPose(dp.position(0.6 * T)).translation();
  lab.checker.setHumanCapsules({{p - rossini_core::Vec3(0.08, 0, 0), p + rossini_core::Vec3(0.08, 0, 0), 0.04}});
  ASSERT_TRUE(lab.checker.isValid(b) && lab.checker.isValid(dp.position(t_now)))
      << "test setup: the hand must block the middle only";
  DynamicPlanner::Update u;
  for (double t = t_now; t < T && !u.replanned && !u.failed; t += 0.02) u = dp.update(t, false);
  ASSERT_TRUE(u.replanned) << u.reason;
  ASSERT_FALSE(u.failed) << u.reason;
  EXPECT_TRUE(u.velocity_continuous);
  EXPECT_EQ(dp.replans(), 1);
  const double t_rp = dp.mergeTime();
  // eq. 3.15: position and velocity continuous at the merge.
  EXPECT_NEAR((dp.position(t_rp - 1e-9) - dp.position(t_rp)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((dp.velocity(t_rp - 1e-9) - dp.velocity(t_rp)).norm(), 0.0, 1e-3);
  // ... and acceleration too (the quintic blend of merge_blend): the step across the merge is no larger
  // than 1e-3 rad/s^2, while the old and the new time laws' accelerations differ there.
  const JointTrajectory& traj = dp.trajectory();
  EXPECT_NEAR((traj.acceleration(t_rp - 1e-7) - traj.acceleration(t_rp + 1e-7)).norm(), 0.0, 1e-3);
  // Inside the blend window the velocity is the derivative of the position and the acceleration that of
  // the velocity (central differences, h = 1e-5 s; the TOPP-RA laws' own acceleration steps at their grid
  // points are excluded by the tolerance on a 2e-5 s interval).
  const double blend = limits().merge_blend;
  for (double t = t_rp + 0.005; t < t_rp + blend; t += 0.01) {
    const double h = 1e-5;
    EXPECT_NEAR(((dp.position(t + h) - dp.position(t - h)) / (2 * h) - dp.velocity(t)).norm(), 0.0, 1e-4)
        << "t - t_rp = " << t - t_rp;
    EXPECT_NEAR(((traj.velocity(t + h) - traj.velocity(t - h)) / (2 * h) - traj.acceleration(t)).norm(), 0.0, 0.5)
        << "t - t_rp = " << t - t_rp;
  }
  // The new part avoids the human and ends at the goal.
  for (double t = t_rp; t <= dp.endTime(); t += 0.005) {
    std::string why;
    ASSERT_TRUE(lab.checker.isValid(dp.position(t), &why)) << "t=" << t << ": " << why;
  }
  EXPECT_NEAR((dp.position(dp.endTime()) - b).norm(), 0.0, 1e-6);
  EXPECT_TRUE(dp.update(dp.endTime(), false).goal_reached);
}

TEST(DynamicPlanner, BetaReplansFromTheCurrentConfigurationAndFailureIsReported) {
  Lab lab;
  JointSpacePlanner planner(lab.checker, {1.0, 0.005, true});
  DynamicPlanner dp(lab.checker, planner, limits());
  const Eigen::VectorXd a = lab.cell.task("4").goals.back(), b = lab.cell.task("8").goals.back();
  ASSERT_EQ(dp.start(a, b), "");
  const double t = 0.3 * dp.endTime();
  const Eigen::VectorXd q = dp.position(t), v = dp.velocity(t);
  const auto u = dp.update(t, /*beta=*/true);
  ASSERT_TRUE(u.replanned) << u.reason;
  EXPECT_TRUE(u.velocity_continuous);
  EXPECT_NEAR(dp.mergeTime(), t, 1e-12);
  EXPECT_NEAR((dp.position(t) - q).norm(), 0.0, 1e-9);
  EXPECT_NEAR((dp.velocity(t) - v).norm(), 0.0, 1e-3);
  // The goal becomes unreachable (a human on it): the next replan fails with a reason; the caller stops.
  const rossini_core::Vec3 g = lab.arm.base_pose.isometry() * lab.checker.chain().tipPose(b).translation();
  lab.checker.setHumanCapsules({{g - rossini_core::Vec3(0, 0, 0.3), g + rossini_core::Vec3(0, 0, 0.3), 0.15}});
  DynamicPlanner::Update f;
  for (double s = t; s < dp.endTime() && !f.failed; s += 0.02) f = dp.update(s, false);
  EXPECT_TRUE(f.failed);
  EXPECT_NE(f.reason.find("goal configuration is invalid"), std::string::npos) << f.reason;
  DynamicPlanner empty(lab.checker, planner, limits());
  EXPECT_TRUE(empty.update(0.0, false).failed);
}

TEST(DynamicPlanner, AtRestABetaReplanStartsFromRestWithoutBlend) {
  Lab lab;
  seedPlanner(5);
  JointSpacePlanner planner(lab.checker, {1.0, 0.005, true});
  DynamicPlanner dp(lab.checker, planner, limits());
  const Eigen::VectorXd a = lab.cell.task("4").goals.back(), b = lab.cell.task("8").goals.back();
  ASSERT_EQ(dp.start(a, b), "");
  const double t = 0.4 * dp.endTime();
  const Eigen::VectorXd q = dp.position(t);
  ASSERT_GT(dp.velocity(t).norm(), 0.1);  // the old trajectory moves there; the robot is held (alpha = 0)
  const auto u = dp.update(t, /*beta=*/true, /*at_rest=*/true);
  ASSERT_TRUE(u.replanned) << u.reason;
  EXPECT_NEAR((dp.position(t) - q).norm(), 0.0, 1e-9);
  EXPECT_NEAR(dp.velocity(t).norm(), 0.0, 1e-9);  // from rest, not along the old path
  EXPECT_NEAR((dp.position(t + 1e-3) - q).norm(), 0.0, 1e-4);
}

namespace {

/// The lab arm's MotionSupervisor with the given horizon clearance (human_clearance 0.21 m).
std::unique_ptr<MotionSupervisor> supervisor(const Lab& lab, double horizon_clearance) {
  MotionSupervisorOptions o;
  o.planner = {2.0, 0.005, true};
  o.dynamic = limits();
  o.human_clearance = 0.21;
  o.horizon_clearance = horizon_clearance;
  return std::make_unique<MotionSupervisor>(lab.model.chain(), lab.arm.base_pose.isometry(), lab.cell.static_geometry,
                                            o);
}

/// Smallest human distance of the padded link capsules along a trajectory (every 10 ms).
double closestApproach(const CollisionChecker& c, const JointTrajectory& traj, double from = 0.0) {
  double d = 1e9;
  for (double t = from; t <= traj.endTime(); t += 0.01) d = std::min(d, c.humanDistance(traj.position(t)));
  return d;
}

}  // namespace

TEST(MotionSupervisor, HorizonClearanceLeavesNearPathsToTheScalingWhilePlansKeepTheWidePadding) {
  Lab lab;
  const Eigen::VectorXd a = lab.cell.task("4").goals.back(), b = lab.cell.task("8").goals.back();
  EXPECT_THROW(supervisor(lab, 0.3), std::invalid_argument);
  seedPlanner(7);
  auto wide = supervisor(lab, 0.21);
  ASSERT_EQ(wide->plan(a, b), "");
  const JointTrajectory nominal = wide->trajectory();
  const double T = nominal.endTime();
  // A hand beside the path's middle: 0.08-0.18 m from the padded links at the closest (inside the
  // protective distance, not in collision), clear of the start and the goal.
  const Eigen::Isometry3d base = lab.arm.base_pose.isometry();
  const rossini_core::Vec3 mid = base * lab.checker.chain().tipPose(nominal.position(0.5 * T)).translation();
  std::vector<rossini_core::Capsule> hand;
  for (const rossini_core::Vec3& dir :
       {rossini_core::Vec3(0, 0, 1), rossini_core::Vec3(0, -1, 0), rossini_core::Vec3(0, 1, 0),
        rossini_core::Vec3(1, 0, 0), rossini_core::Vec3(-1, 0, 0)}) {
    for (double offset = 0.15; offset <= 0.3 && hand.empty(); offset += 0.01) {
      const rossini_core::Vec3 c = mid + offset * dir;
      lab.checker.setHumanCapsules({{c, c, 0.04}});
      const double d = closestApproach(lab.checker, nominal);
      if (d > 0.08 && d < 0.18 && lab.checker.humanDistance(a) > 0.25 && lab.checker.humanDistance(b) > 0.25)
        hand = {{c, c, 0.04}};
    }
  }
  ASSERT_FALSE(hand.empty()) << "test setup: no place for the hand beside the path";
  lab.checker.setHumanCapsules(hand);
  double t_close = 0.0, d_close = 1e9;
  for (double s = 0.0; s <= T; s += 0.01) {
    const double d = lab.checker.humanDistance(nominal.position(s));
    if (d < d_close) d_close = d, t_close = s;
  }
  const double s_check = std::max(0.0, t_close - 0.5);  // the closest approach is in the 1 s horizon

  // Equal paddings (the default): the horizon replans as soon as the path comes within 0.22 m of the hand.
  wide->setHumanCapsules(hand);
  EXPECT_TRUE(wide->tick(0.0, s_check, false, nullptr).replanned);

  // horizon_clearance 0.05 m: the same path is feasible (the scaling slows the robot down there) ...
  seedPlanner(7);
  auto narrow = supervisor(lab, 0.05);
  ASSERT_EQ(narrow->plan(a, b), "");
  narrow->setHumanCapsules(hand);
  EXPECT_LT(closestApproach(lab.checker, narrow->trajectory()), 0.18);
  const auto t = narrow->tick(0.0, s_check, false, nullptr);
  EXPECT_FALSE(t.replanned) << t.reason;
  // ... but a new plan keeps the wide padding: 0.21 m from the hand (+ the links' 0.01 m).
  ASSERT_EQ(narrow->plan(a, b), "");
  EXPECT_GE(closestApproach(lab.checker, narrow->trajectory()), 0.21 - 1e-3);

  // From a configuration inside the wide padding the wide planner cannot start; the supervisor falls back to
  // the padding that this configuration clears: the new path never comes closer to the hand.
  const Eigen::VectorXd q_close = nominal.position(t_close);
  EXPECT_NE(wide->plan(q_close, b), "");
  ASSERT_EQ(narrow->plan(q_close, b), "");
  EXPECT_GE(closestApproach(lab.checker, narrow->trajectory()), d_close - 0.002 - 1e-3);

  // A robot held at rest that close (alpha = 0, beta raised): the beta replan starts where it stands and
  // first retreats from the hand, then goes on to the goal.
  seedPlanner(7);
  auto held = supervisor(lab, 0.05);
  ASSERT_EQ(held->plan(a, b), "");
  held->setHumanCapsules(hand);
  const double s_held = held->trajectory().endTime() * t_close / T;
  const Eigen::VectorXd q_held =
      held->trajectory().position(s_held) + Eigen::VectorXd::Constant(6, 0.002);  // tracking error
  const auto r = held->tick(10.0, s_held, true, &q_held);
  ASSERT_TRUE(r.replanned) << r.reason;
  const JointTrajectory& after = held->trajectory();
  EXPECT_NEAR((after.position(s_held) - q_held).norm(), 0.0, 1e-9);
  EXPECT_NEAR(after.velocity(s_held).norm(), 0.0, 1e-9);
  const double d_held = lab.checker.humanDistance(q_held);
  ASSERT_LT(d_held, 0.21 + 0.02);
  EXPECT_GT(lab.checker.humanDistance(after.position(s_held + 0.2)), d_held);
  EXPECT_NEAR((after.position(after.endTime()) - b).norm(), 0.0, 1e-6);
}

// dynamic_reconfigure's beta_enabled and beta_replan_period reach the running supervisor: off, a raised beta plans
// nothing; on again, at most one beta replan per period; a negative period is refused and changes nothing.
TEST(MotionSupervisor, BetaReplanningIsSwitchedAtRunTime) {
  Lab lab;
  const Eigen::VectorXd a = lab.cell.task("4").goals.back(), b = lab.cell.task("8").goals.back();
  seedPlanner(7);
  auto s = supervisor(lab, 0.21);
  ASSERT_EQ(s->plan(a, b), "");
  const double mid = 0.5 * s->trajectory().endTime();
  ASSERT_TRUE(s->tick(1.0, mid, true).replanned) << "beta on (the default): a raised beta replans";
  s->setBetaReplanning(false, 0.5);
  EXPECT_FALSE(s->tick(2.0, mid, true).replanned) << "beta off: no replan";
  s->setBetaReplanning(true, 10.0);
  EXPECT_FALSE(s->tick(3.0, mid, true).replanned) << "within 10 s of the last beta replan";
  EXPECT_TRUE(s->tick(11.5, mid, true).replanned) << "10 s after the last beta replan";
  EXPECT_THROW(s->setBetaReplanning(false, -1.0), std::invalid_argument);
  EXPECT_TRUE(s->options().beta_enabled);
  EXPECT_EQ(s->options().beta_replan_period, 10.0);
}
