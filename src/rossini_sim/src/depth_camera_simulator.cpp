#include "rossini_sim/depth_camera_simulator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace rossini_sim {

namespace {

constexpr double kMinHit = 1e-6;  ///< [m] hits closer than this to the optical centre are ignored
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Range [lo, hi] of the slope x/z of a disc of centre (cx, cz) and radius r with cz > r (tangent lines
/// through the origin: (cx - t cz)^2 = r^2 (1 + t^2)).
void slopeRange(double cx, double cz, double r, double& lo, double& hi) {
  const double denom = cz * cz - r * r;
  const double root = r * std::sqrt(std::max(0.0, cx * cx + cz * cz - r * r));
  lo = (cx * cz - root) / denom;
  hi = (cx * cz + root) / denom;
}

/// Nearest positive ray parameter of the ray o + t d against the axis-aligned box |p_i| <= h_i.
inline double intersectBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h) {
  double t_near = -kInf, t_far = kInf;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (std::abs(o[i]) > h[i]) return kInf;
      continue;
    }
    const double inv = 1.0 / d[i];
    double t1 = (-h[i] - o[i]) * inv, t2 = (h[i] - o[i]) * inv;
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
  }
  if (t_near > t_far || t_near < kMinHit) return kInf;
  return t_near;
}

/// Nearest positive ray parameter against the finite cylinder x^2 + y^2 <= r^2, |z| <= half_length.
inline double intersectCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double half_length) {
  double best = kInf;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0.0) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      if (t > kMinHit && std::abs(o.z() + t * d.z()) <= half_length) best = t;
    }
  }
  if (d.z() != 0.0) {
    for (const double cap : {-half_length, half_length}) {
      const double t = (cap - o.z()) / d.z();
      if (t <= kMinHit || t >= best) continue;
      const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
      if (x * x + y * y <= r * r) best = t;
    }
  }
  return best;
}

/// Nearest positive ray parameter of the ray t d (origin at the camera centre) against a sphere.
inline double intersectSphere(const Eigen::Vector3d& centre, double r, const Eigen::Vector3d& d, double dd) {
  const double b = -d.dot(centre);  // half of the linear coefficient of |t d - centre|^2 = r^2
  const double c = centre.squaredNorm() - r * r;
  const double h = b * b - dd * c;
  if (h < 0.0) return kInf;
  const double t = (-b - std::sqrt(h)) / dd;
  return t > kMinHit ? t : kInf;
}

/// Nearest positive ray parameter of the ray t d against the capsule (segment [a, b], radius r).
inline double intersectCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, const Eigen::Vector3d& d) {
  const double dd = d.squaredNorm();
  const Eigen::Vector3d ba = b - a;
  const double baba = ba.squaredNorm();
  if (baba < 1e-12) return intersectSphere(a, r, d, dd);
  const Eigen::Vector3d oa = -a;
  const double bard = ba.dot(d), baoa = ba.dot(oa), rdoa = d.dot(oa), oaoa = oa.squaredNorm();
  // Infinite cylinder around the axis: baba |w|^2 - (w.ba)^2 = r^2 baba with w = oa + t d.
  const double qa = baba * dd - bard * bard;
  const double qb = baba * rdoa - baoa * bard;
  const double qc = baba * oaoa - baoa * baoa - r * r * baba;
  if (qa > 1e-12) {
    const double h = qb * qb - qa * qc;
    if (h < 0.0) return kInf;
    const double t = (-qb - std::sqrt(h)) / qa;
    const double y = baoa + t * bard;  // axial coordinate times |ba|
    if (y > 0.0 && y < baba) return t > kMinHit ? t : kInf;
    return intersectSphere(y <= 0.0 ? a : b, r, d, dd);
  }
  // Ray parallel to the axis: only the end spheres can be hit first.
  return std::min(intersectSphere(a, r, d, dd), intersectSphere(b, r, d, dd));
}

}  // namespace

DepthCameraConfig DepthCameraConfig::fromSpec(const rossini_core::CameraSpec& camera) {
  DepthCameraConfig c;
  c.width = camera.width;
  c.height = camera.height;
  c.horizontal_fov = camera.horizontal_fov;
  c.min_range = camera.min_range;
  c.max_range = camera.max_range;
  c.optical_pose = camera.opticalPose();
  return c;
}

