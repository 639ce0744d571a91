// ExecutionController (one control cycle of section 3.4.2) in closed loop with the simulated UR10e of the
// lab cell (rossini_sim::RobotSimulator at 500 Hz): it follows a planned trajectory to its goal, stops on
// every bad input in the same cycle, never exceeds v_max toward an approaching human, and stops inside
// the protective separation distance.
#include "rossini_execution/dynamic_planner.h"
#include "rossini_execution/execution_controller.h"

#include "lab_fixture.h"

#include <rossini_sim/robot_simulator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace rossini_execution;
using rossini_core::Vec3;
using rossini_execution_test::Lab;

namespace {

constexpr double kPeriod = 0.002;  // [s] 500 Hz

struct Loop {
  explicit Loop(bool retreat_in_protective_stop = false, double speed_limit_margin = 0.0)
      : options(makeOptions(lab, retreat_in_protective_stop, speed_limit_margin)),
        controller(lab.model.chain(), lab.arm.base_pose.isometry(), options) {}
  Lab lab;
  Eigen::VectorXd a = lab.cell.task("4").goals.back(), b = lab.cell.task("8").goals.back();
  ExecutionControllerOptions options;
  ExecutionController controller;
  rossini_sim::RobotSimulator robot{
      rossini_sim::RobotSimulatorConfig::fromModel(lab.model, lab.checker.chain(), 1.0 / kPeriod, 25), a};
  double t = 0.0;
  SeparationInput separation = SeparationInput::clear(0.0);
  HumanShells shells{0.0, true, "", {}, {}};

  static ExecutionControllerOptions makeOptions(const Lab& lab, bool retreat_in_protective_stop,
                                                double speed_limit_margin) {
    ExecutionControllerOptions o = lab.controllerOptions(kPeriod);
    o.retreat_in_protective_stop = retreat_in_protective_stop;
    o.speed_limit_margin = speed_limit_margin;
    return o;
  }

  JointTrajectory plan() {
    JointSpacePlanner planner(lab.checker, {1.0, 0.005, true});
    DynamicPlannerOptions o;
    o.qd_max = options.limits.qd_max;
    o.qdd_max = options.limits.qdd_max;
    DynamicPlanner dp(lab.checker, planner, o);
    EXPECT_EQ(dp.start(robot.position(), b), "");
    return dp.trajectory();
  }

  ControlOutput cycle() {
    ControlInputs in;
    in.time = t;
    in.q = robot.position();
    in.q_dot = robot.velocity();
    separation.stamp = t;
    shells.stamp = t;
    in.separation = separation;
    in.shells = shells;
    const ControlOutput out = controller.step(in);
    robot.commandVelocity(std::vector<double>(out.q_dot_cmd.data(), out.q_dot_cmd.data() + out.q_dot_cmd.size()));
    robot.step();
    t += kPeriod;
    return out;
  }
};

}  // namespace

// Position feedback that overshoots every cycle (K T_r > 1) is refused: at K T_r = 2 (20 1/s at the Whirlpool arm's
// T_r = 100 ms) the arm oscillated about each goal and never reached it.
TEST(ExecutionController, RefusesAFeedbackGainThatOvershootsAtTheControlPeriod) {
  Lab lab;
  ExecutionControllerOptions o = lab.controllerOptions(0.1);
  o.tracking_gain = 20.0;
  try {
    o.validate(lab.model.chain().dof());
    ADD_FAILURE() << "K T_r = 2 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("tracking_gain", 0), 0u) << e.what();
  }
  o.tracking_gain = 10.0;
  EXPECT_NO_THROW(o.validate(lab.model.chain().dof()));
  EXPECT_THROW(ExecutionController(lab.model.chain(), lab.arm.base_pose.isometry(),
                                   [&] {
                                     ExecutionControllerOptions bad = o;
                                     bad.tracking_gain = 11.0;
                                     return bad;
                                   }()),
               std::invalid_argument);
}

