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

/// Refuses a parameter that is no longer read, so that a launch file written for an older rossini does not believe
/// it still sets something (a safety value above all); `instead` says where the value lives now.
inline void refuseRetiredParam(const ros::NodeHandle& nh, const std::string& name, const std::string& instead) {
  if (nh.hasParam(name))
    throw std::runtime_error("parameter " + nh.resolveName(name) + " is no longer read: " + instead);
}

/// The reason refuseRetiredParam gives for the ISO/TS 15066 values of an older launch (ssm_preset, ssm_reaction_time).
inline std::string safetyValuesInCell(const std::string& cell_file) {
  return "the ISO/TS 15066 values (a_max, T_r, C, Z_d, Z_r) are the cell file's 'safety' section (" + cell_file + ")";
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