double DepthCameraConfig::focalLength() const { return (width / 2.0) / std::tan(horizontal_fov / 2.0); }

DepthCameraSimulator::DepthCameraSimulator(const DepthCameraConfig& config,
                                           const std::vector<rossini_core::GeometrySpec>& static_geometry)
    : config_(config), noise_engine_(config.seed) {
  if (config_.width <= 0 || config_.height <= 0)
    throw std::invalid_argument("depth camera: width and height must be > 0");
  if (!(config_.horizontal_fov > 0.0 && config_.horizontal_fov < M_PI))
    throw std::invalid_argument("depth camera: horizontal_fov must be in (0, pi) rad");
  if (!(config_.min_range >= 0.0 && config_.max_range > config_.min_range))
    throw std::invalid_argument("depth camera: need 0 <= min_range < max_range");
  if (!(config_.noise_stddev >= 0.0) || !(config_.noise_quadratic >= 0.0))
    throw std::invalid_argument("depth camera: noise standard deviations must be >= 0");
  focal_ = config_.focalLength();
  cu_ = config_.width / 2.0;
  cv_ = config_.height / 2.0;
  camera_from_world_ = config_.optical_pose.inverse();

  const auto pixels = static_cast<std::size_t>(config_.width) * static_cast<std::size_t>(config_.height);
  directions_.resize(pixels);
  depth_.assign(pixels, std::numeric_limits<float>::infinity());
  for (int v = 0; v < config_.height; ++v)
    for (int u = 0; u < config_.width; ++u)
      directions_[static_cast<std::size_t>(v) * config_.width + u] = {(u + 0.5 - cu_) / focal_,
                                                                      (v + 0.5 - cv_) / focal_, 1.0};

  for (const auto& g : static_geometry) {
    const Eigen::Isometry3d camera_from_primitive = camera_from_world_ * g.pose.isometry();
    LocalPrimitive p;
    p.rotation = camera_from_primitive.linear().transpose();
    p.origin = -(p.rotation * camera_from_primitive.translation());
    const Eigen::Vector3d centre = camera_from_primitive.translation();
    if (g.type == rossini_core::GeometrySpec::Type::Box) {
      p.half = g.size / 2.0;
      p.rect = sphereRect(centre, p.half.norm());
      boxes_.push_back(p);
    } else {
      p.half = {g.radius, g.radius, g.length / 2.0};
      p.rect = sphereRect(centre, std::hypot(g.radius, g.length / 2.0));
      cylinders_.push_back(p);
    }
  }
  capsules_.reserve(64);
}

void DepthCameraSimulator::setCapsules(const std::vector<rossini_core::Capsule>& capsules_in_world) {
  capsules_.clear();
  for (const auto& c : capsules_in_world) addCapsule(c);
}

void DepthCameraSimulator::addCapsule(const rossini_core::Capsule& c) {
  capsules_.push_back({camera_from_world_ * c.a, camera_from_world_ * c.b, c.radius});
}

DepthCameraSimulator::PixelRect DepthCameraSimulator::sphereRect(const Eigen::Vector3d& centre, double radius) const {
  const double r = radius * (1.0 + 1e-6) + 1e-9;
  if (centre.z() < -r) return {};                                             // entirely behind the camera
  if (centre.z() <= r) return {0, config_.width - 1, 0, config_.height - 1};  // straddles the image plane
  double x_lo, x_hi, y_lo, y_hi;
  slopeRange(centre.x(), centre.z(), r, x_lo, x_hi);
  slopeRange(centre.y(), centre.z(), r, y_lo, y_hi);
  // Pixel u covers slopes ((u - cu) / f, (u + 1 - cu) / f): one pixel of margin on each side.
  PixelRect rect;
  rect.u0 = std::max(0, static_cast<int>(std::floor(cu_ + focal_ * x_lo)) - 1);
  rect.u1 = std::min(config_.width - 1, static_cast<int>(std::ceil(cu_ + focal_ * x_hi)) + 1);
  rect.v0 = std::max(0, static_cast<int>(std::floor(cv_ + focal_ * y_lo)) - 1);
  rect.v1 = std::min(config_.height - 1, static_cast<int>(std::ceil(cv_ + focal_ * y_hi)) + 1);
  return rect;
}

