/// @file cube_tube.h
/// The tubes of the safe and predictable dynamic planner of thesis section 6.1.3 (Alg. 9, line 4
/// generateTubes; Fig. 6.2): around the Cartesian path of one control point (a link) a chain of overlapping
/// axis-aligned cubes, each of edge l <= lambda_h and free of the static obstacles, the first containing the
/// path's start and the last its end. Problem (6.10) then keeps the point inside their union with one binary per
/// cube (6.8-6.9); these are the cubes' rows (6.3-6.4).
///
/// Frames and units: every point and box in one frame (the cell's world) [m].
#pragma once

#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace rossini_mobile {

using rossini_core::Vec3;

/// An axis-aligned cube.
struct Cube {
  Vec3 centre = Vec3::Zero();  ///< [m] c_i^j of (6.4)
  double edge = 0.0;           ///< [m] l_i^j <= lambda_h
  Vec3 min() const { return (centre.array() - edge / 2.0).matrix(); }
  Vec3 max() const { return (centre.array() + edge / 2.0).matrix(); }
  /// p inside, at least `margin` [m] from every face (a negative margin widens the cube).
  bool contains(const Vec3& p, double margin = 0.0) const;
  /// The rows of (6.3)-(6.4): A_bar x <= b_bar for x inside (6 x 3 and 6).
  Eigen::Matrix<double, 6, 3> faceNormals() const;
  Eigen::Matrix<double, 6, 1> faceOffsets() const;
};

/// An obstacle as the axis-aligned box that encloses it [m].
struct ObstacleBox {
  std::string id;
  rossini_core::Aabb box;
};

/// One static geometry of a cell as the axis-aligned box that encloses it.
ObstacleBox obstacleBox(const rossini_core::GeometrySpec& geometry);
/// The cell's static geometry as enclosing axis-aligned boxes (a rotated box or a cylinder gets the axis-aligned
/// box around it: conservative, never smaller than the obstacle).
std::vector<ObstacleBox> obstacleBoxes(const rossini_core::CellDescription& cell);

/// Distance between two axis-aligned boxes [m] (0 when they touch or overlap).
double boxDistance(const Vec3& min_a, const Vec3& max_a, const Vec3& min_b, const Vec3& max_b);

struct CubeTubeOptions {
  double max_edge = 0.3;   ///< [m] lambda_h: the largest cube edge (the operator's confidence, section 6.1.3)
  double min_edge = 0.02;  ///< [m] no cube smaller than this (a path this close to an obstacle is refused)
  double clearance = 0.0;  ///< [m] every cube this far from every obstacle (e.g. the link's capsule radius)
  double shrink = 0.8;     ///< (0, 1): a cube that touches an obstacle is retried with edge * shrink
  /// (0, 0.5]: each next cube is centred on the last path point at least overlap * edge inside the current cube,
  /// so consecutive cubes share a box of at least that depth around the path ("a minimum of overlap to guarantee
  /// communication between the cubes", section 6.1.3).
  double overlap = 0.25;
  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

struct CubeTube {
  std::vector<Cube> cubes;
  /// For every point of the resampled path, the index of a cube that contains it (non-decreasing).
  std::vector<std::size_t> point_cube;
  std::vector<Vec3> path;  ///< the path resampled at spacing <= overlap * min_edge / 2 (keeps every input point)
};

/// The control points' paths of section 6.1 (each link capsule's centre, in the chain's root frame [m]) along the
/// straight joint path from q_a to q_b, at samples + 1 evenly spaced configurations (samples >= 1): one path per link
/// capsule, in the chain's linkCapsules() order.
std::vector<std::vector<Vec3>> linkCentrePaths(const rossini_core::KinematicChain& chain, const Eigen::VectorXd& q_a,
                                               const Eigen::VectorXd& q_b, int samples);

/// Builds the tube around `path` (at least one point). Throws std::invalid_argument for a non-finite point or bad
/// options, and std::runtime_error naming the point and the obstacle when no cube of min_edge around a path point is
/// free (the path itself passes within the clearance of an obstacle).
CubeTube buildCubeTube(const std::vector<Vec3>& path, const std::vector<ObstacleBox>& obstacles,
                       const CubeTubeOptions& options);

}  // namespace rossini_mobile
