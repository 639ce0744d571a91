#include "rossini_core/path.h"

#include <gtest/gtest.h>

using rossini_core::PiecewiseLinearPath;

TEST(PiecewiseLinearPath, ArcLengthPositionAndTangent) {
  Eigen::VectorXd a(2), b(2), c(2);
  a << 0, 0;
  b << 3, 4;  // length 5
  c << 3, 6;  // length 2
  const PiecewiseLinearPath path({a, b, c});
  EXPECT_DOUBLE_EQ(path.length(), 7.0);
  EXPECT_NEAR((path.position(2.5) - Eigen::Vector2d(1.5, 2.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.tangent(2.5) - Eigen::Vector2d(0.6, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.position(6.0) - Eigen::Vector2d(3, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.tangent(6.0) - Eigen::Vector2d(0, 1)).norm(), 0.0, 1e-12);
  // At a waypoint the following piece's tangent; beyond the ends clamped.
  EXPECT_NEAR((path.tangent(5.0) - Eigen::Vector2d(0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.position(-1) - a).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.position(100) - c).norm(), 0.0, 1e-12);
  EXPECT_EQ(path.pieceAt(7.0), 1u);
}

TEST(PiecewiseLinearPath, TangentIsTheDerivativeOfPosition) {
  // eq. 3.3: q_dot = q'(s) s_dot, so q' must match the finite difference of q(s).
  Eigen::VectorXd a(3), b(3), c(3);
  a << 0.1, -0.4, 1.2;
  b << 1.0, 0.3, 0.2;
  c << -0.5, 0.9, 0.0;
  const PiecewiseLinearPath path({a, b, c});
  const double h = 1e-6;
  for (double s = 0.05; s < path.length() - 0.05; s += 0.1) {
    if (std::abs(s - path.waypointArcLength(1)) < 2 * h) continue;
    const Eigen::VectorXd fd = (path.position(s + h) - path.position(s - h)) / (2 * h);
    EXPECT_NEAR((fd - path.tangent(s)).norm(), 0.0, 1e-6) << "s=" << s;
    EXPECT_NEAR(path.tangent(s).norm(), 1.0, 1e-12);
  }
}

TEST(PiecewiseLinearPath, RejectsBadWaypointsAndMergesDuplicates) {
  Eigen::VectorXd a(2), b(3), n(2);
  a << 0, 0;
  b << 1, 1, 1;
  n << 0, std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(PiecewiseLinearPath({}), std::invalid_argument);
  EXPECT_THROW(PiecewiseLinearPath({a, b}), std::invalid_argument);
  EXPECT_THROW(PiecewiseLinearPath({a, n}), std::invalid_argument);
  const PiecewiseLinearPath single({a, a});
  EXPECT_EQ(single.waypoints().size(), 1u);
  EXPECT_DOUBLE_EQ(single.length(), 0.0);
  EXPECT_NEAR(single.tangent(0).norm(), 0.0, 1e-12);
}

TEST(BlendedPath, ContinuousTangentBoundedDeviationAndDerivatives) {
  Eigen::VectorXd a(3), b(3), c(3), d(3);
  a << 0, 0, 0;
  b << 1, 0, 0;
  c << 1, 1, 0.5;
  d << 0, 1.5, 0.5;
  const double delta = 0.05;
  const rossini_core::BlendedPath path({a, b, c, d}, delta);
  EXPECT_NEAR((path.position(0) - a).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.position(path.length()) - d).norm(), 0.0, 1e-9);
  const double h = 1e-6;
  double closest_to_b = 1e9, closest_to_c = 1e9;
  Eigen::VectorXd previous = path.tangent(0);
  for (double s = 0; s <= path.length(); s += 0.001) {
    closest_to_b = std::min(closest_to_b, (path.position(s) - b).norm());
    closest_to_c = std::min(closest_to_c, (path.position(s) - c).norm());
    const Eigen::VectorXd t = path.tangent(s);
    EXPECT_NEAR(t.norm(), 1.0, 1e-9);
    EXPECT_LT((t - previous).norm(), 0.05) << "tangent jump at s=" << s;  // continuous (no corner)
    previous = t;
    if (s > h && s < path.length() - h) {
      bool near_joint = false;
      for (double p : path.pieceStarts()) near_joint |= std::abs(s - p) < 2 * h;
      if (near_joint) continue;
      EXPECT_NEAR(((path.position(s + h) - path.position(s - h)) / (2 * h) - t).norm(), 0.0, 1e-5) << "s=" << s;
      EXPECT_NEAR(((path.tangent(s + h) - path.tangent(s - h)) / (2 * h) - path.curvature(s)).norm(), 0.0, 1e-4)
          << "s=" << s;
    }
  }
  // The arcs stay within the deviation of the corners they replace, and do replace them.
  EXPECT_LE(closest_to_b, delta + 1e-5);  // equal to delta by construction; 1e-5 for the sampling step
  EXPECT_GT(closest_to_b, 1e-3);
  EXPECT_LE(closest_to_c, delta + 1e-5);
  EXPECT_THROW(rossini_core::BlendedPath({a}, delta), std::invalid_argument);
  EXPECT_THROW(rossini_core::BlendedPath({a, b}, 0.0), std::invalid_argument);
}