TEST(ExecutionController, FollowsThePlannedTrajectoryToTheGoal) {
  seedPlanner(3);
  Loop loop;
  const JointTrajectory traj = loop.plan();
  loop.controller.follow(traj);
  ControlOutput out;
  int cycles = 0;
  for (; cycles < 5000 && !out.finished; ++cycles) {
    out = loop.cycle();
    ASSERT_EQ(out.hold_reason, "") << "cycle " << cycles;
    // Nothing but the robot's own limits may slow it down: the time-optimal law rides the acceleration
    // limits, which the measured velocity exceeds by a hair at some cycles.
    if (out.s < traj.endTime() - 0.01) {  // at the very end the nominal speed drops faster than one period can follow
      ASSERT_GT(out.scaling.alpha, 0.98) << out.scaling.binding << " at cycle " << cycles << ", s = " << out.s << " of "
                                         << traj.endTime();
    }
    ASSERT_EQ(out.scaling.binding.find("iso:"), std::string::npos) << out.scaling.binding;
  }
  ASSERT_TRUE(out.finished);
  EXPECT_LT((loop.robot.position() - loop.b).cwiseAbs().maxCoeff(), loop.options.goal_tolerance);
  // With alpha = 1 the robot keeps the nominal time law: it arrives within a few cycles of its duration.
  EXPECT_NEAR(cycles * kPeriod, traj.endTime(), 0.1);
}

TEST(ExecutionController, EveryBadInputStopsInTheSameCycle) {
  seedPlanner(3);
  Loop loop;
  loop.controller.follow(loop.plan());
  for (int i = 0; i < 200; ++i) loop.cycle();  // moving now
  ASSERT_GT(loop.robot.velocity().norm(), 0.1);
  auto expectStop = [&](const std::string& needle) {
    const ControlOutput out = loop.cycle();
    EXPECT_EQ(out.q_dot_cmd.norm(), 0.0) << needle;
    EXPECT_EQ(out.scaling.alpha, 0.0) << needle;
    EXPECT_NE(out.hold_reason.find(needle), std::string::npos) << "'" << out.hold_reason << "' should name " << needle;
    EXPECT_FALSE(out.scaling.beta) << "an input fault is no reason to replan";
  };
  loop.separation.stop = true;
  loop.separation.reason = "contact";
  expectStop("RS4 stop: contact");
  loop.separation = SeparationInput::clear(0.0, 0.0);
  loop.separation.valid = false;
  loop.separation.stop = true;
  loop.separation.reason = "camera cam_nw is silent";
  expectStop("cam_nw");
  loop.separation = SeparationInput::clear(0.0, std::nan(""));
  expectStop("delta_s is not finite");
  loop.separation = SeparationInput::clear(0.0);
  loop.shells.valid = false;
  loop.shells.reason = "skeleton stale";
  expectStop("skeleton stale");
  loop.shells = {0.0, true, "", {{{0, 0, 1}, {0, 0, std::nan("")}, 0.1}}, {rossini_core::Vec3::Zero()}};
  expectStop("not finite");
  loop.shells = {0.0, true, "", {}, {}};
  // stale: the separation stamp stays behind
  ControlInputs in;
  in.time = loop.t;
  in.q = loop.robot.position();
  in.q_dot = loop.robot.velocity();
  in.separation = SeparationInput::clear(loop.t - 0.5);
  in.shells = HumanShells{loop.t, true, "", {}, {}};
  ControlOutput out = loop.controller.step(in);
  EXPECT_EQ(out.q_dot_cmd.norm(), 0.0);
  EXPECT_NE(out.hold_reason.find("stale"), std::string::npos) << out.hold_reason;
  in.separation.reset();
  out = loop.controller.step(in);
  EXPECT_NE(out.hold_reason.find("no RS4 separation"), std::string::npos) << out.hold_reason;
  in.separation = SeparationInput::clear(loop.t);
  in.q[2] = std::nan("");
  out = loop.controller.step(in);
  EXPECT_EQ(out.q_dot_cmd.norm(), 0.0);
  EXPECT_NE(out.hold_reason.find("NaN"), std::string::npos) << out.hold_reason;
  // Inputs good again: the robot resumes along the same trajectory.
  loop.separation = SeparationInput::clear(0.0);
  const double s_before = loop.controller.s();
  for (int i = 0; i < 50; ++i) out = loop.cycle();
  EXPECT_EQ(out.hold_reason, "");
  EXPECT_GT(loop.controller.s(), s_before);
}

