/// Closed loop of the CBF controller with the simulated MiR100 + UR10e (rossini_sim::RobotSimulator at 500 Hz)
/// and randomized operators who lead it: each seed scripts an operator who walks to three random floor points
/// on his side of the robot at a random pace (0.3-1.0 m/s), always facing the robot's end effector with his
/// right arm held out, while R(t) changes once (0.6-1.0 m). Asserted in every cycle of every seed, on the simulator's
/// true state:
///  - safety: no link capsule closer to the operator's capsules than d_safe (6.24), with a 5 mm margin for the
///    discrete-time cycle (a safety slack, which the limits may force, is reported, not refused);
///  - human follow: the end effector within R(t) of his wrist (6.22), 2 cm margin, wherever the follow slack
///    was 0 over the preceding second; the report prints the largest slack used;
///  - the base never moves sideways (its command is along the heading, 6.26), and every QP was solved.
#include "rossini_mobile/cbf_controller.h"

#include "cbf_operator.h"

#include <rossini_core/description.h>
#include <rossini_sim/robot_simulator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

using rossini_core::Vec3;
using rossini_mobile::CbfController;
using rossini_mobile::CbfInputs;
using rossini_mobile::CbfOutput;

constexpr double kPeriod = 0.002;        // [s] 500 Hz (section 6.2.5)
constexpr double kDuration = 8.0;        // [s] per seed
constexpr double kSafetyMargin = 0.005;  // [m]
constexpr double kFollowMargin = 0.02;   // [m]

struct SeedResult {
  double min_safety_h = 1e9;        ///< [m] min over cycles of (true link-operator distance - d_safe)
  double max_follow_excess = -1e9;  ///< [m] max of |ee - wrist| - R where no follow slack in the last second
  double max_follow_slack = 0.0;
  double max_safety_slack = 0.0;
  double max_lateral = 0.0;  ///< [m/s] commanded base speed across the heading
  int failures = 0;
  std::string first_failure;
  double base_travel = 0.0;  ///< [m]
};

