// BrakingEnvelope, the protective stop's condition (ISO/TS 15066 eq. 1 / thesis eq. 3.4 evaluated on the
// robot's own braking motion; see braking_envelope.h): one test per term of
//   S_p = S_h + S_r + S_s + C + Z_d + Z_r,
// each placing the human between the distance the condition asks with the term and the distance it would ask
// without it, so that dropping the term makes the test fail. The lab cell's UR10e, Table 4.3 parameters.
#include "rossini_execution/braking_envelope.h"

#include "lab_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace rossini_execution;
using rossini_core::Capsule;
using rossini_core::Vec3;
using rossini_execution_test::Lab;

namespace {

constexpr double kNoSpeedUp = 1e-9;  ///< [m/s] a HumanMotionBound::max_speed that lets the measured speed alone count

struct Envelope {
  Lab lab;
  const rossini_core::KinematicChain& chain = lab.checker.chain();
  rossini_core::SsmParameters ssm = rossini_core::ssmPreset("table4_3");
  Eigen::VectorXd q = lab.cell.task("4").goals.back();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);

  BrakingEnvelope make(double reaction_time = 0.002, double deceleration = 6.28, double human_max_speed = kNoSpeedUp,
                       double human_max_acceleration = 20.0) const {
    StoppingPerformance p;
    p.deceleration = Eigen::VectorXd::Constant(6, deceleration);
    p.reaction_time = reaction_time;
    return BrakingEnvelope(p, {human_max_speed, human_max_acceleration}, ssm, 6);
  }
  /// [m] surface distance of the robot at configuration `at` to a sphere of radius 0.02 at c (root frame)
  double distance(const Eigen::VectorXd& at, const Vec3& c) const {
    return rossini_core::minimumDistance(chain.capsules(at), {{c, c, 0.02}}).closest.distance;
  }
  Vec3 tool(const Eigen::VectorXd& at) const { return chain.tipPose(at).translation(); }
  /// A sphere of radius 0.02 on the ray tool + s u whose distance to the robot at `at` (default q) is `d`.
  Vec3 sphereAt(const Vec3& u, double d, const Eigen::VectorXd* at = nullptr) const {
    const Eigen::VectorXd& c = at ? *at : q;
    double lo = 0.0, hi = 2.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (distance(c, tool(c) + mid * u) < d ? lo : hi) = mid;
    }
    return tool(c) + 0.5 * (lo + hi) * u;
  }
  EnvelopeCheck check(const BrakingEnvelope& e, const Vec3& c, const Vec3& velocity = Vec3::Zero(),
                      double age = 0.0) const {
    return e.check(chain, q, v, {{c, c, 0.02}}, {velocity}, age);
  }
};

/// wrist_3 spins the tool flange about its own axis: its capsule does not move, so only T_s changes.
TEST(BrakingEnvelope, SpinningTheFlangeMovesNoCapsule) {
  Envelope f;
  Eigen::VectorXd q2 = f.q;
  q2[5] += 1.0;
  const auto a = f.chain.capsules(f.q), b = f.chain.capsules(q2);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT((a[i].a - b[i].a).norm(), 1e-9) << f.chain.linkCapsules()[i].link;
    EXPECT_LT((a[i].b - b[i].b).norm(), 1e-9) << f.chain.linkCapsules()[i].link;
  }
}

TEST(BrakingEnvelope, ConfigurationAtReactsThenBrakesEveryJoint) {
  Envelope f;
  const BrakingEnvelope e = f.make(0.05, 4.0);
  f.v << 1.0, -2.0, 0.0, 0.5, 0.0, 0.0;
  EXPECT_DOUBLE_EQ(e.stoppingTime(f.v), 0.05 + 2.0 / 4.0);
  const Eigen::VectorXd at_rest = e.configurationAt(f.q, f.v, 10.0);
  for (int j = 0; j < 6; ++j) {
    const double expected = f.q[j] + f.v[j] * 0.05 + std::copysign(f.v[j] * f.v[j] / 8.0, f.v[j]);
    EXPECT_NEAR(at_rest[j], expected, 1e-12) << "joint " << j;
  }
  EXPECT_NEAR(e.configurationAt(f.q, f.v, 0.03)[0], f.q[0] + 0.03, 1e-12);  // still reacting
}

// C + Z_d + Z_r: with robot and human at rest, the clearance the robot must keep.
TEST(BrakingEnvelope, ConstantTermsAreTheClearanceAtRest) {
  Envelope f;
  const BrakingEnvelope e = f.make();
  const double keep = f.ssm.constantTerms();
  EXPECT_TRUE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep - 0.005)).stop);
  const EnvelopeCheck clear = f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 0.005));
  EXPECT_FALSE(clear.stop);
  EXPECT_NEAR(clear.clearance, 0.005, 1e-3);
}

