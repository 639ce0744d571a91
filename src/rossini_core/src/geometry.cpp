#include "rossini_core/geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rossini_core {
namespace {

constexpr double kEps = 1e-12;

double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

/// Any unit vector perpendicular to v (v need not be normalized; zero v gives +z).
Vec3 anyPerpendicular(const Vec3& v) {
  if (v.squaredNorm() < kEps) return Vec3::UnitZ();
  Vec3 other = std::abs(v.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return v.cross(other).normalized();
}

}  // namespace

PointSegmentClosest closestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  PointSegmentClosest r;
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  r.t = len2 < kEps ? 0.0 : clamp01((p - a).dot(ab) / len2);
  r.closest = a + r.t * ab;
  r.distance = (p - r.closest).norm();
  return r;
}

// Ericson, Real-Time Collision Detection (2005), section 5.1.9, with the degenerate cases handled first.
SegmentSegmentClosest closestPointsOfSegments(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  SegmentSegmentClosest r;
  const Vec3 d1 = p1 - p0;
  const Vec3 d2 = q1 - q0;
  const Vec3 w = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(w);
  double s = 0.0, t = 0.0;
  if (a < kEps && e < kEps) {
    s = t = 0.0;
  } else if (a < kEps) {
    s = 0.0;
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(w);
    if (e < kEps) {
      t = 0.0;
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; ~0 when parallel
      s = denom > kEps * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  r.s = s;
  r.t = t;
  r.on_first = p0 + s * d1;
  r.on_second = q0 + t * d2;
  r.distance = (r.on_first - r.on_second).norm();
  return r;
}

CapsuleDistance capsuleDistance(const Capsule& first, const Capsule& second) {
  const SegmentSegmentClosest axes = closestPointsOfSegments(first.a, first.b, second.a, second.b);
  CapsuleDistance r;
  Vec3 dir = axes.on_second - axes.on_first;
  if (axes.distance > 1e-9) {
    dir /= axes.distance;
  } else {
    const Vec3 u = first.b - first.a;
    const Vec3 v = second.b - second.a;
    const Vec3 n = u.cross(v);
    dir = n.squaredNorm() > kEps ? Vec3(n.normalized()) : anyPerpendicular(u.squaredNorm() > kEps ? u : v);
  }
  r.direction = dir;
  r.distance = axes.distance - first.radius - second.radius;
  r.on_first = axes.on_first + first.radius * dir;
  r.on_second = axes.on_second - second.radius * dir;
  return r;
}

CapsuleSetDistance minimumDistance(const std::vector<Capsule>& first, const std::vector<Capsule>& second) {
  CapsuleSetDistance best;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < first.size(); ++i) {
    for (std::size_t j = 0; j < second.size(); ++j) {
      const CapsuleDistance d = capsuleDistance(first[i], second[j]);
      if (d.distance < best_d) {
        best_d = d.distance;
        best.valid = true;
        best.first = i;
        best.second = j;
        best.closest = d;
      }
    }
  }
  return best;
}

double pointBoxDistance(const Vec3& p, const Vec3& box_min, const Vec3& box_max) {
  const Vec3 outside = (box_min - p).cwiseMax(p - box_max).cwiseMax(Vec3::Zero());
  return outside.norm();
}

double capsuleBoxDistance(const Capsule& capsule, const Vec3& box_min, const Vec3& box_max) {
  const auto at = [&](double t) { return pointBoxDistance(capsule.a + t * (capsule.b - capsule.a), box_min, box_max); };
  // golden-section search of the convex f(t) on [0, 1]
  constexpr double kRatio = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kRatio * (hi - lo), x2 = lo + kRatio * (hi - lo);
  double f1 = at(x1), f2 = at(x2);
  for (int i = 0; i < 45 && hi - lo > 1e-9; ++i) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kRatio * (hi - lo);
      f1 = at(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kRatio * (hi - lo);
      f2 = at(x2);
    }
  }
  const double best = std::min({at(0.0), at(1.0), f1, f2});
  return best - capsule.radius;
}

}  // namespace rossini_core
