/// @file depth_camera_simulator.h
/// Raycasting depth camera (no roscpp): one ray per pixel against the static cell geometry (boxes,
/// cylinders) and a set of dynamic capsules (robot links, human limbs); occlusion emerges from keeping
/// the nearest hit. Output is an organized cloud of (x, y, z) float32 points in the camera's optical
/// frame (REP 103 optical convention: z forward, x right, y down); pixels without a return, or whose
/// depth is outside the range limits, are NaN.
///
/// Performance: ray directions, static primitives in the camera frame and their image-space bounding
/// rectangles are computed once; each frame only tests the pixels inside each primitive's rectangle
/// (z-buffer style) and allocates nothing.
#pragma once

#include <rossini_core/description.h>
#include <rossini_core/geometry.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace rossini_sim {

/// Intrinsics, range and noise of a simulated depth camera.
struct DepthCameraConfig {
  int width = 320;              ///< [px]
  int height = 240;             ///< [px]
  double horizontal_fov = 1.0;  ///< [rad], square pixels; the principal point is the image centre
  double min_range = 0.3;       ///< [m] depth (optical z) below which there is no return
  double max_range = 6.0;       ///< [m] depth (optical z) above which there is no return
  /// Depth noise: Gaussian with standard deviation noise_stddev + noise_quadratic * z^2 at depth z.
  double noise_stddev = 0.0;     ///< [m] constant part of the depth noise standard deviation
  double noise_quadratic = 0.0;  ///< [1/m] part of the standard deviation growing with depth^2
  std::uint32_t seed = 1;        ///< seed of the depth noise
  Eigen::Isometry3d optical_pose = Eigen::Isometry3d::Identity();  ///< optical frame in `world`

  /// Intrinsics, range and pose of a camera of the cell file (noise zero, seed 1).
  static DepthCameraConfig fromSpec(const rossini_core::CameraSpec& camera);
  /// Focal length [px].
  double focalLength() const;
};

/// See the file comment. Not thread-safe: one instance per camera and thread.
class DepthCameraSimulator {
 public:
  /// Throws std::invalid_argument for a non-positive image size, field of view or range.
  DepthCameraSimulator(const DepthCameraConfig& config, const std::vector<rossini_core::GeometrySpec>& static_geometry);

  /// Replaces the dynamic capsules (in `world`). Reuses the internal storage: no allocation once the
  /// capacity is reached.
  void setCapsules(const std::vector<rossini_core::Capsule>& capsules_in_world);
  /// Adds one capsule (in `world`) to the dynamic set; clearCapsules() empties it.
  void addCapsule(const rossini_core::Capsule& capsule_in_world);
  void clearCapsules() { capsules_.clear(); }

  /// Renders one frame into `data`: width * height points, row-major (row 0 = image top), each point
  /// three float32 x, y, z [m] at byte offsets 0, 4, 8 of a point_step-byte record.
  void render(std::uint8_t* data, std::size_t point_step);
  /// Renders one frame as render() does and returns its points in `world` [m] (through config().optical_pose), one per
  /// pixel in the same order; a pixel without a return stays NaN. For lock-step tests that feed RS4 directly.
  std::vector<Eigen::Vector3f> renderWorld();

  /// Depth [m] of the last frame at pixel (u, v) before noise and range limits; +inf when no hit.
  float rawDepth(int u, int v) const {
    return depth_[static_cast<std::size_t>(v) * width() + static_cast<std::size_t>(u)];
  }
  int width() const { return config_.width; }
  int height() const { return config_.height; }
  const DepthCameraConfig& config() const { return config_; }
  /// Number of primitives of the last frame (static + dynamic).
  std::size_t primitiveCount() const { return boxes_.size() + cylinders_.size() + capsules_.size(); }

 private:
  /// Inclusive pixel rectangle; empty when u0 > u1 or v0 > v1.
  struct PixelRect {
    int u0 = 0, u1 = -1, v0 = 0, v1 = -1;
  };
  /// A box or cylinder in the camera frame: local = rotation * p + offset.
  struct LocalPrimitive {
    Eigen::Matrix3d rotation;  ///< camera -> primitive rotation
    Eigen::Vector3d origin;    ///< the camera centre in the primitive frame [m]
    Eigen::Vector3d half;      ///< box: half extents; cylinder: (radius, radius, half length) [m]
    PixelRect rect;
  };
  struct CameraCapsule {
    Eigen::Vector3d a, b;  ///< [m] camera frame
    double radius;         ///< [m]
  };

  PixelRect sphereRect(const Eigen::Vector3d& centre, double radius) const;
  static PixelRect unite(const PixelRect& first, const PixelRect& second);
  void rasterBox(const LocalPrimitive& box);
  void rasterCylinder(const LocalPrimitive& cylinder);
  void rasterCapsule(const CameraCapsule& capsule);

  DepthCameraConfig config_;
  double focal_ = 0.0, cu_ = 0.0, cv_ = 0.0;
  Eigen::Isometry3d camera_from_world_;
  std::vector<Eigen::Vector3d> directions_;  ///< per pixel, optical frame, z = 1 (so ray parameter = depth)
  std::vector<float> depth_;                 ///< z-buffer [m]
  std::vector<LocalPrimitive> boxes_, cylinders_;
  std::vector<CameraCapsule> capsules_;
  std::mt19937 noise_engine_;
  std::normal_distribution<float> unit_normal_{0.0f, 1.0f};
};

}  // namespace rossini_sim
