#include "rossini_ros/point_cloud.h"

#include <cstring>

namespace rossini_ros {

std::vector<Eigen::Vector3f> toWorldPoints(const sensor_msgs::PointCloud2& cloud,
                                           const Eigen::Isometry3d& world_from_cloud, const std::string& camera) {
  const auto fail = [&](const std::string& what) {
    throw CloudError("camera " + camera + ": cloud in frame '" + cloud.header.frame_id + "': " + what);
  };
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (n == 0) fail("empty cloud (width x height = 0)");
  int offset[3] = {-1, -1, -1};
  const char* names[3] = {"x", "y", "z"};
  for (const auto& f : cloud.fields)
    for (int k = 0; k < 3; ++k)
      if (f.name == names[k]) {
        if (f.datatype != sensor_msgs::PointField::FLOAT32 || f.count != 1)
          fail(std::string("field '") + names[k] + "' is not one FLOAT32");
        offset[k] = static_cast<int>(f.offset);
      }
  for (int k = 0; k < 3; ++k)
    if (offset[k] < 0) fail(std::string("no field '") + names[k] + "' (fields x, y, z FLOAT32 are required)");
  for (int k = 0; k < 3; ++k)
    if (static_cast<std::uint32_t>(offset[k]) + 4 > cloud.point_step) fail("field offsets exceed point_step");
  if (cloud.is_bigendian) fail("big-endian clouds are not supported");
  if (cloud.row_step < cloud.width * cloud.point_step ||
      cloud.data.size() < static_cast<std::size_t>(cloud.row_step) * cloud.height)
    fail("data size " + std::to_string(cloud.data.size()) + " is smaller than row_step x height");
  const Eigen::Matrix3f R = world_from_cloud.rotation().cast<float>();
  const Eigen::Vector3f t = world_from_cloud.translation().cast<float>();
  std::vector<Eigen::Vector3f> out;
  out.reserve(n);
  for (std::uint32_t row = 0; row < cloud.height; ++row) {
    const std::uint8_t* p = cloud.data.data() + static_cast<std::size_t>(row) * cloud.row_step;
    for (std::uint32_t col = 0; col < cloud.width; ++col, p += cloud.point_step) {
      float v[3];
      for (int k = 0; k < 3; ++k) std::memcpy(&v[k], p + offset[k], sizeof(float));
      out.emplace_back(R * Eigen::Vector3f(v[0], v[1], v[2]) + t);
    }
  }
  return out;
}

}  // namespace rossini_ros
