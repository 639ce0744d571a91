/// @file node_main.h
/// The main() of every rossini node: init, construct the node from (nh, ~), spin; a construction error
/// (bad parameter, bad file) ends the process with exit code 1 and a FATAL line naming the node.
#pragma once

#include <ros/ros.h>

#include <exception>
#include <string>

namespace rossini_ros {

/// Runs `Node(ros::NodeHandle(), ros::NodeHandle("~"))` under ros::spin() as node `name`.
template <class Node>
int spinNode(int argc, char** argv, const std::string& name) {
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    Node node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", name.c_str(), e.what());
    return 1;
  }
  return 0;
}

}  // namespace rossini_ros