// S_h = v_h (T_r + T_s): the human's travel while the robot reacts and stops. T_s = 0.1 s from the spinning
// flange (no capsule moves), v_h = 1 m/s.
TEST(BrakingEnvelope, HumanTravelDuringReactionAndStoppingTime) {
  Envelope f;
  const BrakingEnvelope e = f.make();
  f.v[5] = 0.628;
  const double t = e.stoppingTime(f.v);
  ASSERT_NEAR(t, 0.102, 1e-9);
  const Vec3 toward = -Vec3::UnitZ();  // the sphere above the tool moves down toward it
  const double s_h = 1.0 * t, keep = f.ssm.constantTerms();
  EXPECT_TRUE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 0.9 * s_h), toward).stop) << "v_h T_s is part of S_h";
  EXPECT_FALSE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 1.1 * s_h), toward).stop);
}

// v_h counts in every direction: a hand moving sideways now can turn toward the robot before it stops.
TEST(BrakingEnvelope, HumanSpeedCountsInEveryDirection) {
  Envelope f;
  const BrakingEnvelope e = f.make();
  f.v[5] = 0.628;
  const double s_h = 1.0 * e.stoppingTime(f.v), keep = f.ssm.constantTerms();
  EXPECT_TRUE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 0.9 * s_h), Vec3::UnitX()).stop);
  EXPECT_TRUE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 0.9 * s_h), Vec3::UnitZ()).stop) << "even moving away now";
}

// The shells' age: the human moved while they travelled.
TEST(BrakingEnvelope, ShellAgeCounts) {
  Envelope f;
  const BrakingEnvelope e = f.make();
  const double age = 0.08, keep = f.ssm.constantTerms();
  const double s_h = 1.0 * (age + e.stoppingTime(f.v));
  EXPECT_TRUE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 0.9 * s_h), -Vec3::UnitZ(), age).stop);
  EXPECT_FALSE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 0.9 * s_h), -Vec3::UnitZ(), 0.0).stop);
  EXPECT_FALSE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 1.1 * s_h), -Vec3::UnitZ(), age).stop);
}

// A hand at rest can speed up to ISO 13855's 2 m/s while the robot stops: reach(0, t) = a t^2 / 2 (a = 20 m/s^2)
// up to 2 m/s. A measured speed of zero alone would let the robot come to C + Z_d + Z_r at any speed.
TEST(BrakingEnvelope, HumanAtRestMaySpeedUpWithinTheBound) {
  Envelope f;
  const BrakingEnvelope e = f.make(0.002, 6.28, 2.0, 20.0);
  f.v[5] = 0.5;  // T_s = 0.08 s: still speeding up (2 m/s after 0.1 s)
  const double t = e.stoppingTime(f.v), reach = 0.5 * 20.0 * t * t, keep = f.ssm.constantTerms();
  EXPECT_NEAR(e.humanBound().reach(0.0, t), reach, 1e-12);
  EXPECT_NEAR(e.humanBound().reach(0.0, 1.0), 2.0 * 1.0 - 0.5 * 2.0 * 0.1, 1e-12);  // 2 m/s from t = 0.1 s
  EXPECT_NEAR(e.humanBound().reach(3.0, 1.0), 3.0, 1e-12);                // faster than the bound: as measured
  EXPECT_NEAR((HumanMotionBound{2.0, 0.0}.reach(0.5, 1.0)), 0.5, 1e-12);  // 0: the measured speed holds
  EXPECT_TRUE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 0.9 * reach)).stop);
  EXPECT_FALSE(f.check(e, f.sphereAt(Vec3::UnitZ(), keep + 1.1 * reach)).stop);
}

/// shoulder_pan turning at `speed` under `e`: the tool's travel from time `from` of the stop to rest, and
/// spheres ahead of the tool (along its motion) at C + Z_d + Z_r + `near` and + `far` times that travel.
struct AheadOfTheTool {
  double travel = 0.0;
  Vec3 near, far;
};
AheadOfTheTool aheadOfTheTool(Envelope& f, const BrakingEnvelope& e, double speed, double from, double near,
                              double far) {
  f.v[0] = speed;
  Eigen::VectorXd q2 = f.q;
  q2[0] += 1e-4;
  const Vec3 ahead = (f.tool(q2) - f.tool(f.q)).normalized();
  AheadOfTheTool r;
  r.travel = (f.tool(e.configurationAt(f.q, f.v, 10.0)) - f.tool(e.configurationAt(f.q, f.v, from))).norm();
  const double keep = f.ssm.constantTerms();
  r.near = f.sphereAt(ahead, keep + near * r.travel);
  r.far = f.sphereAt(ahead, keep + far * r.travel);
  return r;
}

