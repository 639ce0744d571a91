#include "rossini_core/kinematics.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rossini_core {
namespace {

KDL::Frame toKdl(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  return KDL::Frame(KDL::Rotation::Quaternion(x, y, z, w), KDL::Vector(p.position.x, p.position.y, p.position.z));
}

Eigen::Isometry3d toEigen(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
    t.translation()(r) = f.p(r);
  }
  return t;
}

Vec3 toEigen(const KDL::Vector& v) { return Vec3(v.x(), v.y(), v.z()); }

/// The URDF joint as a KDL joint located at its origin in the parent link frame (as kdl_parser does).
KDL::Joint toKdlJoint(const urdf::Joint& j, const std::string& context) {
  const KDL::Frame f = toKdl(j.parent_to_joint_origin_transform);
  const KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
  switch (j.type) {
    case urdf::Joint::FIXED: return KDL::Joint(j.name, KDL::Joint::None);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: return KDL::Joint(j.name, f.p, f.M * axis, KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC: return KDL::Joint(j.name, f.p, f.M * axis, KDL::Joint::TransAxis);
    default: throw std::runtime_error(context + ": joint '" + j.name + "' has an unsupported type (floating/planar)");
  }
}

/// A collision element as one capsule in its link's frame (link_capsules.h): a cylinder along its axis, a box along
/// its longest edge, a sphere, an STL mesh's vertices (scaled) along their principal axis.
LinkCapsuleSpec collisionCapsule(const urdf::Link& link, const urdf::Collision& col, const CapsuleSource& source) {
  const Eigen::Isometry3d o = toEigen(toKdl(col.origin));
  Capsule local;
  switch (col.geometry->type) {
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*col.geometry);
      local = {Vec3(0, 0, -cyl.length / 2.0), Vec3(0, 0, cyl.length / 2.0), cyl.radius};
      break;
    }
    case urdf::Geometry::SPHERE: {
      local = {Vec3::Zero(), Vec3::Zero(), static_cast<const urdf::Sphere&>(*col.geometry).radius};
      break;
    }
    case urdf::Geometry::BOX: {
      const urdf::Vector3& d = static_cast<const urdf::Box&>(*col.geometry).dim;
      local = boxCapsule(Vec3(d.x, d.y, d.z));
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*col.geometry);
      std::string path = mesh.filename;
      if (source.resolve_mesh)
        path = source.resolve_mesh(mesh.filename);
      else if (path.rfind("file://", 0) == 0)
        path = path.substr(7);
      else if (path.find("://") != std::string::npos)
        throw std::runtime_error("link '" + link.name + "': mesh '" + mesh.filename + "' cannot be resolved here");
      std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
      if (ext != ".stl")
        throw std::runtime_error("link '" + link.name + "': mesh '" + mesh.filename +
                                 "': only STL meshes are read (convert it, or give a capsule side file)");
      std::vector<Vec3> vertices = readStlVertices(path);
      for (Vec3& v : vertices) v = v.cwiseProduct(Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z));
      local = enclosingCapsule(vertices);
      break;
    }
    default: throw std::runtime_error("link '" + link.name + "': a collision geometry of unknown type");
  }
  return {link.name, o * local.a, o * local.b, local.radius};
}

/// The capsules of one link from `source` (see CapsuleSource).
std::vector<LinkCapsuleSpec> capsulesOfLink(const urdf::Link& link, const CapsuleSource& source) {
  std::vector<LinkCapsuleSpec> out;
  switch (source.kind) {
    case CapsuleSource::Kind::Named:
      for (const auto& col : link.collision_array) {
        if (!col || col->name != "capsule" || !col->geometry) continue;
        if (col->geometry->type != urdf::Geometry::CYLINDER)
          throw std::runtime_error("link '" + link.name + "': collision 'capsule' must be a cylinder");
        out.push_back(collisionCapsule(link, *col, source));
      }
      break;
    case CapsuleSource::Kind::Collision:
      for (const auto& col : link.collision_array)
        if (col && col->geometry) out.push_back(collisionCapsule(link, *col, source));
      break;
    case CapsuleSource::Kind::SideFile:
      for (const LinkCapsuleSpec& s : source.side)
        if (s.link == link.name) out.push_back(s);
      if (out.empty() && !link.collision_array.empty())
        throw std::runtime_error(source.side_file + ": link '" + link.name +
                                 "' has collision geometry but no capsule: RS4 and the shells would not see it");
      break;
  }
  return out;
}

}  // namespace

