/// @file geometry.h
/// Distances between points, segments and capsules (the dynamic safety shells of section 4.2.2).
/// All quantities are in metres, in whatever common frame the caller uses (normally `world`).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace rossini_core {

using Vec3 = Eigen::Vector3d;

/// Closest point on the segment [a, b] to p.
struct PointSegmentClosest {
  double distance = 0.0;  ///< [m] |p - closest|
  Vec3 closest;           ///< [m] closest point on the segment
  double t = 0.0;         ///< [-] closest = a + t (b - a), t in [0, 1]
};

/// Closest points between two segments [p0, p1] and [q0, q1].
struct SegmentSegmentClosest {
  double distance = 0.0;  ///< [m] |on_first - on_second|
  Vec3 on_first;          ///< [m] closest point on [p0, p1]
  Vec3 on_second;         ///< [m] closest point on [q0, q1]
  double s = 0.0;         ///< [-] on_first = p0 + s (p1 - p0)
  double t = 0.0;         ///< [-] on_second = q0 + t (q1 - q0)
};

/// Closest point of a segment to a point. A degenerate segment (a == b) is treated as the point a.
PointSegmentClosest closestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b);

/// Closest points of two segments. Robust for parallel, collinear, intersecting and degenerate
/// (zero-length) segments; for parallel segments one of the equally close pairs is returned.
SegmentSegmentClosest closestPointsOfSegments(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

/// A capsule: the points within `radius` of the segment [a, b].
struct Capsule {
  Vec3 a = Vec3::Zero();  ///< [m]
  Vec3 b = Vec3::Zero();  ///< [m]
  double radius = 0.0;    ///< [m] >= 0
};

/// Distance between two capsules' surfaces.
struct CapsuleDistance {
  double distance = 0.0;  ///< [m] surface distance; negative when the capsules overlap (penetration depth)
  Vec3 on_first;          ///< [m] point of the first capsule's surface closest to the second
  Vec3 on_second;         ///< [m] point of the second capsule's surface closest to the first
  Vec3 direction;         ///< unit vector from the first capsule toward the second (the n_i of eq. 3.17)
};

/// Distance between two capsules. When the axes touch (axis distance ~ 0) the direction is undefined
/// geometrically; a unit vector perpendicular to both axes (or to the first axis if they are parallel)
/// is returned so that callers always get a unit vector.
CapsuleDistance capsuleDistance(const Capsule& first, const Capsule& second);

/// Minimum distance between two sets of capsules.
struct CapsuleSetDistance {
  bool valid = false;       ///< false when either set is empty
  std::size_t first = 0;    ///< index into the first set
  std::size_t second = 0;   ///< index into the second set
  CapsuleDistance closest;  ///< the closest pair's distance, points and direction
};

/// Minimum distance between every capsule of `first` and every capsule of `second` (brute force,
/// O(n m); the sets are tens of capsules).
CapsuleSetDistance minimumDistance(const std::vector<Capsule>& first, const std::vector<Capsule>& second);

/// Distance from the point p to the axis-aligned box [box_min, box_max] (0 inside or on it) [m].
double pointBoxDistance(const Vec3& p, const Vec3& box_min, const Vec3& box_max);

/// Distance from a capsule's surface to the axis-aligned box [box_min, box_max] [m]: the axis' distance to the box
/// minus the radius, so <= 0 when the capsule reaches into the box. The distance of a point moving along the axis
/// is convex, so its minimum is found by golden-section search (to 1e-9 of the axis length).
double capsuleBoxDistance(const Capsule& capsule, const Vec3& box_min, const Vec3& box_max);

}  // namespace rossini_core