// S_r: the robot's travel during its reaction time (here 50 ms at 1 rad/s of shoulder_pan, braking almost at
// once afterwards). The sphere ahead of the tool is clear of the robot as it is now.
TEST(BrakingEnvelope, RobotTravelDuringReactionTime) {
  Envelope f;
  const BrakingEnvelope e = f.make(0.05, 1e4);
  const AheadOfTheTool a = aheadOfTheTool(f, e, 1.0, 0.0, 0.5, 2.0);
  ASSERT_GT(a.travel, 0.03);
  EXPECT_GT(f.distance(f.q, a.near), f.ssm.constantTerms()) << "the robot as it stands now keeps C + Z_d + Z_r";
  EXPECT_TRUE(f.check(e, a.near).stop) << "S_r";
  EXPECT_FALSE(f.check(e, a.far).stop);
}

// S_s: the robot's travel while it brakes at its deceleration limits (1.5 rad/s of shoulder_pan at
// 6.28 rad/s^2: 0.18 rad). The sphere ahead of the tool is clear of the robot at the end of its reaction time.
TEST(BrakingEnvelope, RobotTravelWhileBraking) {
  Envelope f;
  const BrakingEnvelope e = f.make(0.002, 6.28);
  const AheadOfTheTool a = aheadOfTheTool(f, e, 1.5, 0.002, 0.5, 1.5);
  ASSERT_GT(a.travel, 0.1);
  EXPECT_GT(f.distance(e.configurationAt(f.q, f.v, 0.002), a.near), f.ssm.constantTerms())
      << "the robot after its reaction keeps C + Z_d + Z_r";
  EXPECT_TRUE(f.check(e, a.near).stop) << "S_s";
  EXPECT_FALSE(f.check(e, a.far).stop);
}

// The whole swept link, not only where it starts and stops: a sphere beside the middle of the tool's arc.
TEST(BrakingEnvelope, TheLinkIsSweptBetweenStartAndRest) {
  Envelope f;
  const BrakingEnvelope e = f.make(0.002, 6.28);
  f.v[0] = 3.0;  // 0.72 rad of braking
  const double keep = f.ssm.constantTerms();
  const double t = e.stoppingTime(f.v);
  const Eigen::VectorXd mid = e.configurationAt(f.q, f.v, 0.3 * t), end = e.configurationAt(f.q, f.v, t);
  // Outward from the base axis at the tool's mid-stop position, at 0.8 (C + Z_d + Z_r) from the robot there.
  Vec3 out = f.tool(mid);
  out.z() = 0.0;
  const Vec3 c = f.sphereAt(out.normalized(), 0.8 * keep, &mid);
  ASSERT_GT(f.distance(f.q, c), keep) << "clear at the start";
  ASSERT_GT(f.distance(end, c), keep) << "clear at rest";
  const EnvelopeCheck r = f.check(e, c);
  EXPECT_TRUE(r.stop);
  EXPECT_GT(r.time, 0.0);
  EXPECT_LT(r.time, t);
}

// A capsule that leaves the human loses in the sweep between two samples only what it may lose by turning,
// (d_i + d_next - L) / 2, not L / 2 of its path whatever its direction (section 3.5's retreats from a
// protective stop were refused by the 2 mm of that). shoulder_pan at 1.5 rad/s for 50 ms, then braking: the
// tool leaves a sphere behind it.
TEST(BrakingEnvelope, ACapsuleMovingAwayLosesLessThanHalfItsPath) {
  Envelope f;
  const BrakingEnvelope e = f.make(0.05, 6.28);
  f.v[0] = 1.5;
  Eigen::VectorXd q2 = f.q;
  q2[0] += 1e-4;
  const Vec3 behind = -(f.tool(q2) - f.tool(f.q)).normalized();
  const double keep = f.ssm.constantTerms();
  const Vec3 c = f.sphereAt(behind, keep + 0.01);
  ASSERT_NEAR(f.distance(f.q, c) - keep, 0.01, 1e-6);
  const EnvelopeCheck r = f.check(e, c);
  ASSERT_GT(r.samples, 4) << "the envelope was sampled, not ruled out by its bound";
  ASSERT_EQ(r.time, 0.0) << "the closest place is where the link starts";
  // The largest end-point chord of that link over the first interval (all intervals of the reaction are equal).
  const int reaction_intervals = static_cast<int>(std::ceil(1.5 * 0.05 / 0.02));
  const auto at0 = f.chain.capsules(f.q),
             at1 = f.chain.capsules(e.configurationAt(f.q, f.v, 0.05 / reaction_intervals));
  const double chord = std::max((at1[r.link].a - at0[r.link].a).norm(), (at1[r.link].b - at0[r.link].b).norm());
  ASSERT_GT(0.55 * chord, 0.005) << "L / 2 would be more than 5 mm";
  EXPECT_FALSE(r.stop);
  EXPECT_GT(r.clearance, 0.01 - 0.5 * 0.55 * chord) << "less than half of L / 2 lost";
  EXPECT_LE(r.clearance, 0.01 + 1e-9) << "and nothing gained: the start is a sample";
}