KinematicChain KinematicChain::fromUrdfFile(const std::string& path, const std::string& root_link,
                                            const std::string& tip_link, const CapsuleSource& capsules) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return fromUrdfString(ss.str(), root_link, tip_link, capsules);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

KinematicChain KinematicChain::fromUrdfString(const std::string& urdf_xml, const std::string& root_link,
                                              const std::string& tip_link, const CapsuleSource& capsules) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw std::runtime_error("the URDF does not parse");
  if (!model->getLink(root_link)) throw std::runtime_error("root link '" + root_link + "' is not in the URDF");
  if (!model->getLink(tip_link)) throw std::runtime_error("tip link '" + tip_link + "' is not in the URDF");

  // Walk from the tip up to the root.
  std::vector<urdf::LinkConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr l = model->getLink(tip_link); l && l->name != root_link;) {
    path.push_back(l);
    if (!l->parent_joint)
      throw std::runtime_error("tip link '" + tip_link + "' is not below root link '" + root_link + "'");
    l = model->getLink(l->parent_joint->parent_link_name);
  }

  KinematicChain c;
  std::vector<double> lower, upper, velocity;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& j = *(*it)->parent_joint;
    const KDL::Joint kj = toKdlJoint(j, "link '" + (*it)->name + "'");
    c.chain_.addSegment(KDL::Segment((*it)->name, kj, toKdl(j.parent_to_joint_origin_transform)));
    c.link_names_.push_back((*it)->name);
    if (kj.getType() != KDL::Joint::None) {
      c.joint_names_.push_back(j.name);
      const bool bounded = j.type != urdf::Joint::CONTINUOUS && j.limits;
      lower.push_back(bounded ? j.limits->lower : -std::numeric_limits<double>::infinity());
      upper.push_back(bounded ? j.limits->upper : std::numeric_limits<double>::infinity());
      velocity.push_back(j.limits ? j.limits->velocity : std::numeric_limits<double>::infinity());
    }
    c.joints_before_.push_back(c.joint_names_.size());
  }
  c.lower_ = Eigen::Map<Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  c.upper_ = Eigen::Map<Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));
  c.velocity_ = Eigen::Map<Eigen::VectorXd>(velocity.data(), static_cast<Eigen::Index>(velocity.size()));

  // Capsules: the root link and every link of the chain may carry them.
  auto addCapsules = [&](const urdf::Link& link, std::size_t segment) {
    for (const LinkCapsuleSpec& s : capsulesOfLink(link, capsules))
      c.capsules_.push_back({link.name, segment, s.a, s.b, s.radius});
  };
  addCapsules(*model->getLink(root_link), LinkCapsule::kRoot);
  for (std::size_t i = 0; i < c.link_names_.size(); ++i) addCapsules(*model->getLink(c.link_names_[i]), i);
  if (capsules.kind == CapsuleSource::Kind::SideFile)
    for (const LinkCapsuleSpec& s : capsules.side)
      if (s.link != root_link && std::find(c.link_names_.begin(), c.link_names_.end(), s.link) == c.link_names_.end())
        throw std::runtime_error(capsules.side_file + ": link '" + s.link + "' is not in the chain " + root_link +
                                 " -> " + tip_link);
  return c;
}

