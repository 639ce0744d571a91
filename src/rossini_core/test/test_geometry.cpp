#include "rossini_core/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using rossini_core::Capsule;
using rossini_core::Vec3;

namespace {

/// Minimum distance between two segments by dense sampling of both parameters.
double sampledSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, int n = 300) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const Vec3 p = p0 + (p1 - p0) * (double(i) / n);
    for (int j = 0; j <= n; ++j) {
      const Vec3 q = q0 + (q1 - q0) * (double(j) / n);
      best = std::min(best, (p - q).norm());
    }
  }
  return best;
}

void expectConsistent(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const auto r = rossini_core::closestPointsOfSegments(p0, p1, q0, q1);
  // The reported points lie on the segments at the reported parameters and realize the distance.
  EXPECT_GE(r.s, 0.0);
  EXPECT_LE(r.s, 1.0);
  EXPECT_GE(r.t, 0.0);
  EXPECT_LE(r.t, 1.0);
  EXPECT_NEAR((r.on_first - (p0 + r.s * (p1 - p0))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.on_second - (q0 + r.t * (q1 - q0))).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.distance, (r.on_first - r.on_second).norm(), 1e-12);
  // Sampling can only find a larger or equal value; it overestimates by at most half a grid step.
  const int n = 300;
  const double sampled = sampledSegmentDistance(p0, p1, q0, q1, n);
  const double grid = ((p1 - p0).norm() + (q1 - q0).norm()) / n;
  EXPECT_LE(r.distance, sampled + 1e-9);
  EXPECT_GE(r.distance, sampled - grid);
}

}  // namespace

TEST(PointSegment, ClampsToEndsAndProjectsInside) {
  const Vec3 a(0, 0, 0), b(1, 0, 0);
  auto r = rossini_core::closestPointOnSegment(Vec3(0.5, 2, 0), a, b);
  EXPECT_NEAR(r.distance, 2.0, 1e-12);
  EXPECT_NEAR(r.t, 0.5, 1e-12);
  r = rossini_core::closestPointOnSegment(Vec3(-1, 0, 0), a, b);
  EXPECT_NEAR(r.distance, 1.0, 1e-12);
  EXPECT_EQ(r.t, 0.0);
  r = rossini_core::closestPointOnSegment(Vec3(3, 0, 4), a, b);
  EXPECT_NEAR(r.distance, std::sqrt(4.0 + 16.0), 1e-12);
  EXPECT_EQ(r.t, 1.0);
  // Degenerate segment: the point a.
  r = rossini_core::closestPointOnSegment(Vec3(0, 3, 4), a, a);
  EXPECT_NEAR(r.distance, 5.0, 1e-12);
}

TEST(SegmentSegment, RandomCasesMatchDenseSampling) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rv = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  for (int k = 0; k < 60; ++k) expectConsistent(rv(), rv(), rv(), rv());
}

TEST(SegmentSegment, ParallelAndCollinear) {
  // Parallel, offset by 1 in y, overlapping in x.
  auto r = rossini_core::closestPointsOfSegments(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 0), Vec3(3, 1, 0));
  EXPECT_NEAR(r.distance, 1.0, 1e-12);
  expectConsistent(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 0), Vec3(3, 1, 0));
  // Parallel, not overlapping: distance between the near ends.
  r = rossini_core::closestPointsOfSegments(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1, 0), Vec3(3, 1, 0));
  EXPECT_NEAR(r.distance, std::sqrt(2.0), 1e-12);
  expectConsistent(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1, 0), Vec3(3, 1, 0));
  // Anti-parallel.
  expectConsistent(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0.5, 0), Vec3(0.5, 0.5, 0));
  // Collinear, overlapping: distance 0.
  r = rossini_core::closestPointsOfSegments(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0));
  EXPECT_NEAR(r.distance, 0.0, 1e-12);
  // Collinear, disjoint.
  r = rossini_core::closestPointsOfSegments(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1.5, 0, 0), Vec3(3, 0, 0));
  EXPECT_NEAR(r.distance, 0.5, 1e-12);
  // Nearly parallel (the denominator is tiny but not zero).
  expectConsistent(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1 + 1e-9, 0));
}

