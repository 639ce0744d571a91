/// @file nodelet_main.h
/// The main() of every node that runs one of rossini's nodelets in a process of its own (for integrators
/// without a nodelet manager): init as `name`, load `type` under the node's name with the command line's
/// remappings, spin. A nodelet that cannot be loaded (or whose onInit throws: a bad parameter, a bad file) ends
/// the process with exit code 1 and a FATAL line.
#pragma once

#include <nodelet/loader.h>
#include <ros/ros.h>

#include <string>

namespace rossini_ros {

inline int runNodelet(int argc, char** argv, const std::string& name, const std::string& type) {
  ros::init(argc, argv, name);
  nodelet::Loader loader;
  const nodelet::M_string remappings(ros::names::getRemappings());
  const nodelet::V_string args;
  if (!loader.load(ros::this_node::getName(), type, remappings, args)) {
    ROS_FATAL("could not load %s", type.c_str());
    return 1;
  }
  ros::spin();
  return 0;
}

}  // namespace rossini_ros
