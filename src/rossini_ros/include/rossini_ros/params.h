/// @file params.h
/// Parameter helpers for every rossini node and nodelet: a required parameter fails loudly with its fully
/// resolved name; an optional one falls back to a default but still fails on a wrong type.
#pragma once

#include <ros/node_handle.h>
#include <ros/package.h>

#include <stdexcept>
#include <string>

namespace rossini_ros {

/// Reads a required parameter; throws std::runtime_error naming it when it is missing or of the wrong type.
template <typename T>
T requiredParam(const ros::NodeHandle& nh, const std::string& name) {
  T value;
  if (!nh.getParam(name, value))
    throw std::runtime_error("required parameter " + nh.resolveName(name) + " is missing or has the wrong type");
  return value;
}

/// Reads an optional parameter; throws when it is present with the wrong type.
template <typename T>
T optionalParam(const ros::NodeHandle& nh, const std::string& name, const T& fallback) {
  if (!nh.hasParam(name)) return fallback;
  return requiredParam<T>(nh, name);
}

/// A path parameter that defaults to `suffix` inside a package (e.g. `~description_dir` -> rossini_description).
inline std::string packagePathParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& package,
                                    const std::string& suffix = "") {
  const std::string v = optionalParam<std::string>(pnh, name, "");
  if (!v.empty()) return v;
  const std::string dir = ros::package::getPath(package);
  if (dir.empty())
    throw std::runtime_error("parameter " + pnh.resolveName(name) + " is not set and package " + package +
                             " is not found");
  return dir + suffix;
}

}  // namespace rossini_ros
