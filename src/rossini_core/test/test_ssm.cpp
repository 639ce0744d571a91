#include "rossini_core/ssm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using rossini_core::maxRobotSpeed;
using rossini_core::protectiveSeparationDistance;
using rossini_core::ssmPreset;

TEST(Ssm, Figure32Values) {
  const auto p = ssmPreset("fig3_2");
  // Hand computation (see ssm.h): sqrt(4 + (7.5*0.002)^2 + 2*0.7*7.5) - 0.015 - 2 = 1.79292 m/s.
  EXPECT_NEAR(maxRobotSpeed(2.0, 2.0, p), std::sqrt(4.0 + 0.000225 + 10.5) - 0.015 - 2.0, 1e-12);
  EXPECT_NEAR(maxRobotSpeed(2.0, 2.0, p), 1.793, 5e-4);
  EXPECT_EQ(maxRobotSpeed(1.3, 2.0, p), 0.0);
  EXPECT_EQ(maxRobotSpeed(1.0, 2.0, p), 0.0);
  // At 3 m: sqrt(4 + 2.25e-4 + 2*1.7*7.5) - 2.015
  EXPECT_NEAR(maxRobotSpeed(3.0, 2.0, p), std::sqrt(4.0 + 0.000225 + 25.5) - 2.015, 1e-12);
}

TEST(Ssm, Table43Preset) {
  const auto p = ssmPreset("table4_3");
  EXPECT_DOUBLE_EQ(p.max_deceleration, 3.71);
  EXPECT_DOUBLE_EQ(p.constantTerms(), 0.22);
  // Static human at 0.5 m: v = sqrt((a Tr)^2 + 2 * 0.28 * a) - a Tr
  const double aTr = 3.71 * 0.002;
  EXPECT_NEAR(maxRobotSpeed(0.5, 0.0, p), std::sqrt(aTr * aTr + 2 * 0.28 * 3.71) - aTr, 1e-12);
  EXPECT_THROW(ssmPreset("nope"), std::invalid_argument);
}

TEST(Ssm, PrbtSection35Preset) {
  const auto p = ssmPreset("prbt_sec3_5");
  EXPECT_NEAR(p.max_deceleration, 3.49 * 0.44, 0.005);  // 1.5356, rounded to 1.54
  EXPECT_DOUBLE_EQ(p.reaction_time, 0.05);
  EXPECT_DOUBLE_EQ(p.constantTerms(), 0.22);
  // A standing human 0.1 m beyond C + Z_d + Z_r: sqrt((a T_r)^2 + 2 a 0.1) - a T_r, about 0.48 m/s, below
  // the 0.69 m/s the flange sweeps at; with table4_3 the same distance allows about 0.85 m/s.
  const double aTr = 1.54 * 0.05;
  EXPECT_NEAR(maxRobotSpeed(0.32, 0.0, p), std::sqrt(aTr * aTr + 0.2 * 1.54) - aTr, 1e-12);
  EXPECT_LT(maxRobotSpeed(0.32, 0.0, p), 0.5);
  EXPECT_GT(maxRobotSpeed(0.32, 0.0, ssmPreset("table4_3")), 0.8);
}

TEST(Ssm, ReactionTimeIsAtLeastTheCommandPeriod) {
  const auto t43 = ssmPreset("table4_3");  // T_r = 2 ms
  // Schindler (position set-points every 20 ms): T_r becomes 20 ms, the rest of Table 4.3 stays.
  const auto p = rossini_core::ssmForCommandPeriod(t43, 0.02);
  EXPECT_DOUBLE_EQ(p.reaction_time, 0.02);
  EXPECT_DOUBLE_EQ(p.max_deceleration, t43.max_deceleration);
  EXPECT_DOUBLE_EQ(p.constantTerms(), t43.constantTerms());
  // The longer reaction allows less speed at the same distance: v_h T_r and a T_r grow (eq. 3.14).
  EXPECT_LT(maxRobotSpeed(0.6, 1.6, p), maxRobotSpeed(0.6, 1.6, t43));
  // A preset T_r longer than the period is kept (the PRBT's 50 ms at a 500 Hz loop); the UR10e's 2 ms at 500 Hz too.
  EXPECT_DOUBLE_EQ(rossini_core::ssmForCommandPeriod(ssmPreset("prbt_sec3_5"), 0.002).reaction_time, 0.05);
  EXPECT_DOUBLE_EQ(rossini_core::ssmForCommandPeriod(t43, 0.002).reaction_time, 0.002);
  EXPECT_THROW(rossini_core::ssmForCommandPeriod(t43, 0.0), std::invalid_argument);
  EXPECT_THROW(rossini_core::ssmForCommandPeriod(t43, std::nan("")), std::invalid_argument);
}

TEST(Ssm, MaxSpeedInvertsTheProtectiveDistance) {
  // v_max is the robot speed at which S_p equals the separation (eq. 3.4 = separation).
  for (const auto& name : rossini_core::ssmPresetNames()) {
    const auto p = ssmPreset(name);
    for (double vh : {0.0, 0.5, 1.6, 2.0}) {
      for (double d = p.constantTerms() + 0.05; d < 4.0; d += 0.25) {
        const double v = maxRobotSpeed(d, vh, p);
        if (v > 0.0) {
          EXPECT_NEAR(protectiveSeparationDistance(vh, v, p), d, 1e-9) << name << " vh=" << vh << " d=" << d;
        }
      }
    }
  }
}

TEST(Ssm, MonotonicInDistanceAndHumanSpeed) {
  const auto p = ssmPreset("fig3_2");
  double prev = 0.0;
  for (double d = 0.0; d < 5.0; d += 0.01) {
    const double v = maxRobotSpeed(d, 2.0, p);
    EXPECT_GE(v, prev - 1e-12) << "d=" << d;
    EXPECT_GE(v, 0.0);
    prev = v;
  }
  for (double d = 1.5; d < 5.0; d += 0.5) EXPECT_GT(maxRobotSpeed(d, 0.5, p), maxRobotSpeed(d, 2.0, p));
}

TEST(Ssm, FailSafeOnBadInput) {
  const auto p = ssmPreset("fig3_2");
  EXPECT_EQ(maxRobotSpeed(std::numeric_limits<double>::quiet_NaN(), 0.0, p), 0.0);
  EXPECT_EQ(maxRobotSpeed(2.0, std::numeric_limits<double>::quiet_NaN(), p), 0.0);
  EXPECT_EQ(maxRobotSpeed(std::numeric_limits<double>::infinity(), 0.0, p), 0.0);
  // A human moving away counts as standing still (conservative).
  EXPECT_DOUBLE_EQ(maxRobotSpeed(2.0, -1.0, p), maxRobotSpeed(2.0, 0.0, p));
  rossini_core::SsmParameters bad = p;
  bad.max_deceleration = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
  EXPECT_NO_THROW(p.validate());
}
