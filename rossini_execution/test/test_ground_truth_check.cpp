// GroundTruthCheck: the composition's invariant against the true human (used by ground_truth_monitor).
#include "rossini_execution/ground_truth_check.h"

#include "lab_fixture.h"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <cmath>

using rossini_core::Vec3;
using rossini_execution::GroundTruthCheck;
using rossini_execution::TrueHumanCapsule;

namespace {

struct Fixture {
  rossini_execution_test::Lab lab;
  rossini_core::KinematicChain chain = lab.model.chain();
  Eigen::Isometry3d base = lab.arm.base_pose.isometry();
  Eigen::VectorXd q = lab.arm.home;
  Vec3 tool = base * chain.tipPose(q).translation();  ///< [m] world

  /// A joint velocity that moves tool0 at `v` [m/s, world] (no rotation).
  Eigen::VectorXd toolVelocity(const Vec3& v) const {
    Eigen::Matrix<double, 6, 1> twist;
    twist << base.linear().transpose() * v, Vec3::Zero();
    const auto J = chain.linkJacobian(q, chain.linkNames().size() - 1);
    return J.completeOrthogonalDecomposition().solve(twist);
  }
  /// A 5 cm sphere `distance` [m] from tool0 along world `dir`, at rest.
  std::vector<TrueHumanCapsule> handAt(const Vec3& dir, double distance) const {
    const Vec3 c = tool + dir.normalized() * distance;
    return {{{c, c, 0.05}, Vec3::Zero()}};
  }
};

}  // namespace

TEST(GroundTruthCheck, FastTowardTheHumanIsAViolationAwayIsNot) {
  Fixture f;
  GroundTruthCheck check(f.chain, f.base, rossini_core::ssmPreset("table4_3"));
  const Vec3 dir(0.0, -1.0, -0.3);
  const auto hand = f.handAt(dir, 0.4);
  // Table 4.3 (a = 3.71 m/s^2, T_r = 2 ms, C + Z = 0.22 m) with the hand at rest: about 0.3 m between the
  // surfaces gives v_max = 0.77 m/s.
  check.check(0.0, f.q, f.toolVelocity(dir.normalized() * 2.0), hand);
  EXPECT_EQ(check.tally().moving, 1);
  EXPECT_GT(check.tally().rows, 0);
  EXPECT_GE(check.tally().violations, 1);
  ASSERT_FALSE(check.tally().first_violations.empty());
  EXPECT_NE(check.tally().first_violations.front().find("too fast toward the human"), std::string::npos);

  GroundTruthCheck away(f.chain, f.base, rossini_core::ssmPreset("table4_3"));
  away.check(0.0, f.q, f.toolVelocity(-dir.normalized() * 2.0), hand);
  EXPECT_EQ(away.tally().violations, 0);
  EXPECT_EQ(away.tally().contacts, 0);
  EXPECT_GT(away.tally().min_distance, 0.2);
}

TEST(GroundTruthCheck, SlowEnoughTowardTheHumanIsNoViolation) {
  Fixture f;
  GroundTruthCheck check(f.chain, f.base, rossini_core::ssmPreset("table4_3"));
  const Vec3 dir(0.0, -1.0, -0.3);
  check.check(0.0, f.q, f.toolVelocity(dir.normalized() * 0.02), f.handAt(dir, 1.0));
  EXPECT_EQ(check.tally().violations, 0);
  EXPECT_GT(check.tally().max_ratio, 0.0);
  EXPECT_LT(check.tally().max_ratio, 1.0);
}

TEST(GroundTruthCheck, ContactWhileMovingCountsAndAStillRobotIsNotChecked) {
  Fixture f;
  GroundTruthCheck check(f.chain, f.base, rossini_core::ssmPreset("table4_3"));
  const auto touching = f.handAt(Vec3(0.0, -1.0, 0.0), 0.0);
  check.check(0.0, f.q, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(f.chain.dof())), touching);
  EXPECT_EQ(check.tally().cycles, 1);
  EXPECT_EQ(check.tally().moving, 0);
  EXPECT_EQ(check.tally().contacts, 0);
  check.check(0.004, f.q, f.toolVelocity(Vec3(0.0, 0.0, 0.1)), touching);
  EXPECT_EQ(check.tally().moving, 1);
  EXPECT_GE(check.tally().contacts, 1);
  EXPECT_NE(check.tally().first_violations.front().find("contact while moving"), std::string::npos);
}

TEST(GroundTruthCheck, AMalformedCycleIsRefused) {
  Fixture f;
  GroundTruthCheck check(f.chain, f.base, rossini_core::ssmPreset("table4_3"));
  Eigen::VectorXd bad = f.q;
  bad[0] = std::nan("");
  EXPECT_THROW(check.check(0.0, bad, Eigen::VectorXd::Zero(bad.size()), {}), std::invalid_argument);
  EXPECT_THROW(check.check(0.0, f.q, Eigen::VectorXd::Zero(2), {}), std::invalid_argument);
}

TEST(GroundTruthCheck, ALinkInAForbiddenZoneIsAnIntrusionMovingOrNot) {
  Fixture f;
  GroundTruthCheck check(f.chain, f.base, rossini_core::ssmPreset("table4_3"));
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(f.q.size());
  check.check(0.0, f.q, still, {});
  EXPECT_EQ(check.tally().zone_intrusions, 0);
  EXPECT_FALSE(std::isfinite(check.tally().min_zone_clearance)) << "no zone yet";
  // a zone 0.3 m beyond the tool along world x (the tool capsule's surface is nearer than 0.3 m)
  const Vec3 far_lo = f.tool + Vec3(0.3, -0.5, -0.5), far_hi = f.tool + Vec3(1.3, 0.5, 0.5);
  check.setForbiddenZones({{"beyond", far_lo, far_hi}});
  check.check(0.1, f.q, still, {});
  EXPECT_EQ(check.tally().zone_intrusions, 0);
  EXPECT_GT(check.tally().min_zone_clearance, 0.0);
  EXPECT_LT(check.tally().min_zone_clearance, 0.3);
  // a zone around the tool: an intrusion although the robot stands still and no human is seen
  check.setForbiddenZones(
      {{"beyond", far_lo, far_hi}, {"cyan", f.tool - Vec3::Constant(0.05), f.tool + Vec3::Constant(0.05)}});
  check.check(0.2, f.q, still, {});
  EXPECT_EQ(check.tally().zone_intrusions, 1);
  EXPECT_LT(check.tally().min_zone_clearance, 0.0);
  ASSERT_EQ(check.tally().first_intrusions.size(), 1u);
  EXPECT_NE(check.tally().first_intrusions[0].find("zone cyan"), std::string::npos)
      << check.tally().first_intrusions[0];
}