TEST(ExecutionController, ApproachingHumanNeverSeesTheRobotFasterThanVmax) {
  seedPlanner(3);
  Loop loop;
  const JointTrajectory traj = loop.plan();
  loop.controller.follow(traj);
  // A forearm-sized capsule moves at 1.0 m/s from 1 m in front of the tool's mid-way position toward it and
  // stops 0.3 m short of it, when the nominal trajectory would be there.
  const double T = traj.endTime();
  const rossini_core::Vec3 target =
      loop.lab.arm.base_pose.isometry() * loop.lab.checker.chain().tipPose(traj.position(0.5 * T)).translation();
  const rossini_core::Vec3 start = target + rossini_core::Vec3(0.0, -1.0, 0.0);
  const rossini_core::Vec3 v(0.0, 1.0, 0.0);
  const double depart = std::max(0.0, 0.5 * T - 1.0);
  int limited = 0, stops = 0;
  double closest = 1e9;
  for (int i = 0; i < 2500; ++i) {
    const double travelled = std::clamp(loop.t - depart, 0.0, 0.7);
    const rossini_core::Vec3 c = start + rossini_core::Vec3(0.0, travelled, 0.0);
    loop.shells.capsules = {{c - rossini_core::Vec3(0.15, 0, 0), c + rossini_core::Vec3(0.15, 0, 0), 0.06}};
    loop.shells.velocities = {travelled > 0.0 && travelled < 0.7 ? v : rossini_core::Vec3::Zero()};
    const ControlOutput out = loop.cycle();
    ASSERT_EQ(out.points.size(), out.scaling.velocity_toward_human.size());
    for (std::size_t k = 0; k < out.points.size(); ++k) {
      ASSERT_LE(out.scaling.velocity_toward_human[k], out.points[k].v_max + 1e-9)
          << out.points[k].name << " at t=" << loop.t;
      closest = std::min(closest, out.points[k].distance);
    }
    if (out.scaling.binding.find("iso:") != std::string::npos) ++limited;
    if (out.protective_stop) {
      ++stops;
      EXPECT_EQ(out.q_dot_cmd.norm(), 0.0);
    }
  }
  EXPECT_GT(limited + stops, 0) << "the human must have slowed or stopped the robot (closest " << closest << " m)";
  EXPECT_GT(closest, 0.0) << "the robot must never touch the capsule";
  RecordProperty("iso_bound_cycles", limited);
  RecordProperty("protective_stop_cycles", stops);
}

