/// @file markers.h
/// rviz markers for what rviz cannot show by itself: a cell's static geometry, work areas, cameras and
/// objects (from a rossini_core::CellDescription). Capsule arrays: rossini_ros::capsuleMarkers.
#pragma once

#include <rossini_core/description.h>
#include <rossini_msgs/CapsuleArray.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

namespace rossini_snapshot {

/// Markers of a cell in frame `world`, namespaces "geometry" (grey boxes and cylinders), "areas"
/// (translucent boxes: shared yellow, robot_only red, human_only green), "area_labels", "objects"
/// (brown boxes), "cameras" (an arrow from the optical centre towards look_at) and "camera_labels".
/// Every marker has a stamp of zero (latest TF) and no lifetime.
visualization_msgs::MarkerArray cellMarkers(const rossini_core::CellDescription& cell);

}  // namespace rossini_snapshot
