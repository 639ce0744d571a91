/// @file skeleton_msg.h
/// What the tracker adapter nodes (pose_array_skeleton, tf_skeleton) share: their SkeletonAdapter from the common
/// parameters, and the HumanSkeleton message of a sample.
#pragma once

#include "rossini_perception/skeleton_adapter.h"

#include <ros/node_handle.h>
#include <rossini_core/description.h>
#include <rossini_msgs/HumanSkeleton.h>
#include <rossini_ros/params.h>

#include <boost/make_shared.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace rossini_perception {

/// The adapter of ~joint_names (required), ~max_gap (0.1 s) and the human model (~human_model, default
/// ~description_dir's human/human.yaml); throws naming the parameter.
inline std::unique_ptr<SkeletonAdapter> adapterFromParams(const ros::NodeHandle& pnh) {
  const std::string description_dir = rossini_ros::packagePathParam(pnh, "description_dir", "rossini_description");
  const std::string model_file =
      rossini_ros::optionalParam<std::string>(pnh, "human_model", description_dir + "/human/human.yaml");
  const auto names = rossini_ros::requiredParam<std::vector<std::string>>(pnh, "joint_names");
  const double max_gap = rossini_ros::optionalParam(pnh, "max_gap", 0.1);
  try {
    return std::make_unique<SkeletonAdapter>(names, rossini_core::loadHumanModel(model_file).joints, max_gap);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("parameter " + pnh.resolveName("joint_names") + ": " + e.what());
  }
}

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