TEST(ExecutionController, InsideTheProtectiveDistanceTheRobotHoldsOrOnlyRetreats) {
  // A small capsule 0.12 or 0.17 m from the moving tool, in 6 directions: inside the protective separation
  // distance (C + Z_r = 0.22 m) of some control points. The default protective stop zeroes the command in
  // every case and the robot comes to rest. With retreat_in_protective_stop, while the stop holds, no point
  // inside its protective distance (v_max = 0) moves toward the capsule and no point exceeds its row of
  // (3.16); the robot either retreats (its closest distance grows) or comes to rest; both happen among the
  // placements, and in some retreats a far point moves toward the capsule while the near ones leave (the
  // second motion the stop tries).
  int moved = 0, held = 0, far_point_approached = 0;
  for (const bool retreat : {false, true}) {
    for (int k = 0; k < 12; ++k) {
      rossini_core::Vec3 dir = rossini_core::Vec3::Zero();
      dir[k % 3] = (k / 3) % 2 ? -1.0 : 1.0;
      const double offset = k < 6 ? 0.12 : 0.17;
      SCOPED_TRACE(std::string(retreat ? "retreat" : "hold") + ", placement " + std::to_string(k));
      seedPlanner(3);
      Loop loop(retreat);
      loop.controller.follow(loop.plan());
      for (int i = 0; i < 150; ++i) loop.cycle();  // 0.3 s: the robot is moving
      const rossini_core::Vec3 tool =
          loop.lab.arm.base_pose.isometry() * loop.lab.checker.chain().tipPose(loop.robot.position()).translation();
      const rossini_core::Vec3 c = tool + offset * dir;
      loop.shells.capsules = {{c, c, 0.02}};
      loop.shells.velocities = {rossini_core::Vec3::Zero()};
      ControlOutput out = loop.cycle();
      bool inside = false;
      double closest = 1e9;
      for (const auto& p : out.points)
        inside |= p.distance < loop.options.ssm.constantTerms(), closest = std::min(closest, p.distance);
      if (!inside) continue;
      ASSERT_TRUE(out.protective_stop);
      if (!retreat) {
        EXPECT_EQ(out.q_dot_cmd.norm(), 0.0);
        continue;
      }
      // 0.6 s of the protective stop: the robot brakes, then retreats or rests.
      const double first_closest = closest;
      double travelled_in_stop = 0.0, closest_in_stop = closest;
      bool approached = false;
      for (int i = 0; i < 300; ++i) {
        const Eigen::VectorXd q0 = loop.robot.position();
        out = loop.cycle();
        if (!out.protective_stop) break;
        for (std::size_t j = 0; j < out.points.size(); ++j) {
          const double toward = out.scaling.velocity_toward_human[j];
          EXPECT_LE(toward, std::max(0.0, out.points[j].v_max) + 1e-9) << out.points[j].name;
          if (out.points[j].distance < loop.options.ssm.constantTerms()) {
            EXPECT_LE(toward, 1e-9) << out.points[j].name;
          }
          approached |= toward > 1e-3;
        }
        if (out.q_dot_cmd.norm() > 0.0) travelled_in_stop += (loop.robot.position() - q0).norm();
        closest = 1e9;
        for (const auto& p : out.points) closest = std::min(closest, p.distance);
        closest_in_stop = std::min(closest_in_stop, closest);
      }
      if (travelled_in_stop > 1e-3 && closest > first_closest) ++moved, far_point_approached += approached;
      if (loop.robot.velocity().norm() < 1e-6) ++held;
    }
  }
  EXPECT_GT(moved, 0) << "no placement let the robot retreat";
  EXPECT_GT(held, 0) << "no placement held the robot";
  EXPECT_GT(far_point_approached, 0) << "no retreat let a far point move toward the capsule";
  RecordProperty("retreating_placements", moved);
  RecordProperty("held_placements", held);
}

