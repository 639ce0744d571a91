#include "rossini_sim/robot_simulator.h"

#include <rossini_core/description.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using rossini_sim::RobotSimulator;
using rossini_sim::RobotSimulatorConfig;

constexpr double kTol = 1e-9;

RobotSimulatorConfig configOf(const std::string& model_name, double rate, int watchdog_cycles) {
  const rossini_core::RobotModel model = rossini_core::loadRobotModel(ROSSINI_DESCRIPTION_DIR, model_name);
  return RobotSimulatorConfig::fromModel(model, model.chain(), rate, watchdog_cycles);
}

Eigen::VectorXd homeOf(const std::string& model_name) {
  return rossini_core::loadRobotModel(ROSSINI_DESCRIPTION_DIR, model_name).home;
}

/// Steps once and checks every limit against the previous state.
void stepAndCheckLimits(RobotSimulator& sim) {
  const Eigen::VectorXd q_before = sim.position(), qd_before = sim.velocity();
  sim.step();
  const RobotSimulatorConfig& c = sim.config();
  for (Eigen::Index j = 0; j < q_before.size(); ++j) {
    ASSERT_LE(std::abs(sim.velocity()(j)), c.max_velocity(j) + kTol) << c.joint_names[j];
    ASSERT_LE(std::abs(sim.velocity()(j) - qd_before(j)), c.max_acceleration(j) * c.period + kTol) << c.joint_names[j];
    ASSERT_GE(sim.position()(j), c.lower(j)) << c.joint_names[j];
    ASSERT_LE(sim.position()(j), c.upper(j)) << c.joint_names[j];
  }
}

/// A 2-joint arm with tight position limits, for limit tests.
RobotSimulatorConfig tightConfig(int watchdog_cycles = 1000) {
  RobotSimulatorConfig c;
  c.joint_names = {"j1", "j2"};
  c.lower = Eigen::Vector2d(-0.5, -1.0);
  c.upper = Eigen::Vector2d(0.5, 1.0);
  c.max_velocity = Eigen::Vector2d(2.0, 1.0);
  c.max_acceleration = Eigen::Vector2d(5.0, 3.0);
  c.period = 0.002;
  c.watchdog_cycles = watchdog_cycles;
  return c;
}

TEST(RobotSimulator, StepVelocityCommandRespectsVelocityAndAccelerationLimits) {
  RobotSimulator sim(configOf("ur10e", 500.0, 25), Eigen::VectorXd::Zero(6));
  const std::vector<double> step(sim.dof(), 10.0);  // far above every velocity limit
  for (int i = 0; i < 375; ++i) {
    ASSERT_TRUE(sim.commandVelocity(step).accepted);
    stepAndCheckLimits(sim);
  }
  // After 0.75 s at 6.28 rad/s^2 from q = 0 every joint runs at its velocity limit (<= 3.14 rad/s) and is
  // still far enough (>= 1.5 rad) from its position limit not to brake yet.
  for (Eigen::Index j = 0; j < sim.velocity().size(); ++j)
    EXPECT_NEAR(sim.velocity()(j), sim.config().max_velocity(j), 1e-9);
}

TEST(RobotSimulator, RampVelocityCommandRespectsLimits) {
  RobotSimulator sim(configOf("panda", 1000.0, 25), homeOf("panda"));
  const double vmax = sim.config().max_velocity.maxCoeff();
  for (int i = 0; i < 3000; ++i) {
    const double ramp = -1.5 * vmax + 3.0 * vmax * i / 3000.0;  // crosses every velocity limit
    ASSERT_TRUE(sim.commandVelocity(std::vector<double>(sim.dof(), ramp)).accepted);
    stepAndCheckLimits(sim);
  }
}

TEST(RobotSimulator, StopsAtPositionLimitsWithinTheAccelerationLimit) {
  RobotSimulator sim(tightConfig(), Eigen::Vector2d::Zero());
  for (int i = 0; i < 3000; ++i) {
    ASSERT_TRUE(sim.commandVelocity({10.0, -10.0}).accepted);
    stepAndCheckLimits(sim);
  }
  EXPECT_NEAR(sim.position()(0), 0.5, 1e-3);
  EXPECT_NEAR(sim.position()(1), -1.0, 1e-3);
  EXPECT_NEAR(sim.velocity().norm(), 0.0, 1e-9);
}

TEST(RobotSimulator, PositionCommandArrivesAndStopsOnTarget) {
  RobotSimulator sim(tightConfig(), Eigen::Vector2d::Zero());
  for (int i = 0; i < 2000; ++i) {
    ASSERT_TRUE(sim.commandPosition({0.4, -0.7}).accepted);
    stepAndCheckLimits(sim);
  }
  EXPECT_NEAR(sim.position()(0), 0.4, 1e-6);
  EXPECT_NEAR(sim.position()(1), -0.7, 1e-6);
  EXPECT_NEAR(sim.velocity().norm(), 0.0, 1e-6);
}

