/// @file safety_shells.h
/// Dynamic safety shells of section 4.2.2 (ROS-free): human capsules from the tracked (non-safe)
/// skeleton, grown with the limb speed and enlarged to cover the safe RS4 human voxels; robot capsules
/// from the description and the joint state with speed-dependent padding; a conservative envelope of the
/// voxels for when the skeleton is stale. Every point is in `world` [m], speeds [m/s], times [s].
#pragma once

#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>

#include <Eigen/Geometry>

#include <cstddef>
#include <string>
#include <vector>

namespace rossini_perception {

using rossini_core::Capsule;
using rossini_core::Vec3;

/// A capsule with its id and worst-case velocity (the faster end point).
struct Shell {
  std::string id;
  Capsule capsule;
  Vec3 velocity = Vec3::Zero();  ///< [m/s]
};

/// Conservative envelope of a point set: points are grouped into clusters (single linkage: two points
/// closer than `link_distance` are in the same cluster, computed on a grid of that cell size), and each
/// cluster becomes one capsule along its principal axis whose radius covers every point plus `margin`.
/// Ids are "<prefix><k>".
std::vector<Shell> voxelEnvelope(const std::vector<Vec3>& points, double link_distance, double margin,
                                 const std::string& prefix);

/// Human shells: capsule r_i = r_model_i + v_i (latency + reaction_time) + padding + delta_i, where v_i is
/// the faster end point's speed and delta_i the voxel enlargement of the last fused RS4 cloud.
class HumanShells {
 public:
  struct Params {
    double latency = 0.04;       ///< [s] tracking latency (measurement to use)
    double reaction_time = 0.1;  ///< [s] time until the consumer reacts to the shells
    double padding = 0.02;       ///< [m] constant padding (tracking noise)
    double voxel_margin =
        0.0;  ///< [m] added to the distance of a voxel centre to be covered (e.g. half a voxel diagonal)
    double fusion_distance = 0.25;  ///< [m] voxels this close to a limb's surface enlarge that limb
    double cluster_distance = 0.1;  ///< [m] link distance of the voxel clusters (orphans, stale envelope)
    double max_human_speed = 1.6;   ///< [m/s] ISO 13855 walking speed: growth of the stale envelope
  };

  HumanShells(rossini_core::HumanModel model, Params params);

  /// Shells of a skeleton (joint positions in HumanModel::joints order; velocities in the same order, or
  /// empty). Includes the current voxel enlargements and the orphan voxel clusters of the last fusion.
  std::vector<Shell> update(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities);

  /// Fuses one RS4 human voxel cloud with the skeleton measured at (about) the same time: every voxel
  /// within fusion_distance of a limb's surface enlarges the nearest limb until it is covered; the
  /// other voxels ("orphans") become clusters (voxelEnvelope) kept as extra shells. The enlargement
  /// holds until the next fusion. An empty cloud clears them.
  void fuseVoxels(const std::vector<Vec3>& voxels, const std::vector<Vec3>& positions,
                  const std::vector<Vec3>& velocities);

  /// Conservative shells without a skeleton: the envelope of the voxels grown by max_human_speed * age
  /// (age [s] of the voxel cloud) plus the reaction growth and padding.
  std::vector<Shell> staleEnvelope(const std::vector<Vec3>& voxels, double age) const;

  const rossini_core::HumanModel& model() const { return model_; }
  const Params& params() const { return params_; }
  /// Current per-limb voxel enlargement delta_i [m], HumanModel::capsules order.
  const std::vector<double>& enlargement() const { return delta_; }

 private:
  /// Skeleton capsules grown by speed and padding (without voxel enlargement) into `out`.
  void baseShells(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities,
                  std::vector<Shell>& out) const;

  rossini_core::HumanModel model_;
  Params params_;
  std::vector<std::size_t> ia_, ib_;  ///< joint indices of each capsule's ends
  std::vector<double> delta_;
  std::vector<Shell> orphans_;
};

/// Robot shells of one robot instance of a cell: link capsules at the joint configuration, in `world`
/// (the instance's base_pose), radius + padding + speed (latency + reaction_time).
class RobotShells {
 public:
  struct Params {
    double latency = 0.01;       ///< [s] joint-state latency
    double reaction_time = 0.1;  ///< [s]
    double padding = 0.01;       ///< [m]
  };
  RobotShells(std::string name, rossini_core::KinematicChain chain, const Eigen::Isometry3d& base_pose, Params params);
  /// q [rad | m], qdot [rad/s | m/s] in chain order (qdot may be empty = at rest). Throws
  /// std::invalid_argument for wrong sizes or NaN.
  std::vector<Shell> update(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const;
  const rossini_core::KinematicChain& chain() const { return chain_; }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  rossini_core::KinematicChain chain_;
  Eigen::Isometry3d base_;
  Params params_;
};

/// True when every point is inside at least one shell (distance to the axis <= radius + tolerance).
bool shellsContain(const std::vector<Shell>& shells, const std::vector<Vec3>& points, double tolerance = 1e-9);

}  // namespace rossini_perception