TEST(SegmentSegment, TouchingIntersectingAndDegenerate) {
  // Sharing an end point.
  auto r = rossini_core::closestPointsOfSegments(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0));
  EXPECT_NEAR(r.distance, 0.0, 1e-12);
  // Crossing in the middle.
  r = rossini_core::closestPointsOfSegments(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 1, 0));
  EXPECT_NEAR(r.distance, 0.0, 1e-12);
  EXPECT_NEAR(r.s, 0.5, 1e-12);
  EXPECT_NEAR(r.t, 0.5, 1e-12);
  // T-junction: end point of one touching the interior of the other.
  r = rossini_core::closestPointsOfSegments(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 0, 0), Vec3(0.3, 0, 1));
  EXPECT_NEAR(r.distance, 0.0, 1e-12);
  // Skew lines, closest points inside both.
  r = rossini_core::closestPointsOfSegments(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 1), Vec3(0, 1, 1));
  EXPECT_NEAR(r.distance, 1.0, 1e-12);
  // Both degenerate, one degenerate.
  r = rossini_core::closestPointsOfSegments(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(3, 4, 0));
  EXPECT_NEAR(r.distance, 5.0, 1e-12);
  expectConsistent(Vec3(0.2, 0.3, 0.1), Vec3(0.2, 0.3, 0.1), Vec3(-1, 0, 0), Vec3(1, 0.5, 0));
  expectConsistent(Vec3(-1, 0, 0), Vec3(1, 0.5, 0), Vec3(0.2, 0.3, 0.1), Vec3(0.2, 0.3, 0.1));
}

