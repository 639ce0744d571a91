/// @file link_capsules.h
/// Capsules of a robot's links from a URDF that does not follow rossini_description's convention (collision elements
/// named "capsule"), such as a cell's own robot_description: every collision element enclosed in one capsule
/// (cylinder, box, sphere, STL mesh), or the capsules of a side file keyed by link name. A capsule encloses the
/// geometry it stands for, so RS4, the shells and the ISO/TS 15066 rows see at least the robot's collision volume.
/// Frames: every capsule in its link's frame [m]. No ROS.
#pragma once

#include "rossini_core/geometry.h"

#include <functional>
#include <string>
#include <vector>

namespace rossini_core {

/// A capsule in a link's frame, before a KinematicChain attaches it.
struct LinkCapsuleSpec {
  std::string link;
  Vec3 a = Vec3::Zero();  ///< [m]
  Vec3 b = Vec3::Zero();  ///< [m]
  double radius = 0.0;    ///< [m]
};

/// Where a KinematicChain's link capsules come from.
struct CapsuleSource {
  enum class Kind {
    Named,      ///< collision elements named "capsule" (cylinders): rossini_description's URDFs
    Collision,  ///< every collision element of the root link and of the chain's links, each in one capsule
    SideFile,   ///< `side`: the links of the chain that have collision geometry must all be in it
  };
  Kind kind = Kind::Named;
  std::vector<LinkCapsuleSpec> side;  ///< Kind::SideFile
  std::string side_file;              ///< Kind::SideFile: its path, for the errors
  /// Kind::Collision: a mesh's filename (package://..., file://..., a path) to a readable path; throws naming what is
  /// missing. Empty: file:// and plain paths only.
  std::function<std::string(const std::string&)> resolve_mesh;
};

/// The capsule along the points' principal axis that holds every point: its segment between the extreme projections
/// on the axis, its radius the largest distance from the axis. Throws std::invalid_argument without points or with a
/// non-finite one.
Capsule enclosingCapsule(const std::vector<Vec3>& points);

/// The capsule along a box's longest edge that holds the box (`size` the full extents [m], centred at the origin of
/// its frame, edges along its axes).
Capsule boxCapsule(const Vec3& size);

/// Vertices of an STL file, binary or ASCII [file units]. Throws std::runtime_error naming the file.
std::vector<Vec3> readStlVertices(const std::string& path);

/// A capsule side file: `capsules: [{link: NAME, a: [x, y, z], b: [x, y, z], radius: R}, ...]` ([m], link frames).
/// Errors (DescriptionError) name the file, the key and the line:column.
CapsuleSource loadCapsuleFile(const std::string& path);

}  // namespace rossini_core
