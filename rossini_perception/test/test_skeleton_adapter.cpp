// SkeletonAdapter: a tracker's list of points → HumanSkeleton, with finite-difference velocities; every refusal
// names its fault and leaves the adapter as it was.
#include "rossini_perception/skeleton_adapter.h"

#include <rossini_core/description.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using rossini_core::Vec3;
using rossini_perception::SkeletonAdapter;

namespace {
const std::vector<std::string> kModelJoints =
    rossini_core::loadHumanModel(std::string(ROSSINI_DESCRIPTION_DIR) + "/human/human.yaml").joints;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(SkeletonAdapter, RefusesNamesTheModelDoesNotHave) {
  EXPECT_THROW(SkeletonAdapter({}, kModelJoints), std::invalid_argument);
  try {
    SkeletonAdapter({"pelvis", "left_wrist"}, kModelJoints);
    FAIL() << "an unknown joint was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "'left_wrist' is not a joint of the human model")) << e.what();
  }
  try {
    SkeletonAdapter({"pelvis", "l_wrist", "pelvis"}, kModelJoints);
    FAIL() << "a repeated joint was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "'pelvis' is named twice")) << e.what();
  }
  EXPECT_THROW(SkeletonAdapter({"pelvis"}, kModelJoints, 0.0), std::invalid_argument);
}

TEST(SkeletonAdapter, VelocitiesAreFiniteDifferencesOfConsecutiveSamples) {
  SkeletonAdapter a({"pelvis", "r_wrist"}, kModelJoints, 0.1);
  SkeletonAdapter::Sample s = a.convert(1.0, {Vec3(0, 0, 1), Vec3(0.3, -0.2, 1.0)});
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_EQ(s.names, (std::vector<std::string>{"pelvis", "r_wrist"}));
  EXPECT_TRUE(s.velocities.empty()) << "the first sample has nothing to differ from";
  s = a.convert(1.01, {Vec3(0.01, 0, 1), Vec3(0.3, -0.2, 1.02)});
  ASSERT_TRUE(s.ok) << s.error;
  ASSERT_EQ(s.velocities.size(), 2u);
  EXPECT_NEAR((s.velocities[0] - Vec3(1.0, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((s.velocities[1] - Vec3(0, 0, 2.0)).norm(), 0.0, 1e-9);
  s = a.convert(1.5, {Vec3(0.01, 0, 1), Vec3(0.3, -0.2, 1.02)});
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_TRUE(s.velocities.empty()) << "0.49 s since the last sample is more than max_gap";
}

TEST(SkeletonAdapter, MalformedSamplesAreRefusedAndForgotten) {
  SkeletonAdapter a({"pelvis", "r_wrist"}, kModelJoints);
  ASSERT_TRUE(a.convert(1.0, {Vec3(0, 0, 1), Vec3(0.3, -0.2, 1.0)}).ok);
  SkeletonAdapter::Sample s = a.convert(1.01, {Vec3(0, 0, 1)});
  EXPECT_FALSE(s.ok);
  EXPECT_TRUE(contains(s.error, "1 entries, expected 2")) << s.error;
  s = a.convert(1.01, {Vec3(0, 0, 1), Vec3(0.3, std::nan(""), 1.0)});
  EXPECT_FALSE(s.ok);
  EXPECT_TRUE(contains(s.error, "r_wrist (entry 1) is not finite")) << s.error;
  s = a.convert(1.0, {Vec3(0, 0, 1), Vec3(0.3, -0.2, 1.0)});
  EXPECT_FALSE(s.ok);
  EXPECT_TRUE(contains(s.error, "does not advance")) << s.error;
  // The refused samples left no trace: the next velocity differs from the sample at 1.0 s.
  s = a.convert(1.02, {Vec3(0.02, 0, 1), Vec3(0.3, -0.2, 1.0)});
  ASSERT_TRUE(s.ok) << s.error;
  ASSERT_EQ(s.velocities.size(), 2u);
  EXPECT_NEAR(s.velocities[0].x(), 1.0, 1e-9);
}