TEST(RobotSimulator, StreamedSetPointsMoveSmoothlyWithAPositionPeriod) {
  // The execution layer's position interface (eq. 3.20): q + qdot T_r every T_r = 20 ms (10 steps of 2 ms), qdot
  // ramped up to 0.3 rad/s in 0.2 s. Returns the joint's slowest and fastest speed over the last 0.6 s.
  const auto stream = [](double position_period) {
    RobotSimulatorConfig c = tightConfig();
    c.position_period = position_period;
    RobotSimulator sim(c, Eigen::Vector2d(-0.4, 0.0));
    double slowest = std::numeric_limits<double>::infinity(), fastest = 0.0;
    for (int k = 0; k < 50; ++k) {
      const double qdot = 0.3 * std::min(1.0, k / 10.0);
      EXPECT_TRUE(sim.commandPosition({sim.position()(0) + qdot * 0.02, 0.0}).accepted);
      for (int i = 0; i < 10; ++i) {
        stepAndCheckLimits(sim);
        if (k >= 20) {
          slowest = std::min(slowest, sim.velocity()(0));
          fastest = std::max(fastest, sim.velocity()(0));
        }
      }
    }
    return std::make_pair(slowest, fastest);
  };
  // Interpolated over the period: the commanded speed, constant.
  const auto smooth = stream(0.02);
  EXPECT_NEAR(smooth.first, 0.3, 1e-6);
  EXPECT_NEAR(smooth.second, 0.3, 1e-6);
  // Point to point: every set-point is approached so that the joint can stop on it (sqrt(2 a e) with e = 6 mm
  // is 0.24 rad/s), so the joint never reaches the commanded speed.
  const auto slow = stream(0.0);
  EXPECT_LT(slow.second, 0.25);
}

TEST(RobotSimulator, PositionCommandOutsideTheLimitsIsRefused) {
  RobotSimulator sim(tightConfig(), Eigen::Vector2d::Zero());
  const auto result = sim.commandPosition({0.6, 0.0});
  EXPECT_FALSE(result.accepted);
  EXPECT_NE(result.error.find("outside the limits"), std::string::npos) << result.error;
  EXPECT_NE(result.error.find("j1"), std::string::npos) << result.error;
}

TEST(RobotSimulator, WatchdogStopsAfterTheConfiguredCyclesAtTheDecelerationLimit) {
  const int watchdog = 10;
  RobotSimulator sim(tightConfig(watchdog), Eigen::Vector2d(-0.45, -0.9));
  for (int i = 0; i < 200; ++i) {
    sim.commandVelocity({1.0, 0.5});
    sim.step();
  }
  ASSERT_NEAR(sim.velocity()(0), 1.0, 1e-12);
  // No more commands: the last one is used for `watchdog` steps in total, then the robot brakes.
  for (int i = 1; i < watchdog; ++i) {
    ASSERT_FALSE(sim.jointWatchdogExpired()) << "step " << i;
    sim.step();
    ASSERT_NEAR(sim.velocity()(0), 1.0, 1e-12) << "step " << i;
  }
  EXPECT_TRUE(sim.jointWatchdogExpired());
  sim.step();
  EXPECT_NEAR(sim.velocity()(0), 1.0 - 5.0 * 0.002, 1e-12);
  const double dv0 = 5.0 * 0.002, dv1 = 3.0 * 0.002;
  int braking_steps = 0;
  while (sim.velocity().cwiseAbs().maxCoeff() > 0.0 && braking_steps < 1000) {
    const Eigen::VectorXd before = sim.velocity();
    sim.step();
    ++braking_steps;
    // Decelerates exactly at the limit until zero.
    EXPECT_NEAR(sim.velocity()(0), std::max(0.0, before(0) - dv0), 1e-12);
    EXPECT_NEAR(sim.velocity()(1), std::max(0.0, before(1) - dv1), 1e-12);
  }
  // From 1 rad/s at 5 rad/s^2: at rest 0.2 s (100 steps) after the watchdog expired.
  EXPECT_NEAR(braking_steps + 1, 1.0 / dv0, 1.0);
  const Eigen::VectorXd stopped = sim.position();
  for (int i = 0; i < 100; ++i) sim.step();
  EXPECT_EQ(sim.position(), stopped);
}

