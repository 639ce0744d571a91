#include "rossini_snapshot/markers.h"

#include <rossini_ros/capsules.h>

#include <Eigen/Geometry>

#include <cmath>

namespace rossini_snapshot {
namespace {

using visualization_msgs::Marker;

std_msgs::ColorRGBA rgba(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

using rossini_ros::toPoint;

geometry_msgs::Pose pose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  geometry_msgs::Pose p;
  p.position = toPoint(position);
  p.orientation.x = orientation.x();
  p.orientation.y = orientation.y();
  p.orientation.z = orientation.z();
  p.orientation.w = orientation.w();
  return p;
}

geometry_msgs::Pose pose(const rossini_core::PoseSpec& spec) {
  const Eigen::Isometry3d iso = spec.isometry();
  return pose(iso.translation(), Eigen::Quaterniond(iso.rotation()));
}

Marker marker(const std::string& frame, const std::string& ns, int id, int type, const std_msgs::ColorRGBA& color) {
  Marker m;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color = color;
  m.frame_locked = true;
  return m;
}

Marker label(const std::string& frame, const std::string& ns, int id, const Eigen::Vector3d& at,
             const std::string& text) {
  Marker m = marker(frame, ns, id, Marker::TEXT_VIEW_FACING, rgba(1.0f, 1.0f, 1.0f, 0.9f));
  m.pose.position = toPoint(at);
  m.scale.z = 0.08;
  m.text = text;
  return m;
}

std_msgs::ColorRGBA areaColour(rossini_core::AreaSpec::Access access) {
  switch (access) {
    case rossini_core::AreaSpec::Access::RobotOnly: return rgba(0.9f, 0.2f, 0.2f, 0.15f);
    case rossini_core::AreaSpec::Access::HumanOnly: return rgba(0.2f, 0.8f, 0.2f, 0.15f);
    case rossini_core::AreaSpec::Access::Shared: break;
  }
  return rgba(0.95f, 0.85f, 0.2f, 0.15f);
}

std::string accessName(rossini_core::AreaSpec::Access access) {
  switch (access) {
    case rossini_core::AreaSpec::Access::RobotOnly: return "robot_only";
    case rossini_core::AreaSpec::Access::HumanOnly: return "human_only";
    case rossini_core::AreaSpec::Access::Shared: break;
  }
  return "shared";
}

}  // namespace

visualization_msgs::MarkerArray cellMarkers(const rossini_core::CellDescription& cell) {
  visualization_msgs::MarkerArray out;
  const std::string& frame = cell.frame;
  int id = 0;
  for (const auto& g : cell.static_geometry) {
    const bool box = g.type == rossini_core::GeometrySpec::Type::Box;
    Marker m = marker(frame, "geometry", id++, box ? Marker::CUBE : Marker::CYLINDER, rgba(0.6f, 0.6f, 0.62f, 1.0f));
    m.pose = pose(g.pose);
    if (box) {
      m.scale.x = g.size.x();
      m.scale.y = g.size.y();
      m.scale.z = g.size.z();
    } else {
      m.scale.x = m.scale.y = 2.0 * g.radius;
      m.scale.z = g.length;
    }
    out.markers.push_back(m);
  }

  id = 0;
  for (const auto& a : cell.areas) {
    Marker m = marker(frame, "areas", id, Marker::CUBE, areaColour(a.access));
    const Eigen::Vector3d centre = 0.5 * (a.box.min + a.box.max);
    const Eigen::Vector3d size = a.box.max - a.box.min;
    m.pose.position = toPoint(centre);
    m.scale.x = size.x();
    m.scale.y = size.y();
    m.scale.z = size.z();
    out.markers.push_back(m);
    out.markers.push_back(label(frame, "area_labels", id++,
                                Eigen::Vector3d(centre.x(), centre.y(), a.box.max.z() + 0.05),
                                "area " + a.id + " " + a.name + " (" + accessName(a.access) + ")"));
  }

  id = 0;
  for (const auto& o : cell.objects) {
    Marker m = marker(frame, "objects", id++, Marker::CUBE, rgba(0.65f, 0.45f, 0.25f, 1.0f));
    m.pose = pose(o.pose);
    m.scale.x = o.size.x();
    m.scale.y = o.size.y();
    m.scale.z = o.size.z();
    out.markers.push_back(m);
  }

  id = 0;
  for (const auto& c : cell.cameras) {
    Marker m = marker(frame, "cameras", id, Marker::ARROW, rgba(0.3f, 0.6f, 1.0f, 1.0f));
    const Eigen::Vector3d direction = (c.look_at - c.position).normalized();
    m.points.push_back(toPoint(c.position));
    m.points.push_back(toPoint(c.position + 0.3 * direction));
    m.scale.x = 0.03;  // shaft diameter [m]
    m.scale.y = 0.06;  // head diameter [m]
    m.scale.z = 0.08;  // head length [m]
    out.markers.push_back(m);
    out.markers.push_back(label(frame, "camera_labels", id++, c.position + Eigen::Vector3d(0, 0, 0.1), c.name));
  }
  return out;
}

}  // namespace rossini_snapshot
