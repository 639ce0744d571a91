/// @file path.h
/// Geometric joint-space paths for the path-velocity decomposition of eq. 3.2-3.3:
///   q_des(t) = q(s(t)),  q_dot_des(t) = q'(s) s_dot.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace rossini_core {

/// A piecewise-linear joint-space path through waypoints, parametrized by its joint-space arc length s
/// (Euclidean norm of the joint displacement; units [rad] for revolute joints, mixed with [m] for
/// prismatic ones). q'(s) is the unit tangent of the current piece; at a waypoint the tangent of the
/// following piece is returned (the one of the last piece at the end).
class PiecewiseLinearPath {
 public:
  /// Throws std::invalid_argument for fewer than one waypoint, mixed dimensions or non-finite values.
  /// Consecutive duplicate waypoints are merged.
  explicit PiecewiseLinearPath(const std::vector<Eigen::VectorXd>& waypoints);

  std::size_t dimension() const { return dimension_; }
  /// Total arc length S; s ranges over [0, S].
  double length() const { return cumulative_.back(); }
  const std::vector<Eigen::VectorXd>& waypoints() const { return waypoints_; }

  /// q(s); s is clamped to [0, S].
  Eigen::VectorXd position(double s) const;
  /// q'(s) = dq/ds, unit length (zero for a single-point path).
  Eigen::VectorXd tangent(double s) const;
  /// Index of the piece containing s.
  std::size_t pieceAt(double s) const;
  /// Arc length at which waypoint i is reached.
  double waypointArcLength(std::size_t i) const { return cumulative_.at(i); }

 private:
  std::size_t dimension_ = 0;
  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<double> cumulative_;  // arc length at each waypoint
};

/// A joint-space path through waypoints whose corners are replaced by circular arcs (Kunz & Stilman,
/// "Time-optimal trajectory generation for path following with bounded acceleration and velocity", RSS
/// 2012): q(s) is continuous with a continuous unit tangent q'(s) and a bounded curvature q''(s), so a
/// time law can follow it without stopping at the waypoints. s is the arc length.
class BlendedPath {
 public:
  /// `max_deviation` [rad] bounds the distance between an arc and the corner it replaces. Throws
  /// std::invalid_argument for fewer than two distinct waypoints, mixed sizes, non-finite values or a
  /// non-positive deviation.
  BlendedPath(const std::vector<Eigen::VectorXd>& waypoints, double max_deviation);

  double length() const { return starts_.back() + pieces_.back().length; }
  std::size_t dimension() const { return static_cast<std::size_t>(pieces_.front().a.size()); }
  Eigen::VectorXd position(double s) const;
  Eigen::VectorXd tangent(double s) const;    ///< q'(s), unit length
  Eigen::VectorXd curvature(double s) const;  ///< q''(s), zero on the straight pieces
  /// Arc lengths where the pieces (lines and arcs) meet, for sampling.
  const std::vector<double>& pieceStarts() const { return starts_; }

 private:
  struct Piece {
    bool arc = false;
    double length = 0.0;
    Eigen::VectorXd a, dir;        // line: a + s dir
    Eigen::VectorXd center, x, y;  // arc: center + r (x cos(s/r) + y sin(s/r))
    double radius = 0.0;
  };
  const Piece& pieceAt(double& s) const;
  std::vector<Piece> pieces_;
  std::vector<double> starts_;
};

}  // namespace rossini_core