TEST(RobotSimulator, WatchdogFirstBrakingStepIsRightAfterTheConfiguredCycles) {
  const int watchdog = 5;
  RobotSimulator sim(tightConfig(watchdog), Eigen::Vector2d(-0.45, 0.0));
  for (int i = 0; i < 200; ++i) {
    sim.commandVelocity({1.0, 0.0});
    sim.step();
  }
  sim.commandVelocity({1.0, 0.0});  // the last fresh command
  for (int i = 0; i < watchdog; ++i) sim.step();
  EXPECT_NEAR(sim.velocity()(0), 1.0, 1e-12);
  sim.step();
  EXPECT_NEAR(sim.velocity()(0), 1.0 - 5.0 * 0.002, 1e-12);
}

TEST(RobotSimulator, NanInfAndWrongLengthCommandsAreRefusedAndTheRobotHolds) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::vector<double> command;
    std::string expected;
  };
  const std::vector<Case> cases = {{{nan, 0.0}, "not finite"},
                                   {{0.0, inf}, "not finite"},
                                   {{1.0}, "has 1 values, the robot has 2 joints"},
                                   {{1.0, 1.0, 1.0}, "has 3 values"}};
  for (const Case& c : cases) {
    for (const bool position : {false, true}) {
      RobotSimulator sim(tightConfig(), Eigen::Vector2d(-0.3, 0.0));
      for (int i = 0; i < 100; ++i) {
        sim.commandVelocity({0.8, 0.4});
        sim.step();
      }
      const auto result = position ? sim.commandPosition(c.command) : sim.commandVelocity(c.command);
      ASSERT_FALSE(result.accepted);
      EXPECT_NE(result.error.find(c.expected), std::string::npos) << result.error;
      // Holds: the speed never grows and reaches zero at the deceleration limit.
      for (int i = 0; i < 200; ++i) {
        const Eigen::VectorXd before = sim.velocity();
        stepAndCheckLimits(sim);
        ASSERT_LE(sim.velocity()(0), before(0) + 1e-15);
        ASSERT_LE(sim.velocity()(1), before(1) + 1e-15);
      }
      EXPECT_EQ(sim.velocity().norm(), 0.0);
    }
  }
}

TEST(RobotSimulator, NeverMovesOnBadInputFromRest) {
  RobotSimulator sim(configOf("ur10e", 500.0, 25), homeOf("ur10e"));
  std::vector<double> bad(sim.dof(), 0.5);
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 100; ++i) {
    EXPECT_FALSE(sim.commandVelocity(bad).accepted);
    sim.step();
  }
  EXPECT_EQ(sim.position(), homeOf("ur10e"));
}

TEST(RobotSimulator, DiffDriveCannotMoveSideways) {
  RobotSimulator sim(configOf("mir100_ur10e", 500.0, 25), homeOf("mir100_ur10e"));
  const auto sideways = sim.commandBaseVelocity(0.0, 0.5, 0.0);
  EXPECT_FALSE(sideways.accepted);
  EXPECT_NE(sideways.error.find("sideways"), std::string::npos) << sideways.error;

  // A joint velocity command asking for pure base_y motion at heading 0 leaves the base at rest.
  std::vector<double> lateral(sim.dof(), 0.0);
  lateral[1] = 0.5;
  for (int i = 0; i < 200; ++i) {
    ASSERT_TRUE(sim.commandVelocity(lateral).accepted);
    sim.step();
  }
  EXPECT_NEAR(sim.position()(0), 0.0, 1e-12);
  EXPECT_NEAR(sim.position()(1), 0.0, 1e-12);

  // Driving on an arc: every displacement is along the (mid-step) heading, never across it.
  for (int i = 0; i < 2000; ++i) {
    ASSERT_TRUE(sim.commandBaseVelocity(0.8, 0.0, 0.6).accepted);
    const Eigen::VectorXd before = sim.position();
    sim.step();
    const Eigen::VectorXd after = sim.position();
    const double yaw_mid = 0.5 * (before(2) + after(2));
    const Eigen::Vector2d displacement = after.head<2>() - before.head<2>();
    ASSERT_NEAR(-std::sin(yaw_mid) * displacement.x() + std::cos(yaw_mid) * displacement.y(), 0.0, 1e-12);
    ASSERT_NEAR(sim.baseBodyVelocity().y(), 0.0, 0.0);
    ASSERT_LE(std::abs(sim.baseBodyVelocity().x()), 1.5 + kTol);
  }
  EXPECT_NEAR(sim.baseBodyVelocity().x(), 0.8, 1e-9);
  EXPECT_GT(sim.position().head<2>().norm(), 0.5);
}