SeedResult runSeed(unsigned seed) {
  const auto model = rossini_core::loadRobotModel(ROSSINI_DESCRIPTION_DIR, "mir100_ur10e");
  const auto human = rossini_core::loadHumanModel(std::string(ROSSINI_DESCRIPTION_DIR) + "/human/human.yaml");
  CbfController controller(model, {});
  rossini_sim::RobotSimulator sim(rossini_sim::RobotSimulatorConfig::fromModel(model, model.chain(), 1.0 / kPeriod, 25),
                                  model.home);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);

  // He starts facing the end effector, his wrist about 0.45 m beyond it, stepping back until both the follow
  // and the safety CBFs hold with 5 cm to spare.
  const double R0 = 0.7 + 0.3 * U(rng), R1 = 0.6 + 0.4 * U(rng), t_R = 2.0 + 4.0 * U(rng);
  const Vec3 ee0 = controller.endEffector(sim.position());
  Vec3 at(ee0.x() + 0.9, ee0.y() - 0.21, 0.0);
  double yaw = M_PI;
  auto hMin = [&](const Vec3& p) {
    const auto d =
        controller.linkDistances(sim.position(), human.capsulesAt(rossini_mobile_test::operatorJoints(human, p, yaw)));
    return *std::min_element(d.begin(), d.end()) - controller.options().safety_distance;
  };
  while (hMin(at) < 0.05) at.x() += 0.01;
  // He leads: each next floor point lies 1-2.5 m from where he stands, in a direction within +-70 deg of the
  // one away from the robot's base (he does not walk through the robot; he may turn it around).
  auto nextWaypoint = [&]() {
    const double away = std::atan2(at.y() - sim.position()(1), at.x() - sim.position()(0));
    const double bearing = away + (2.0 * U(rng) - 1.0) * 70.0 * M_PI / 180.0, range = 1.0 + 1.5 * U(rng);
    return Vec3(at.x() + range * std::cos(bearing), at.y() + range * std::sin(bearing), 0.0);
  };
  const std::size_t legs = 3;
  const double pace = 0.3 + 0.7 * U(rng);

  SeedResult result;
  std::vector<Vec3> joints = rossini_mobile_test::operatorJoints(human, at, yaw), before = joints;
  Eigen::VectorXd u_act = Eigen::VectorXd::Zero(8);
  double speed = 0.0, last_follow_slack_time = -1e9;
  std::size_t next = 0;
  Vec3 waypoint = nextWaypoint();
  const Vec3 base0(sim.position()(0), sim.position()(1), 0.0);
  for (int step = 0; step * kPeriod < kDuration; ++step) {
    const double t = step * kPeriod;
    // The operator: accelerates (1 m/s^2) toward the next waypoint after a 1 s pause, turns toward the end
    // effector at up to 2 rad/s.
    if (t > 1.0 && next < legs) {
      const Vec3 to = waypoint - at;
      const double dist = to.norm();
      const double target = std::min(pace, std::sqrt(2.0 * 1.0 * dist));
      speed = std::clamp(target, speed - 1.0 * kPeriod, speed + 1.0 * kPeriod);
      if (dist < 0.05) {
        ++next;
        waypoint = nextWaypoint();
        speed = 0.0;
      } else {
        at += std::min(dist, speed * kPeriod) * to / dist;
      }
    }
    const Vec3 ee = controller.endEffector(sim.position());
    const double face = std::atan2(ee.y() - at.y(), ee.x() - at.x());
    yaw += std::clamp(std::remainder(face - yaw, 2.0 * M_PI), -2.0 * kPeriod, 2.0 * kPeriod);
    before = joints;
    joints = rossini_mobile_test::operatorJoints(human, at, yaw);
    const double ramp = std::clamp(t - t_R, 0.0, 1.0);
    const double R = R0 + (R1 - R0) * ramp, R_dot = (t > t_R && t < t_R + 1.0) ? R1 - R0 : 0.0;

    CbfInputs in;
    in.q = sim.position();
    in.u_act = u_act;
    in.u_des = Eigen::VectorXd::Zero(8);
    in.human = rossini_mobile_test::operatorState(human, joints, before, kPeriod, R, R_dot);
    const CbfOutput out = controller.step(in);
    if (!out.ok && result.failures++ == 0) result.first_failure = out.error;

    // The truth at this cycle's state.
    const auto d = controller.linkDistances(in.q, in.human.capsules);
    result.min_safety_h =
        std::min(result.min_safety_h, *std::min_element(d.begin(), d.end()) - controller.options().safety_distance);
    for (const auto& row : out.safety) result.max_safety_slack = std::max(result.max_safety_slack, row.slack);
    if (out.follow.slack > 1e-6) last_follow_slack_time = t;
    result.max_follow_slack = std::max(result.max_follow_slack, out.follow.slack);
    if (t - last_follow_slack_time > 1.0)
      result.max_follow_excess = std::max(result.max_follow_excess, (ee - in.human.follow_center).norm() - R);
    const double theta = in.q(2);
    result.max_lateral =
        std::max(result.max_lateral, std::abs(-std::sin(theta) * out.q_dot(0) + std::cos(theta) * out.q_dot(1)));

    const std::vector<double> command(out.q_dot.data(), out.q_dot.data() + out.q_dot.size());
    if (!sim.commandVelocity(command).accepted) ++result.failures;
    sim.step();
    u_act = Eigen::VectorXd(8);
    u_act << sim.baseBodyVelocity().x(), sim.baseBodyVelocity().z(), sim.velocity().tail(6);
  }
  result.base_travel = (Vec3(sim.position()(0), sim.position()(1), 0.0) - base0).norm();
  return result;
}

TEST(CbfClosedLoop, RandomizedLeadingOperatorsNeverViolateSafetyAndAreFollowed) {
  const int seeds = 100;
  double worst_safety = 1e9, worst_follow = -1e9, max_follow_slack = 0.0, max_safety_slack = 0.0, travel = 0.0;
  for (int s = 1; s <= seeds; ++s) {
    const SeedResult r = runSeed(static_cast<unsigned>(s));
    EXPECT_EQ(r.failures, 0) << "seed " << s << ": " << r.first_failure;
    EXPECT_GE(r.min_safety_h, -kSafetyMargin) << "seed " << s << ": a link within d_safe of the operator";
    EXPECT_LE(r.max_follow_excess, kFollowMargin) << "seed " << s << ": the end effector left the sphere";
    EXPECT_LT(r.max_lateral, 1e-12) << "seed " << s << ": the base was commanded sideways";
    worst_safety = std::min(worst_safety, r.min_safety_h);
    worst_follow = std::max(worst_follow, r.max_follow_excess);
    max_follow_slack = std::max(max_follow_slack, r.max_follow_slack);
    max_safety_slack = std::max(max_safety_slack, r.max_safety_slack);
    travel += r.base_travel;
  }
  std::printf(
      "%d operators, %.0f s each: min (distance - d_safe) %.4f m, max (|ee - wrist| - R) without follow slack "
      "%.4f m, largest follow slack %.4f m/s, largest safety slack %.4f m/s, mean base travel %.2f m\n",
      seeds, kDuration, worst_safety, worst_follow, max_follow_slack, max_safety_slack, travel / seeds);
  EXPECT_GT(travel / seeds, 0.5) << "the operators hardly led the robot anywhere";
}

}  // namespace
