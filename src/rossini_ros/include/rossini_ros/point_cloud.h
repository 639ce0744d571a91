/// @file point_cloud.h
/// sensor_msgs/PointCloud2 -> points in the world frame, with the checks RS4 needs.
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <stdexcept>
#include <string>
#include <vector>

namespace rossini_ros {

/// A cloud the monitor cannot use; what() names the camera, the frame and the problem.
class CloudError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Checks the cloud (fields x, y, z of type FLOAT32, consistent sizes, not empty) and returns its points
/// transformed by world_from_cloud. NaN/Inf points are kept (the monitor ignores them). Throws CloudError
/// "camera <camera>: cloud in frame '<frame>': <problem>".
std::vector<Eigen::Vector3f> toWorldPoints(const sensor_msgs::PointCloud2& cloud,
                                           const Eigen::Isometry3d& world_from_cloud, const std::string& camera);

}  // namespace rossini_ros