TEST(ExecutionController, AHandShootingOutAtAPassingLinkFindsItAtRest) {
  // Issue 22 in closed loop: an operator stands still beside the robot's way, his hand (true radius 0.05 m,
  // shell padded by 0.05 m) hanging 0.30-0.45 m beside the tool's path; when the tool comes within
  // `trigger` of the hand, the hand goes for it at 18 m/s^2 up to 2 m/s (ISO 13855's hand speed). At rest, a
  // measured speed of zero let the old stop (v_h (T_r + T_s) + C + Z_d + Z_r with the measured v_h) wait
  // until C + Z_d + Z_r: too late for a robot passing at speed. The robot must be at rest at every contact,
  // and the hand must get there (the test means something).
  int reached = 0, placements = 0;
  for (const double side : {0.30, 0.45}) {
    for (const double trigger : {side + 0.05, side + 0.3}) {
      for (int k = 0; k < 4; ++k) {
        SCOPED_TRACE("side " + std::to_string(side) + " m, trigger " + std::to_string(trigger) + " m, direction " +
                     std::to_string(k));
        seedPlanner(3);
        Loop loop;
        const JointTrajectory trajectory = loop.plan();
        loop.controller.follow(trajectory);
        const auto& chain = loop.lab.checker.chain();
        const Eigen::Isometry3d base = loop.lab.arm.base_pose.isometry();
        // Beside the tool's position half way, across its motion there.
        const double tm = 0.5 * trajectory.endTime();
        const Vec3 p0 = base * chain.tipPose(trajectory.position(tm)).translation();
        const Vec3 p1 = base * chain.tipPose(trajectory.position(tm + 0.01)).translation();
        const Vec3 motion = (p1 - p0).normalized();
        Vec3 across = motion.cross(Vec3::UnitZ()).normalized();
        if (k % 2) across = -across;
        if (k >= 2) across = (across + motion.cross(across)).normalized();
        Vec3 hand = p0 + side * across, velocity = Vec3::Zero();
        bool going = false;
        double closest = 1e9;
        ++placements;
        for (int i = 0; i < 2500; ++i) {
          const Vec3 tool = base * chain.tipPose(loop.robot.position()).translation();
          going |= (tool - hand).norm() < trigger;
          if (going) {
            const Vec3 to = tool - hand;
            const Vec3 wanted = to.normalized() * std::min(2.0, to.norm() / kPeriod);
            const Vec3 dv = wanted - velocity;
            velocity += dv.norm() <= 18.0 * kPeriod ? dv : Vec3(dv.normalized() * 18.0 * kPeriod);
            hand += velocity * kPeriod;
          }
          loop.shells.capsules = {{hand, hand, 0.10}};
          loop.shells.velocities = {velocity};
          std::vector<rossini_core::Capsule> links = chain.capsules(loop.robot.position());
          for (auto& c : links) c.a = base * c.a, c.b = base * c.b;
          const double d = rossini_core::minimumDistance(links, {{hand, hand, 0.05}}).closest.distance;
          closest = std::min(closest, d);
          const bool moving = loop.robot.velocity().cwiseAbs().maxCoeff() > 1e-3;
          if (d <= 0.0) {
            ASSERT_FALSE(moving) << "contact while the robot moves at t = " << loop.t;
          }
          loop.cycle();
        }
        if (closest <= 0.0) ++reached;
      }
    }
  }
  EXPECT_GT(reached, placements / 2) << "the hand rarely reached the robot";
  RecordProperty("placements_reached", reached);
}

TEST(ExecutionController, SpeedLimitMarginShiftsTheIsoRowsOutward) {
  // speed_limit_margin m: every point's v_max is eq. 3.14 at its distance minus m, so the rows stop the robot
  // m outside the protective distance (the protective stop, which here also holds the fast robot, does not
  // depend on the margin). A small capsule above the moving tool, placed so that the closest point lies inside
  // the margin beyond C + Z_d + Z_r.
  const double margin = 0.05;
  bool placed = false;
  for (double offset = 0.25; offset < 0.45 && !placed; offset += 0.01) {
    seedPlanner(3);
    Loop loop(false, margin);
    loop.controller.follow(loop.plan());
    for (int i = 0; i < 150; ++i) loop.cycle();
    const rossini_core::Vec3 tool =
        loop.lab.arm.base_pose.isometry() * loop.lab.checker.chain().tipPose(loop.robot.position()).translation();
    const rossini_core::Vec3 c = tool + rossini_core::Vec3(0.0, 0.0, offset);
    loop.shells.capsules = {{c, c, 0.02}};
    loop.shells.velocities = {rossini_core::Vec3::Zero()};
    const ControlOutput out = loop.cycle();
    double closest = 1e9;
    for (const auto& p : out.points) closest = std::min(closest, p.distance);
    const double c_z = loop.options.ssm.constantTerms();
    if (!(closest > c_z + 0.005 && closest < c_z + margin - 0.005)) continue;
    placed = true;
    for (std::size_t k = 0; k < out.points.size(); ++k) {
      const auto& p = out.points[k];
      EXPECT_NEAR(p.v_max, rossini_core::maxRobotSpeed(p.distance - margin, p.human_speed, loop.options.ssm), 1e-12)
          << p.name;
      EXPECT_LE(out.scaling.velocity_toward_human[k], p.v_max + 1e-9) << p.name;
      if (p.distance == closest) {
        EXPECT_EQ(p.v_max, 0.0) << p.name;
        EXPECT_GT(rossini_core::maxRobotSpeed(p.distance, p.human_speed, loop.options.ssm), 0.1) << p.name;
      }
    }
  }
  EXPECT_TRUE(placed) << "test setup: no offset put the closest point inside the margin";
}

