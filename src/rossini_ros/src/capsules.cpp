#include "rossini_ros/capsules.h"

#include <Eigen/Geometry>

namespace rossini_ros {

namespace {

rossini_core::Vec3 vec(const geometry_msgs::Point& p) { return {p.x, p.y, p.z}; }

std_msgs::ColorRGBA rgba(const Rgba& c) {
  std_msgs::ColorRGBA out;
  out.r = c.r;
  out.g = c.g;
  out.b = c.b;
  out.a = c.a;
  return out;
}

Rgba ownerColour(std::uint8_t owner) {
  if (owner == rossini_msgs::Capsule::OWNER_ROBOT) return {0.3f, 0.5f, 1.0f, 0.6f};
  if (owner == rossini_msgs::Capsule::OWNER_OBJECT) return {0.8f, 0.6f, 0.3f, 0.6f};
  return {0.3f, 0.9f, 0.4f, 0.6f};
}

}  // namespace

geometry_msgs::Point toPoint(const rossini_core::Vec3& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

rossini_core::Capsule fromMsg(const rossini_msgs::Capsule& c) { return {vec(c.a), vec(c.b), c.radius}; }

rossini_core::Vec3 velocityOf(const rossini_msgs::Capsule& c) { return {c.velocity.x, c.velocity.y, c.velocity.z}; }

rossini_msgs::Capsule toMsg(const rossini_core::Capsule& capsule, const rossini_core::Vec3& velocity,
                            const std::string& id, std::uint8_t owner) {
  rossini_msgs::Capsule c;
  c.id = id;
  c.owner = owner;
  c.a = toPoint(capsule.a);
  c.b = toPoint(capsule.b);
  c.radius = capsule.radius;
  c.velocity.x = velocity.x();
  c.velocity.y = velocity.y();
  c.velocity.z = velocity.z();
  return c;
}

CapsuleSet capsulesOf(const rossini_msgs::CapsuleArray& array, std::uint8_t owner) {
  CapsuleSet out;
  for (const auto& c : array.capsules) {
    if (c.owner != owner) continue;
    out.capsules.push_back(fromMsg(c));
    out.velocities.push_back(velocityOf(c));
  }
  return out;
}

visualization_msgs::MarkerArray capsuleMarkers(const rossini_msgs::CapsuleArray& array, const std::string& ns,
                                               std::optional<Rgba> colour) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  Marker clear;
  clear.header = array.header;
  clear.ns = ns;
  clear.action = Marker::DELETEALL;
  out.markers.push_back(clear);
  int id = 0;
  auto marker = [&](int type, const Rgba& c) {
    Marker m;
    m.header = array.header;
    m.ns = ns;
    m.id = id++;
    m.type = type;
    m.action = Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.color = rgba(c);
    m.frame_locked = true;
    return m;
  };
  for (const auto& msg : array.capsules) {
    const Rgba c = !array.valid ? Rgba{0.5f, 0.5f, 0.5f, 0.4f} : colour ? *colour : ownerColour(msg.owner);
    const rossini_core::Capsule capsule = fromMsg(msg);
    const double diameter = 2.0 * capsule.radius;
    for (const rossini_core::Vec3& end : {capsule.a, capsule.b}) {
      Marker s = marker(Marker::SPHERE, c);
      s.pose.position = toPoint(end);
      s.scale.x = s.scale.y = s.scale.z = diameter;
      out.markers.push_back(s);
    }
    const rossini_core::Vec3 d = capsule.b - capsule.a;
    const double length = d.norm();
    if (!(length > 1e-9)) continue;
    Marker m = marker(Marker::CYLINDER, c);
    m.pose.position = toPoint(0.5 * (capsule.a + capsule.b));
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(rossini_core::Vec3::UnitZ(), d / length);
    m.pose.orientation.x = q.x();
    m.pose.orientation.y = q.y();
    m.pose.orientation.z = q.z();
    m.pose.orientation.w = q.w();
    m.scale.x = m.scale.y = diameter;
    m.scale.z = length;
    out.markers.push_back(m);
  }
  return out;
}

}  // namespace rossini_ros
