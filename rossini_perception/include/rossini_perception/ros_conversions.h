/// @file ros_conversions.h
/// Message conversions and parameter helpers shared by the perception nodes and nodelet (the generic ones
/// live in rossini_ros).
#pragma once

#include "rossini_perception/safety_shells.h"

#include <rossini_msgs/CapsuleArray.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/joint_state.h>
#include <rossini_ros/params.h>

#include <cstdint>
#include <vector>

namespace rossini_perception {

using rossini_ros::optionalParam;
using rossini_ros::packagePathParam;
using rossini_ros::requiredParam;

/// The shells as the array's capsules, all of one owner (rossini_msgs::Capsule::OWNER_*).
inline void toMsg(const std::vector<Shell>& shells, std::uint8_t owner, rossini_msgs::CapsuleArray& out) {
  out.capsules.clear();
  out.capsules.reserve(shells.size());
  for (const Shell& s : shells) out.capsules.push_back(rossini_ros::toMsg(s.capsule, s.velocity, s.id, owner));
}

}  // namespace rossini_perception
