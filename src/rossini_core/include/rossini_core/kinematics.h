/// @file kinematics.h
/// Serial kinematic chains built from URDF: link poses, the per-link jacobians of eq. 3.17 and the
/// capsules of the links (collision geometry convention of rossini_description).
///
/// The URDF is parsed with urdfdom and converted to a KDL chain here rather than with kdl_parser,
/// because Debian's kdl_parser links roscpp and this library must stay ROS-free.
#pragma once

#include "rossini_core/geometry.h"
#include "rossini_core/link_capsules.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <kdl/chain.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace rossini_core {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// A capsule rigidly attached to a link, in that link's frame. By default from the URDF collision element named
/// "capsule": a cylinder whose axis is the z axis of the collision origin; the segment end points are
/// origin +- (length / 2) z. CapsuleSource gives the other ways (every collision element, a side file).
struct LinkCapsule {
  static constexpr std::size_t kRoot = static_cast<std::size_t>(-1);  ///< segment value of the root link
  std::string link;                                                   ///< URDF link name
  std::size_t segment;  ///< index of the link in KinematicChain::linkNames(), or kRoot for the root link
  Vec3 a;               ///< [m] in the link frame
  Vec3 b;               ///< [m] in the link frame
  double radius;        ///< [m]
};

/// A serial chain from a root link to a tip link.
/// Frames: every pose and jacobian is expressed in the root link's frame (e.g. `base_link`).
/// Jacobians: rows 0-2 linear velocity [m/s per rad/s or m/s], rows 3-5 angular velocity [rad/s per ...].
class KinematicChain {
 public:
  /// Builds the chain from a URDF document. Throws std::runtime_error naming the URDF/link when the
  /// document does not parse, the links do not exist, tip is not below root, or a joint type is
  /// unsupported (floating, planar). `capsules` says where the link capsules come from; with Kind::Collision a link's
  /// mesh that cannot be read, and with Kind::SideFile a side capsule of a link outside the chain or a link with
  /// collision geometry and no side capsule (RS4 and the shells would not see it), throw naming the link.
  static KinematicChain fromUrdfString(const std::string& urdf_xml, const std::string& root_link,
                                       const std::string& tip_link, const CapsuleSource& capsules = {});
  /// Same from a file; errors name the file.
  static KinematicChain fromUrdfFile(const std::string& path, const std::string& root_link, const std::string& tip_link,
                                     const CapsuleSource& capsules = {});

  /// Number of movable joints n.
  std::size_t dof() const { return joint_names_.size(); }
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  /// Links along the chain (excluding the root), one per KDL segment, root to tip.
  const std::vector<std::string>& linkNames() const { return link_names_; }
  /// Index of a link in linkNames(); throws std::out_of_range naming it if absent.
  std::size_t linkIndex(const std::string& link) const;
  /// Number of movable joints that move link i (joints of segments 0..i).
  std::size_t jointsBefore(std::size_t link) const { return joints_before_.at(link); }

  /// Joint limits [rad] or [m]; continuous joints get -inf/+inf.
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  /// Velocity limits [rad/s] or [m/s] from the URDF <limit velocity>.
  const Eigen::VectorXd& velocityLimits() const { return velocity_; }
  /// True when every q_i is finite and within its limits (+ tolerance).
  bool withinLimits(const Eigen::VectorXd& q, double tolerance = 1e-9) const;

  /// Pose of every link of linkNames() in the root frame. Throws std::invalid_argument if q has the
  /// wrong size or a non-finite entry.
  std::vector<Eigen::Isometry3d> linkPoses(const Eigen::VectorXd& q) const;
  /// Pose of the tip link in the root frame.
  Eigen::Isometry3d tipPose(const Eigen::VectorXd& q) const { return linkPoses(q).back(); }

  /// Jacobian J_i of the origin of link i, 6 x n: the first jointsBefore(i) columns relate those joints'
  /// velocities to the link's linear and angular velocity, the remaining columns are zero (the padded
  /// [J_i 0] of eq. 3.17).
  Matrix6X linkJacobian(const Eigen::VectorXd& q, std::size_t link) const;
  /// Jacobian (6 x n, padded the same way) of a point rigidly attached to link i, given in link i's frame.
  Matrix6X pointJacobian(const Eigen::VectorXd& q, std::size_t link, const Vec3& point_in_link) const;

  /// Capsules of the links that have one (URDF collision named "capsule"), in link frames.
  const std::vector<LinkCapsule>& linkCapsules() const { return capsules_; }
  /// The same capsules in the root frame at configuration q, in the order of linkCapsules().
  std::vector<Capsule> capsules(const Eigen::VectorXd& q) const;

 private:
  void checkConfiguration(const Eigen::VectorXd& q) const;

  KDL::Chain chain_;
  std::vector<std::string> joint_names_;
  std::vector<std::string> link_names_;
  std::vector<std::size_t> joints_before_;
  Eigen::VectorXd lower_, upper_, velocity_;
  std::vector<LinkCapsule> capsules_;
};

}  // namespace rossini_core