TEST(RobotSimulator, OmniBaseMovesSidewaysWithinItsAccelerationLimit) {
  RobotSimulator sim(configOf("mpo500_ur10e", 500.0, 25), homeOf("mpo500_ur10e"));
  const double max_dv = sim.config().base.max_linear_acceleration * sim.config().period;
  for (int i = 0; i < 500; ++i) {
    ASSERT_TRUE(sim.commandBaseVelocity(0.0, 0.3, 0.0).accepted);
    const Eigen::Vector3d before = sim.baseBodyVelocity();
    sim.step();
    ASSERT_LE((sim.baseBodyVelocity() - before).head<2>().norm(), max_dv + kTol);
  }
  EXPECT_NEAR(sim.position()(0), 0.0, 1e-12);
  EXPECT_GT(sim.position()(1), 0.2);
  EXPECT_NEAR(sim.velocity()(1), 0.3, 1e-9);
}

// The MPO-500 takes base commands at 50 Hz under the 500 Hz arm (thesis 6.1.4, robots/mpo500_ur10e.yaml): a base
// command is held until the base's next 20 ms tick, an arm joint follows its command at once.
TEST(RobotSimulator, ABaseWithItsOwnCommandRateHoldsEachCommandUntilItsNextTick) {
  RobotSimulator sim(configOf("mpo500_ur10e", 500.0, 25), homeOf("mpo500_ur10e"));
  ASSERT_DOUBLE_EQ(sim.config().base.command_rate, 50.0);
  std::vector<double> v(sim.dof(), 0.0);
  for (int i = 0; i < 3; ++i) sim.step();  // steps 0-2: at rest; the base's ticks are steps 0, 10, 20, ...
  v[0] = 0.5;                              // base x
  v[3] = 0.2;                              // shoulder pan
  for (int step = 3; step < 25; ++step) {
    ASSERT_TRUE(sim.commandVelocity(v).accepted);
    sim.step();
    EXPECT_GT(sim.velocity()(3), 0.0) << "the arm follows at once, step " << step;
    if (step < 10)
      EXPECT_EQ(sim.velocity()(0), 0.0) << "the base holds the last command it took (zero), step " << step;
    else
      EXPECT_GT(sim.velocity()(0), 0.0) << "the base took the command at its tick 10, step " << step;
  }
  // A stop command at step 25 reaches the base at its tick 30: it accelerates on until then.
  const double before = sim.velocity()(0);
  std::fill(v.begin(), v.end(), 0.0);
  for (int step = 25; step < 30; ++step) {
    ASSERT_TRUE(sim.commandVelocity(v).accepted);
    sim.step();
  }
  EXPECT_GT(sim.velocity()(0), before) << "the base still accelerates on its held command";
  const double before_tick = sim.velocity()(0);
  ASSERT_TRUE(sim.commandVelocity(v).accepted);
  sim.step();  // step 30, the base's tick
  EXPECT_LT(sim.velocity()(0), before_tick) << "the base brakes from its tick on";
}

TEST(RobotSimulator, MobilePositionCommandMustKeepTheBaseWhereItIs) {
  const Eigen::VectorXd home = homeOf("mir100_ur10e");
  RobotSimulator sim(configOf("mir100_ur10e", 500.0, 25), home);
  std::vector<double> goal(home.data(), home.data() + home.size());
  goal[4] += 0.2;  // shoulder_lift
  ASSERT_TRUE(sim.commandPosition(goal).accepted);
  goal[0] = 1.0;  // base_x: the base is driven through its Twist
  const auto result = sim.commandPosition(goal);
  EXPECT_FALSE(result.accepted);
  EXPECT_NE(result.error.find("base_x_joint"), std::string::npos) << result.error;
}

TEST(RobotSimulator, BaseWatchdogStopsTheBase) {
  RobotSimulator sim(configOf("mir100_ur10e", 500.0, 10), homeOf("mir100_ur10e"));
  for (int i = 0; i < 500; ++i) {
    sim.commandBaseVelocity(1.0, 0.0, 0.0);
    sim.step();
  }
  ASSERT_NEAR(sim.baseBodyVelocity().x(), 1.0, 1e-9);
  for (int i = 0; i < 10; ++i) sim.step();
  EXPECT_TRUE(sim.baseWatchdogExpired());
  const double max_dv = sim.config().base.max_linear_acceleration * sim.config().period;
  double previous = sim.baseBodyVelocity().x();
  for (int i = 0; i < 400; ++i) {
    sim.step();
    ASSERT_NEAR(sim.baseBodyVelocity().x(), std::max(0.0, previous - max_dv), 1e-9);
    previous = sim.baseBodyVelocity().x();
  }
  EXPECT_EQ(sim.baseBodyVelocity().x(), 0.0);
}

TEST(RobotSimulator, RejectsInconsistentConfiguration) {
  RobotSimulatorConfig c = tightConfig();
  c.max_acceleration(1) = 0.0;
  EXPECT_THROW(RobotSimulator(c, Eigen::Vector2d::Zero()), std::invalid_argument);
  EXPECT_THROW(RobotSimulator(tightConfig(), Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