TEST(ExecutionController, RS4ClosestPairAloneBoundsTheSpeedTowardTheHuman) {
  // Shells off: RS4's closest pair is the only channel. A hand (a point) approaches the moving tool at 1 m/s and
  // stops 0.3 m short of where the nominal path would take it; each cycle RS4's Separation is the exact closest pair
  // between the hand and the robot capsules, 50 ms old. The row "rs4:<link>" must be there, with v_max of eq. 3.14
  // at d_min - separation_distance_margin and T_r + age + frame period, and the closest point's commanded speed
  // toward the hand (n_RH^T J q_dot_cmd) must never exceed it. The rows' human speed is max(RS4's, ISO 13855's
  // 2.0 m/s) (human_bound).
  seedPlanner(3);
  Loop loop;
  loop.options.use_shells = false;
  loop.controller = ExecutionController(loop.lab.model.chain(), loop.lab.arm.base_pose.isometry(), loop.options);
  const JointTrajectory traj = loop.plan();
  loop.controller.follow(traj);
  const double T = traj.endTime();
  const Eigen::Isometry3d base = loop.lab.arm.base_pose.isometry();
  const rossini_core::KinematicChain chain = loop.lab.model.chain();
  const rossini_core::Vec3 target = base * loop.lab.checker.chain().tipPose(traj.position(0.5 * T)).translation();
  const rossini_core::Vec3 start = target + rossini_core::Vec3(0.0, -1.0, 0.0);
  const double depart = std::max(0.0, 0.5 * T - 1.0), age = 0.05;
  int rows = 0, bound = 0;
  double closest = 1e9;
  for (int i = 0; i < 2500; ++i) {
    const double travelled = std::clamp(loop.t - depart, 0.0, 0.7);
    const rossini_core::Vec3 hand = start + rossini_core::Vec3(0.0, travelled, 0.0);
    const auto robot = chain.capsules(loop.robot.position());
    rossini_core::Capsule point{base.inverse() * hand, base.inverse() * hand, 0.0};
    std::vector<rossini_core::Capsule> moving;
    for (std::size_t k = 0; k < robot.size(); ++k)
      if (chain.linkCapsules()[k].segment != rossini_core::LinkCapsule::kRoot) moving.push_back(robot[k]);
    const auto pair = rossini_core::minimumDistance(moving, {point});
    loop.separation.min_distance = pair.closest.distance;
    loop.separation.closest_robot_point = base * pair.closest.on_first;
    loop.separation.direction = base.linear() * pair.closest.direction;
    loop.separation.human_speed =
        travelled > 0.0 && travelled < 0.7 ? -(base.linear() * pair.closest.direction).y() : 0.0;
    loop.separation.human_speed = std::max(0.0, loop.separation.human_speed);
    ControlInputs in;
    in.time = loop.t;
    in.q = loop.robot.position();
    in.q_dot = loop.robot.velocity();
    SeparationInput sep = loop.separation;
    sep.stamp = loop.t - age;
    in.separation = sep;
    const ControlOutput out = loop.controller.step(in);
    loop.robot.commandVelocity(std::vector<double>(out.q_dot_cmd.data(), out.q_dot_cmd.data() + out.q_dot_cmd.size()));
    loop.robot.step();
    loop.t += kPeriod;
    closest = std::min(closest, pair.closest.distance);
    ASSERT_EQ(out.points.size(), 3u) << "three rows from RS4's closest pair (its point and the link's axis ends)";
    rossini_core::SsmParameters ssm = loop.options.ssm;
    ssm.reaction_time += age + loop.options.separation_frame_period;
    for (const ControlPoint& p : out.points) {
      ++rows;
      ASSERT_EQ(p.name.rfind("rs4:", 0), 0u) << p.name;
      ASSERT_NEAR(
          p.v_max,
          rossini_core::maxRobotSpeed(pair.closest.distance - loop.options.separation_distance_margin,
                                      std::max(loop.separation.human_speed, loop.options.human_bound.max_speed), ssm),
          1e-12);
      ASSERT_LE((p.jacobian * out.q_dot_cmd)(0), p.v_max + 1e-9) << "t=" << loop.t;
      if (out.scaling.binding == "iso:" + p.name) ++bound;
    }
  }
  EXPECT_GT(bound, 0) << "the RS4 row must have slowed the robot (closest " << closest << " m)";
  EXPECT_GT(closest, loop.options.ssm.constantTerms()) << "the robot stays outside C + Z_d + Z_r";
  RecordProperty("rs4_row_cycles", rows);
  RecordProperty("rs4_row_bound_cycles", bound);
}

