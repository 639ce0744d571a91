#include "rossini_ros/robot_bases.h"

#include "rossini_ros/params.h"

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>

namespace rossini_ros {
namespace {

std::string poseText(const rossini_core::PoseSpec& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "xyz (%.3f, %.3f, %.3f) m, rpy (%.3f, %.3f, %.3f) rad", p.xyz.x(), p.xyz.y(),
                p.xyz.z(), p.rpy.x(), p.rpy.y(), p.rpy.z());
  return buf;
}

}  // namespace

std::vector<std::string> applyRobotBasesFromTf(rossini_core::CellDescription& cell, const ros::NodeHandle& pnh,
                                               const std::string& description_dir) {
  std::vector<std::string> log;
  if (!optionalParam<bool>(pnh, "robot_base_from_tf", false)) return log;
  const auto frames = optionalParam<std::map<std::string, std::string>>(pnh, "robot_base_frames", {});
  for (const auto& [name, frame] : frames)
    if (std::none_of(cell.robots.begin(), cell.robots.end(), [&](const auto& r) { return r.name == name; }))
      throw std::runtime_error("parameter " + pnh.resolveName("robot_base_frames") + " names robot '" + name +
                               "', which cell " + cell.name + " does not have");
  const double timeout = optionalParam<double>(pnh, "tf_timeout", 5.0);
  if (!(timeout > 0.0)) throw std::runtime_error("parameter " + pnh.resolveName("tf_timeout") + " must be > 0");

  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer, ros::NodeHandle(), true);
  for (auto& robot : cell.robots) {
    const auto it = frames.find(robot.name);
    const std::string frame =
        it != frames.end() ? it->second
                           : robot.name + "/" + rossini_core::loadRobotModel(description_dir, robot.model).root_link;
    // Wall time: at start the sim clock may not run yet, and a static transform needs no particular stamp.
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
    std::string error;
    while (!buffer.canTransform(cell.frame, frame, ros::Time(0), &error)) {
      if (ros::WallTime::now() > deadline || !ros::ok())
        throw std::runtime_error(pnh.resolveName("robot_base_from_tf") + " is true but TF has no transform from '" +
                                 cell.frame + "' (the cell frame) to '" + frame + "' (robot " + robot.name +
                                 "'s base) after " + std::to_string(timeout) + " s" +
                                 (error.empty() ? std::string() : ": " + error));
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      error.clear();
    }
    const Eigen::Isometry3d t = tf2::transformToEigen(buffer.lookupTransform(cell.frame, frame, ros::Time(0)));
    const rossini_core::PoseSpec from_tf = rossini_core::PoseSpec::fromIsometry(t);
    log.push_back("robot " + robot.name + ": base pose from TF (" + cell.frame + " -> " + frame +
                  "): " + poseText(from_tf) + "; the cell file has " + poseText(robot.base_pose));
    robot.base_pose = from_tf;
  }
  return log;
}

}  // namespace rossini_ros
