/// @file capsules.h
/// rossini_msgs/Capsule and CapsuleArray to and from rossini_core capsules, and capsules as rviz markers.
/// Values pass through unchanged (non-finite ones too): the consumers judge them (the execution layer stops on
/// a non-finite shell). Frames: the array's header frame (normally `world`).
#pragma once

#include <rossini_core/geometry.h>
#include <rossini_msgs/CapsuleArray.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rossini_ros {

/// [m] a point of a message, in its frame
geometry_msgs::Point toPoint(const rossini_core::Vec3& v);
rossini_core::Capsule fromMsg(const rossini_msgs::Capsule& c);
/// [m/s] the capsule's worst-case velocity
rossini_core::Vec3 velocityOf(const rossini_msgs::Capsule& c);
rossini_msgs::Capsule toMsg(const rossini_core::Capsule& capsule, const rossini_core::Vec3& velocity,
                            const std::string& id, std::uint8_t owner);

/// The capsules of one owner (rossini_msgs::Capsule::OWNER_*) of an array, in order, with their velocities.
struct CapsuleSet {
  std::vector<rossini_core::Capsule> capsules;
  std::vector<rossini_core::Vec3> velocities;  ///< [m/s] one per capsule
};
CapsuleSet capsulesOf(const rossini_msgs::CapsuleArray& array, std::uint8_t owner);

struct Rgba {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
};
/// A DELETEALL for `ns`, then per capsule a sphere at each end and a cylinder between them. Colour: `colour`,
/// or by owner (human green, robot blue, object orange); an invalid array is grey.
visualization_msgs::MarkerArray capsuleMarkers(const rossini_msgs::CapsuleArray& array, const std::string& ns,
                                               std::optional<Rgba> colour = std::nullopt);

}  // namespace rossini_ros