TEST(ExecutionController, RS4PerLinkSeparationGivesOneRowPerMovingLinkAndUnknownLinksStop) {
  seedPlanner(3);
  Loop loop;
  loop.controller.follow(loop.plan());
  for (int i = 0; i < 100; ++i) loop.cycle();
  const rossini_core::KinematicChain chain = loop.lab.model.chain();
  const Eigen::Isometry3d base = loop.lab.arm.base_pose.isometry();
  const auto capsules = chain.capsules(loop.robot.position());
  // A human voxel 0.5 m above every link's first capsule point: each moving link gets its row.
  SeparationInput sep = loop.separation;
  sep.human_speed = 0.4;
  std::size_t moving = 0;
  for (std::size_t k = 0; k < capsules.size(); ++k) {
    LinkSeparationInput l;
    l.link = chain.linkCapsules()[k].link;
    l.distance = 0.5;
    l.robot_point = base * capsules[k].a;
    l.direction = base.linear() * Vec3::UnitZ();
    sep.links.push_back(l);
    if (chain.linkCapsules()[k].segment != rossini_core::LinkCapsule::kRoot) ++moving;
  }
  const double age = 0.03;
  sep.stamp = loop.t - age;
  std::size_t unknown = 0;
  const auto rows = loop.controller.separationPoints(sep, loop.robot.position(), loop.t, {}, &unknown);
  EXPECT_EQ(unknown, 0u);
  ASSERT_EQ(rows.size(), 3 * moving) << "three rows per moving link (RS4's point, the axis ends), none for the base";
  rossini_core::SsmParameters ssm = loop.options.ssm;
  ssm.reaction_time += age + loop.options.separation_frame_period;
  for (const auto& r : rows) {
    EXPECT_EQ(r.name.rfind("rs4:", 0), 0u);
    EXPECT_NEAR(r.v_max,
                rossini_core::maxRobotSpeed(0.5 - loop.options.separation_distance_margin,
                                            std::max(0.4, loop.options.human_bound.max_speed), ssm),
                1e-12);
  }
  // An entry with no human voxel (distance +inf) gives no row; a link the chain does not have stops the robot.
  sep.links.back().distance = std::numeric_limits<double>::infinity();  // the last link moves
  EXPECT_EQ(loop.controller.separationPoints(sep, loop.robot.position(), loop.t).size(), 3 * moving - 3);
  sep.links.push_back(sep.links.back());
  sep.links.back().link = "gripper_of_another_robot";
  loop.separation = sep;
  loop.separation.stamp = loop.t;
  ControlInputs in;
  in.time = loop.t;
  in.q = loop.robot.position();
  in.q_dot = loop.robot.velocity();
  in.separation = loop.separation;
  in.shells = loop.shells;
  in.shells->stamp = loop.t;
  const ControlOutput out = loop.controller.step(in);
  EXPECT_EQ(out.q_dot_cmd.norm(), 0.0);
  EXPECT_EQ(out.hold_cause, HoldCause::Separation);
  EXPECT_NE(out.hold_reason.find("gripper_of_another_robot"), std::string::npos) << out.hold_reason;
}

