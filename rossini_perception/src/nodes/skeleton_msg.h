/// @file skeleton_msg.h
/// The HumanSkeleton message of a SkeletonAdapter sample, for the tracker adapter nodes (pose_array_skeleton,
/// tf_skeleton).
#pragma once

#include "rossini_perception/skeleton_adapter.h"

#include <rossini_msgs/HumanSkeleton.h>

#include <boost/make_shared.hpp>

#include <string>

namespace rossini_perception {

inline rossini_msgs::HumanSkeletonPtr skeletonMsg(const SkeletonAdapter::Sample& s, const ros::Time& stamp,
                                                  const std::string& frame) {
  auto out = boost::make_shared<rossini_msgs::HumanSkeleton>();
  out->header.stamp = stamp;
  out->header.frame_id = frame;
  out->names = s.names;
  for (const auto& p : s.positions) {
    geometry_msgs::Point q;
    q.x = p.x(), q.y = p.y(), q.z = p.z();
    out->positions.push_back(q);
  }
  for (const auto& v : s.velocities) {
    geometry_msgs::Vector3 w;
    w.x = v.x(), w.y = v.y(), w.z = v.z();
    out->velocities.push_back(w);
  }
  return out;
}

}  // namespace rossini_perception
