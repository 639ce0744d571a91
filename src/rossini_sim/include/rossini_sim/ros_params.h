/// @file ros_params.h
/// Parameter helpers of the rossini_sim nodes and nodelets (the shared ones live in rossini_ros/params.h).
#pragma once

#include <rossini_ros/params.h>

#include <string>

namespace rossini_sim {

using rossini_ros::optionalParam;
using rossini_ros::requiredParam;

/// `~description_dir`, defaulting to the rossini_description package path.
inline std::string descriptionDirParam(const ros::NodeHandle& pnh) {
  return rossini_ros::packagePathParam(pnh, "description_dir", "rossini_description");
}

}  // namespace rossini_sim
