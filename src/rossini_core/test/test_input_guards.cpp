// gtests of the input guards: FrozenInputDetector (identical samples with new stamps, the same sample seen again,
// off, bad counts) and RateLimiter (the sliding window).
#include "rossini_core/input_guards.h"

#include <gtest/gtest.h>

#include <vector>

using rossini_core::FrozenInputDetector;
using rossini_core::RateLimiter;

namespace {

std::uint64_t print(const std::vector<float>& v) { return FrozenInputDetector::fingerprint(v.data(), v.size() * 4); }

}  // namespace

TEST(FrozenInputDetector, IdenticalSamplesWithNewStampsFreezeAndNewDataThaws) {
  FrozenInputDetector d(3);
  const std::vector<float> a{1.0f, 2.0f, 3.0f}, b{1.0f, 2.0f, 3.0001f};
  EXPECT_FALSE(d.observe(0.0, print(a)));
  EXPECT_FALSE(d.observe(0.1, print(a)));
  EXPECT_EQ(d.repeats(), 2);
  EXPECT_TRUE(d.observe(0.2, print(a)));
  EXPECT_TRUE(d.observe(0.3, print(a)));
  EXPECT_EQ(d.repeats(), 4);
  EXPECT_FALSE(d.observe(0.4, print(b)));
  EXPECT_EQ(d.repeats(), 1);
}

TEST(FrozenInputDetector, TheSameSampleSeenAgainIsNotARepeat) {
  FrozenInputDetector d(2);
  const std::vector<float> a{4.0f, 5.0f};
  EXPECT_FALSE(d.observe(1.0, print(a)));
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(d.observe(1.0, print(a)));  // fused again at later updates
  EXPECT_TRUE(d.observe(1.1, print(a)));
}

TEST(FrozenInputDetector, NothingToJudgeRestartsTheCountAndZeroIsOff) {
  FrozenInputDetector d(2);
  EXPECT_FALSE(d.observe(0.0, 0));
  EXPECT_FALSE(d.observe(0.1, 0));
  EXPECT_FALSE(d.observe(0.2, 0));
  FrozenInputDetector off(0);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(off.observe(0.1 * i, 42));
  EXPECT_THROW(FrozenInputDetector(1), std::invalid_argument);
  EXPECT_THROW(FrozenInputDetector(-3), std::invalid_argument);
}

TEST(FrozenInputDetector, FingerprintSeesOneBitAndTheLength) {
  const std::vector<float> a{1.0f, 2.0f, 3.0f, 4.0f, 5.0f};
  std::vector<float> b = a;
  b[4] = 5.0000005f;  // the tail after the last whole 8 bytes
  EXPECT_NE(print(a), print(b));
  b = a;
  b[0] = 1.0000001f;
  EXPECT_NE(print(a), print(b));
  EXPECT_NE(FrozenInputDetector::fingerprint(a.data(), 16), FrozenInputDetector::fingerprint(a.data(), 20));
  EXPECT_EQ(print(a), print(std::vector<float>(a)));
  EXPECT_NE(print(a), 0u);
}

TEST(RateLimiter, AtMostMaxEventsInAnyWindow) {
  RateLimiter r(3, 1.0);
  EXPECT_TRUE(r.allow(0.0));
  EXPECT_TRUE(r.allow(0.1));
  EXPECT_TRUE(r.allow(0.2));
  EXPECT_FALSE(r.allow(0.3));  // a fourth within 1 s
  EXPECT_FALSE(r.allow(0.9));
  EXPECT_TRUE(r.allow(1.05));  // 0.0 left the window; the refused ones never counted
  EXPECT_FALSE(r.allow(1.08));
  EXPECT_TRUE(r.allow(1.15));
  EXPECT_THROW(RateLimiter(0, 1.0), std::invalid_argument);
  EXPECT_THROW(RateLimiter(5, 0.0), std::invalid_argument);
}