std::size_t KinematicChain::linkIndex(const std::string& link) const {
  for (std::size_t i = 0; i < link_names_.size(); ++i)
    if (link_names_[i] == link) return i;
  throw std::out_of_range("link '" + link + "' is not in the kinematic chain");
}

bool KinematicChain::withinLimits(const Eigen::VectorXd& q, double tolerance) const {
  if (static_cast<std::size_t>(q.size()) != dof() || !q.allFinite()) return false;
  return ((q.array() >= lower_.array() - tolerance) && (q.array() <= upper_.array() + tolerance)).all();
}

void KinematicChain::checkConfiguration(const Eigen::VectorXd& q) const {
  if (static_cast<std::size_t>(q.size()) != dof())
    throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " values, the chain has " +
                                std::to_string(dof()) + " joints");
  if (!q.allFinite()) throw std::invalid_argument("configuration has a non-finite value");
}

std::vector<Eigen::Isometry3d> KinematicChain::linkPoses(const Eigen::VectorXd& q) const {
  checkConfiguration(q);
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(chain_.getNrOfSegments());
  KDL::Frame t = KDL::Frame::Identity();
  std::size_t j = 0;
  for (const KDL::Segment& seg : chain_.segments) {
    const bool movable = seg.getJoint().getType() != KDL::Joint::None;
    t = t * seg.pose(movable ? q(static_cast<Eigen::Index>(j++)) : 0.0);
    poses.push_back(toEigen(t));
  }
  return poses;
}

Matrix6X KinematicChain::pointJacobian(const Eigen::VectorXd& q, std::size_t link, const Vec3& point_in_link) const {
  checkConfiguration(q);
  if (link >= link_names_.size()) throw std::out_of_range("link index " + std::to_string(link) + " out of range");
  Matrix6X jac = Matrix6X::Zero(6, static_cast<Eigen::Index>(dof()));
  // Joint axes and origins in the root frame, for the joints up to and including segment `link`.
  std::vector<std::pair<Vec3, Vec3>> axes;  // (origin, axis)
  std::vector<bool> revolute;
  KDL::Frame t = KDL::Frame::Identity();
  std::size_t j = 0;
  for (std::size_t k = 0; k <= link; ++k) {
    const KDL::Segment& seg = chain_.segments[k];
    const KDL::Joint& joint = seg.getJoint();
    const bool movable = joint.getType() != KDL::Joint::None;
    if (movable) {
      axes.emplace_back(toEigen(t * joint.JointOrigin()), toEigen(t.M * joint.JointAxis()).normalized());
      revolute.push_back(joint.getType() == KDL::Joint::RotAxis);
    }
    t = t * seg.pose(movable ? q(static_cast<Eigen::Index>(j++)) : 0.0);
  }
  const Vec3 p = toEigen(t) * point_in_link;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const auto& [origin, axis] = axes[i];
    if (revolute[i]) {
      jac.block<3, 1>(0, static_cast<Eigen::Index>(i)) = axis.cross(p - origin);
      jac.block<3, 1>(3, static_cast<Eigen::Index>(i)) = axis;
    } else {
      jac.block<3, 1>(0, static_cast<Eigen::Index>(i)) = axis;
    }
  }
  return jac;
}

Matrix6X KinematicChain::linkJacobian(const Eigen::VectorXd& q, std::size_t link) const {
  return pointJacobian(q, link, Vec3::Zero());
}

std::vector<Capsule> KinematicChain::capsules(const Eigen::VectorXd& q) const {
  const std::vector<Eigen::Isometry3d> poses = linkPoses(q);
  std::vector<Capsule> out;
  out.reserve(capsules_.size());
  for (const LinkCapsule& lc : capsules_) {
    const Eigen::Isometry3d& t = lc.segment == LinkCapsule::kRoot ? Eigen::Isometry3d::Identity() : poses[lc.segment];
    out.push_back({t * lc.a, t * lc.b, lc.radius});
  }
  return out;
}

}  // namespace rossini_core