DepthCameraSimulator::PixelRect DepthCameraSimulator::unite(const PixelRect& first, const PixelRect& second) {
  const bool first_empty = first.u0 > first.u1 || first.v0 > first.v1;
  const bool second_empty = second.u0 > second.u1 || second.v0 > second.v1;
  if (first_empty) return second;
  if (second_empty) return first;
  return {std::min(first.u0, second.u0), std::max(first.u1, second.u1), std::min(first.v0, second.v0),
          std::max(first.v1, second.v1)};
}

void DepthCameraSimulator::rasterBox(const LocalPrimitive& box) {
  for (int v = box.rect.v0; v <= box.rect.v1; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * config_.width;
    for (int u = box.rect.u0; u <= box.rect.u1; ++u) {
      const std::size_t i = row + u;
      const double t = intersectBox(box.origin, box.rotation * directions_[i], box.half);
      if (t < depth_[i]) depth_[i] = static_cast<float>(t);
    }
  }
}

void DepthCameraSimulator::rasterCylinder(const LocalPrimitive& cylinder) {
  for (int v = cylinder.rect.v0; v <= cylinder.rect.v1; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * config_.width;
    for (int u = cylinder.rect.u0; u <= cylinder.rect.u1; ++u) {
      const std::size_t i = row + u;
      const double t =
          intersectCylinder(cylinder.origin, cylinder.rotation * directions_[i], cylinder.half.x(), cylinder.half.z());
      if (t < depth_[i]) depth_[i] = static_cast<float>(t);
    }
  }
}

void DepthCameraSimulator::rasterCapsule(const CameraCapsule& capsule) {
  // The capsule lies in the convex hull of its end spheres, and a perspective projection maps that hull
  // into the hull of the spheres' images, so the union of the two rectangles bounds it.
  const PixelRect rect = unite(sphereRect(capsule.a, capsule.radius), sphereRect(capsule.b, capsule.radius));
  for (int v = rect.v0; v <= rect.v1; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * config_.width;
    for (int u = rect.u0; u <= rect.u1; ++u) {
      const std::size_t i = row + u;
      const double t = intersectCapsule(capsule.a, capsule.b, capsule.radius, directions_[i]);
      if (t < depth_[i]) depth_[i] = static_cast<float>(t);
    }
  }
}

std::vector<Eigen::Vector3f> DepthCameraSimulator::renderWorld() {
  std::vector<float> xyz(static_cast<std::size_t>(width()) * height() * 3);
  render(reinterpret_cast<std::uint8_t*>(xyz.data()), 3 * sizeof(float));
  const Eigen::Isometry3d& pose = config_.optical_pose;
  std::vector<Eigen::Vector3f> points;
  points.reserve(xyz.size() / 3);
  for (std::size_t i = 0; i < xyz.size(); i += 3) {
    const Eigen::Vector3f p(xyz[i], xyz[i + 1], xyz[i + 2]);
    points.push_back(p.allFinite() ? Eigen::Vector3f((pose * p.cast<double>()).cast<float>()) : p);
  }
  return points;
}

void DepthCameraSimulator::render(std::uint8_t* data, std::size_t point_step) {
  std::fill(depth_.begin(), depth_.end(), std::numeric_limits<float>::infinity());
  for (const auto& b : boxes_) rasterBox(b);
  for (const auto& c : cylinders_) rasterCylinder(c);
  for (const auto& c : capsules_) rasterCapsule(c);

  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto min_range = static_cast<float>(config_.min_range), max_range = static_cast<float>(config_.max_range);
  const auto sigma0 = static_cast<float>(config_.noise_stddev), sigma2 = static_cast<float>(config_.noise_quadratic);
  const bool noisy = sigma0 > 0.0f || sigma2 > 0.0f;
  for (std::size_t i = 0; i < depth_.size(); ++i) {
    float xyz[3] = {nan, nan, nan};
    float z = depth_[i];
    if (z >= min_range && z <= max_range) {
      if (noisy) z += (sigma0 + sigma2 * z * z) * unit_normal_(noise_engine_);
      const Eigen::Vector3d& d = directions_[i];
      xyz[0] = z * static_cast<float>(d.x());
      xyz[1] = z * static_cast<float>(d.y());
      xyz[2] = z;
    }
    std::memcpy(data + i * point_step, xyz, sizeof(xyz));
  }
}

}  // namespace rossini_sim