// min_duration: two motions are compared over the same time; the robot rests after its stop meanwhile.
TEST(BrakingEnvelope, MinDurationKeepsTheRobotAtRestWhileTheHumanMovesOn) {
  Envelope f;
  const BrakingEnvelope e = f.make();
  const Vec3 c = f.sphereAt(Vec3::UnitZ(), f.ssm.constantTerms() + 0.05);
  const EnvelopeCheck now = f.check(e, c, -Vec3::UnitZ());
  EXPECT_FALSE(now.stop);
  EXPECT_DOUBLE_EQ(now.duration, 0.002);
  const EnvelopeCheck longer = e.check(f.chain, f.q, f.v, {{c, c, 0.02}}, {-Vec3::UnitZ()}, 0.0, 0.1);
  EXPECT_TRUE(longer.stop) << "1 m/s for 0.1 s covers the 0.05 m";
  EXPECT_DOUBLE_EQ(longer.duration, 0.1);
  EXPECT_NEAR(longer.clearance, 0.05 - 0.1, 1e-3);
}

// Every human capsule counts, not only the one nearest each link: a still torso nearer than a fast hand.
TEST(BrakingEnvelope, EveryHumanCapsuleCounts) {
  Envelope f;
  const BrakingEnvelope e = f.make();
  f.v[5] = 0.628;  // T_s = 0.1 s, no capsule moves
  const double keep = f.ssm.constantTerms();
  const Vec3 torso = f.sphereAt(Vec3::UnitZ(), keep + 0.05), hand = f.sphereAt(-Vec3::UnitZ(), keep + 0.10);
  const std::vector<Capsule> human{{torso, torso, 0.02}, {hand, hand, 0.02}};
  EXPECT_FALSE(e.check(f.chain, f.q, f.v, {human[0]}, {Vec3::Zero()}, 0.0).stop) << "the torso alone";
  const EnvelopeCheck r = e.check(f.chain, f.q, f.v, human, {Vec3::Zero(), 2.0 * Vec3::UnitZ()}, 0.0);
  EXPECT_TRUE(r.stop);
  EXPECT_EQ(r.human, 1u);
}

TEST(BrakingEnvelope, WhatCannotBeEvaluatedStops) {
  Envelope f;
  const BrakingEnvelope e = f.make();
  const Vec3 c = f.sphereAt(Vec3::UnitZ(), 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(f.check(e, c).stop);
  EXPECT_TRUE(f.check(e, Vec3(nan, 0, 0)).stop);
  EXPECT_TRUE(f.check(e, c, Vec3(0, nan, 0)).stop);
  EXPECT_TRUE(f.check(e, c, Vec3::Zero(), nan).stop);
  EXPECT_TRUE(e.check(f.chain, f.q, f.v, {{c, c, 0.02}}, {}, 0.0).stop) << "no velocity for the capsule";
  Eigen::VectorXd bad = f.v;
  bad[2] = nan;
  EXPECT_TRUE(e.check(f.chain, f.q, bad, {{c, c, 0.02}}, {Vec3::Zero()}, 0.0).stop);
  EXPECT_FALSE(e.check(f.chain, f.q, f.v, {}, {}, 0.0).stop) << "nobody there";
}

TEST(BrakingEnvelope, RejectsInvalidParameters) {
  Envelope f;
  StoppingPerformance p;
  p.deceleration = Eigen::VectorXd::Constant(5, 1.0);
  EXPECT_THROW(BrakingEnvelope(p, {}, f.ssm, 6), std::invalid_argument);
  p.deceleration = Eigen::VectorXd::Constant(6, 1.0);
  p.deceleration[3] = 0.0;
  EXPECT_THROW(BrakingEnvelope(p, {}, f.ssm, 6), std::invalid_argument);
  p.deceleration[3] = 1.0;
  p.reaction_time = -1.0;
  EXPECT_THROW(BrakingEnvelope(p, {}, f.ssm, 6), std::invalid_argument);
  p.reaction_time = 0.0;
  EXPECT_THROW(BrakingEnvelope(p, {2.0, -1.0}, f.ssm, 6), std::invalid_argument);
  EXPECT_NO_THROW(BrakingEnvelope(p, {2.0, 0.0}, f.ssm, 6));
  EXPECT_THROW(BrakingEnvelope(p, {std::numeric_limits<double>::infinity(), 20.0}, f.ssm, 6), std::invalid_argument);
  EXPECT_NO_THROW(BrakingEnvelope(p, {}, f.ssm, 6));
}

}  // namespace