TEST(CapsuleDistance, SurfaceDistancePointsAndDirection) {
  const Capsule a{Vec3(0, 0, 0), Vec3(0, 0, 1), 0.1};
  const Capsule b{Vec3(1, -1, 0.5), Vec3(1, 1, 0.5), 0.2};
  const auto d = rossini_core::capsuleDistance(a, b);
  EXPECT_NEAR(d.distance, 1.0 - 0.1 - 0.2, 1e-12);
  EXPECT_NEAR((d.direction - Vec3(1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.on_first - Vec3(0.1, 0, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.on_second - Vec3(0.8, 0, 0.5)).norm(), 0.0, 1e-12);
  // Overlap gives a negative distance (penetration).
  const Capsule c{Vec3(0.15, -1, 0.5), Vec3(0.15, 1, 0.5), 0.1};
  EXPECT_NEAR(rossini_core::capsuleDistance(a, c).distance, 0.15 - 0.2, 1e-12);
}

TEST(CapsuleDistance, IntersectingAxesStillGiveAUnitDirection) {
  const Capsule a{Vec3(-1, 0, 0), Vec3(1, 0, 0), 0.1};
  const Capsule b{Vec3(0, -1, 0), Vec3(0, 1, 0), 0.1};
  const auto d = rossini_core::capsuleDistance(a, b);
  EXPECT_NEAR(d.distance, -0.2, 1e-12);
  EXPECT_NEAR(d.direction.norm(), 1.0, 1e-12);
  EXPECT_NEAR(d.direction.dot(Vec3(1, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(d.direction.dot(Vec3(0, 1, 0)), 0.0, 1e-12);
  // Collinear overlapping axes: direction perpendicular to the axis.
  const Capsule c{Vec3(0.5, 0, 0), Vec3(2, 0, 0), 0.1};
  const auto e = rossini_core::capsuleDistance(a, c);
  EXPECT_NEAR(e.direction.norm(), 1.0, 1e-12);
  EXPECT_NEAR(e.direction.x(), 0.0, 1e-12);
}

TEST(CapsuleDistance, RandomCasesMatchSampledSurfaces) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.01, 0.2);
  for (int k = 0; k < 40; ++k) {
    const Capsule a{Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)), r(rng)};
    const Capsule b{Vec3(u(rng), u(rng), u(rng)) + Vec3(2, 0, 0), Vec3(u(rng), u(rng), u(rng)) + Vec3(2, 0, 0), r(rng)};
    const auto d = rossini_core::capsuleDistance(a, b);
    const double axes = sampledSegmentDistance(a.a, a.b, b.a, b.b, 200);
    const double grid = ((a.b - a.a).norm() + (b.b - b.a).norm()) / 200;
    EXPECT_LE(d.distance, axes - a.radius - b.radius + 1e-9);
    EXPECT_GE(d.distance, axes - a.radius - b.radius - grid);
    EXPECT_NEAR((d.on_second - d.on_first).norm(), std::max(0.0, d.distance), 1e-9);
  }
}

TEST(CapsuleSets, FindsTheClosestPair) {
  const std::vector<Capsule> robot{{Vec3(0, 0, 0), Vec3(0, 0, 1), 0.1}, {Vec3(0, 0, 1), Vec3(0.5, 0, 1), 0.05}};
  const std::vector<Capsule> human{{Vec3(2, 0, 0), Vec3(2, 0, 1.8), 0.2},
                                   {Vec3(1.0, -0.2, 1.0), Vec3(1.0, 0.2, 1.0), 0.04}};
  const auto d = rossini_core::minimumDistance(robot, human);
  ASSERT_TRUE(d.valid);
  EXPECT_EQ(d.first, 1u);
  EXPECT_EQ(d.second, 1u);
  EXPECT_NEAR(d.closest.distance, 0.5 - 0.05 - 0.04, 1e-12);
  EXPECT_FALSE(rossini_core::minimumDistance(robot, {}).valid);
}

TEST(CapsuleBox, PointDistanceIsZeroInsideAndEuclideanOutside) {
  const Vec3 lo(0, 0, 0), hi(1, 2, 3);
  EXPECT_DOUBLE_EQ(rossini_core::pointBoxDistance({0.5, 1.0, 1.0}, lo, hi), 0.0);
  EXPECT_DOUBLE_EQ(rossini_core::pointBoxDistance({1.0, 2.0, 3.0}, lo, hi), 0.0);
  EXPECT_NEAR(rossini_core::pointBoxDistance({2.0, 1.0, 1.0}, lo, hi), 1.0, 1e-12);
  EXPECT_NEAR(rossini_core::pointBoxDistance({-3.0, -4.0, 1.0}, lo, hi), 5.0, 1e-12);
}

TEST(CapsuleBox, RandomCapsulesMatchDenseSamplingOfTheAxis) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0), r(0.0, 0.5);
  const Vec3 lo(-0.5, -1.0, 0.0), hi(0.5, 1.0, 2.0);
  for (int k = 0; k < 300; ++k) {
    const Capsule c{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, r(rng)};
    double sampled = std::numeric_limits<double>::infinity();
    const int n = 4000;
    for (int i = 0; i <= n; ++i)
      sampled = std::min(sampled, rossini_core::pointBoxDistance(c.a + (c.b - c.a) * (double(i) / n), lo, hi));
    const double d = rossini_core::capsuleBoxDistance(c, lo, hi);
    EXPECT_LE(d, sampled - c.radius + 1e-9);
    EXPECT_GE(d, sampled - c.radius - (c.b - c.a).norm() / n);
  }
}

TEST(CapsuleBox, ACapsuleReachingIntoTheBoxHasANegativeDistance) {
  const Vec3 lo(0, 0, 0), hi(1, 1, 1);
  // axis 0.1 m outside the face x = 1, radius 0.15: 0.05 m into the box
  EXPECT_NEAR(rossini_core::capsuleBoxDistance({{1.1, 0.2, 0.5}, {1.1, 0.8, 0.5}, 0.15}, lo, hi), -0.05, 1e-9);
  // passing through the box
  EXPECT_NEAR(rossini_core::capsuleBoxDistance({{-1, 0.5, 0.5}, {2, 0.5, 0.5}, 0.1}, lo, hi), -0.1, 1e-9);
  EXPECT_NEAR(rossini_core::capsuleBoxDistance({{2, 2, 0.5}, {3, 2, 0.5}, 0.1}, lo, hi), std::sqrt(2.0) - 0.1, 1e-9);
}