TEST(ExecutionController, ReplaceKeepsTheTrajectoryTimeAndClearHolds) {
  seedPlanner(3);
  Loop loop;
  const JointTrajectory traj = loop.plan();
  loop.controller.follow(traj);
  for (int i = 0; i < 100; ++i) loop.cycle();
  const double s = loop.controller.s();
  EXPECT_NEAR(s, 100 * kPeriod, 1e-3);
  loop.controller.replace(traj);
  EXPECT_EQ(loop.controller.s(), s);
  loop.controller.hold("replanning failed: test");
  EXPECT_EQ(loop.cycle().hold_reason, "replanning failed: test");
  loop.controller.hold("");
  // An external hold (the hold service) is independent of hold(""): it holds until released, keeping s.
  loop.controller.externalHold("held by the test");
  loop.controller.hold("");
  const double s_held = loop.controller.s();
  ControlOutput held = loop.cycle();
  EXPECT_EQ(held.hold_cause, HoldCause::External);
  EXPECT_EQ(held.hold_reason, "held by the test");
  EXPECT_EQ(held.q_dot_cmd.norm(), 0.0);
  EXPECT_EQ(loop.controller.s(), s_held);
  loop.controller.releaseExternalHold();
  EXPECT_FALSE(loop.controller.externallyHeld());
  EXPECT_EQ(loop.cycle().hold_cause, HoldCause::None);
  loop.controller.clear();
  const ControlOutput out = loop.cycle();
  EXPECT_EQ(out.q_dot_cmd.norm(), 0.0);
  EXPECT_EQ(out.hold_reason, "idle: no trajectory");
}

// dynamic_reconfigure's alpha_min reaches the running controller: set at run time, the controller runs on exactly as
// one configured with it from the start (the same alpha and beta in every cycle, with a forearm that slows and stops
// the robot), and alpha is the same as with the default (alpha_min is the threshold of beta, eq. 3.21, nothing
// else); a value outside [0, 1) is refused and changes nothing.
TEST(ExecutionController, AlphaMinIsSetAtRunTime) {
  seedPlanner(3);
  Loop low, switched, configured;
  configured.options.limits.alpha_min = 0.9;
  configured.controller =
      ExecutionController(configured.lab.model.chain(), configured.lab.arm.base_pose.isometry(), configured.options);
  const JointTrajectory traj = low.plan();
  for (Loop* loop : {&low, &switched, &configured}) loop->controller.follow(traj);
  const double T = traj.endTime();
  const rossini_core::Vec3 target =
      low.lab.arm.base_pose.isometry() * low.lab.checker.chain().tipPose(traj.position(0.5 * T)).translation();
  const rossini_core::Vec3 start = target + rossini_core::Vec3(0.0, -1.0, 0.0);
  const double depart = std::max(0.0, 0.5 * T - 1.0);
  int beta_cycles = 0;
  for (int i = 0; i < 2500; ++i) {
    if (i == 50) switched.controller.setAlphaMin(0.9);
    const double travelled = std::clamp(low.t - depart, 0.0, 0.7);
    const rossini_core::Vec3 c = start + rossini_core::Vec3(0.0, travelled, 0.0);
    for (Loop* loop : {&low, &switched, &configured}) {
      loop->shells.capsules = {{c - rossini_core::Vec3(0.15, 0, 0), c + rossini_core::Vec3(0.15, 0, 0), 0.06}};
      loop->shells.velocities = {travelled > 0.0 && travelled < 0.7 ? rossini_core::Vec3(0.0, 1.0, 0.0)
                                                                    : rossini_core::Vec3::Zero()};
    }
    const ControlOutput a = low.cycle(), b = switched.cycle(), c9 = configured.cycle();
    ASSERT_EQ(a.scaling.alpha, b.scaling.alpha) << "cycle " << i;
    ASSERT_EQ(b.scaling.alpha, c9.scaling.alpha) << "cycle " << i;
    if (i >= 50) {
      ASSERT_EQ(b.scaling.beta, c9.scaling.beta) << "cycle " << i;
    }
    ASSERT_TRUE(!b.scaling.beta || b.scaling.alpha <= 0.9) << "cycle " << i;
    beta_cycles += b.scaling.beta;
  }
  EXPECT_GT(beta_cycles, 0) << "test setup: the forearm never raised beta";
  EXPECT_THROW(switched.controller.setAlphaMin(1.0), std::invalid_argument);
  EXPECT_THROW(switched.controller.setAlphaMin(-0.1), std::invalid_argument);
  EXPECT_EQ(switched.controller.options().limits.alpha_min, 0.9);
}
