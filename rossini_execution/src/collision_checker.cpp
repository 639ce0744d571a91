#include "rossini_execution/collision_checker.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <limits>

namespace rossini_execution {

namespace {

/// A capsule from its end points as an FCL capsule (axis along local z) and its pose.
std::shared_ptr<fcl::CollisionObjectd> capsuleObject(const rossini_core::Capsule& c, double padding) {
  const Eigen::Vector3d axis = c.b - c.a;
  const double length = axis.norm();
  auto shape = std::make_shared<fcl::Capsuled>(c.radius + padding, std::max(length, 1e-9));
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() = (c.a + c.b) / 2.0;
  if (length > 1e-9)
    t.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
  return std::make_shared<fcl::CollisionObjectd>(shape, t);
}

/// An axis-aligned box as an FCL box and its pose.
std::shared_ptr<fcl::CollisionObjectd> boxObject(const rossini_core::Aabb& b) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() = (b.min + b.max) / 2.0;
  const Eigen::Vector3d size = (b.max - b.min).cwiseMax(1e-9);
  return std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()), t);
}

bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  return fcl::collide(&a, &b, req, res) > 0;
}

}  // namespace

struct CollisionChecker::Impl {
  std::vector<std::shared_ptr<fcl::CollisionObjectd>> statics;
  std::vector<rossini_core::Capsule> humans;
  std::vector<std::pair<std::string, std::shared_ptr<fcl::CollisionObjectd>>> keep_out;
};

CollisionChecker::CollisionChecker(rossini_core::KinematicChain chain, const Eigen::Isometry3d& base,
                                   const std::vector<rossini_core::GeometrySpec>& static_geometry, double clearance)
    : chain_(std::move(chain)), base_(base), padding_(clearance), impl_(std::make_unique<Impl>()) {
  for (const auto& g : static_geometry) {
    std::shared_ptr<fcl::CollisionGeometryd> shape;
    if (g.type == rossini_core::GeometrySpec::Type::Box)
      shape = std::make_shared<fcl::Boxd>(g.size.x(), g.size.y(), g.size.z());
    else
      shape = std::make_shared<fcl::Cylinderd>(g.radius, g.length);
    const Eigen::Isometry3d p = g.pose.isometry();
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.linear() = p.linear();
    t.translation() = p.translation();
    impl_->statics.push_back(std::make_shared<fcl::CollisionObjectd>(shape, t));
  }
}

CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;

namespace {
/// The base and the first moving link stand on the mounting surface by design: they are not checked
/// against the static geometry.
bool mountedOnSurface(const rossini_core::KinematicChain& chain, const rossini_core::LinkCapsule& lc) {
  return lc.segment == rossini_core::LinkCapsule::kRoot || chain.jointsBefore(lc.segment) <= 1;
}
}  // namespace

void CollisionChecker::setHumanCapsules(const std::vector<rossini_core::Capsule>& capsules) {
  impl_->humans = capsules;
}

void CollisionChecker::setKeepOut(std::vector<KeepOutBox> boxes) {
  impl_->keep_out.clear();
  for (const auto& b : boxes) impl_->keep_out.emplace_back(b.name, boxObject(b.box));
}

std::vector<std::string> CollisionChecker::keepOutViolations(const Eigen::VectorXd& q) const {
  std::vector<std::string> names;
  if (impl_->keep_out.empty() || !chain_.withinLimits(q)) return names;
  std::vector<std::shared_ptr<fcl::CollisionObjectd>> links;
  for (const auto& cap : chain_.capsules(q))
    links.push_back(capsuleObject({base_ * cap.a, base_ * cap.b, cap.radius}, padding_));
  for (const auto& [name, box] : impl_->keep_out)
    if (std::any_of(links.begin(), links.end(), [&](const auto& link) { return collide(*link, *box); }))
      names.push_back(name);
  return names;
}

bool CollisionChecker::isValid(const Eigen::VectorXd& q, std::string* why) const {
  if (!chain_.withinLimits(q)) {
    if (why) *why = "configuration outside the joint limits or not finite";
    return false;
  }
  const auto caps = chain_.capsules(q);
  for (std::size_t k = 0; k < caps.size(); ++k) {
    const auto& lc = chain_.linkCapsules()[k];
    rossini_core::Capsule c{base_ * caps[k].a, base_ * caps[k].b, caps[k].radius};
    const bool mounted = mountedOnSurface(chain_, lc);
    const auto obj = !mounted || !impl_->keep_out.empty() ? capsuleObject(c, padding_) : nullptr;
    if (!mounted) {
      for (const auto& s : impl_->statics) {
        if (collide(*obj, *s)) {
          if (why) *why = "link " + lc.link + " collides with the cell geometry";
          return false;
        }
      }
    }
    if (!impl_->keep_out.empty()) {
      for (const auto& [name, box] : impl_->keep_out) {
        if (collide(*obj, *box)) {
          if (why) *why = "link " + lc.link + " enters area " + name + ", which the human occupies (avoid_areas)";
          return false;
        }
      }
    }
    for (const auto& h : impl_->humans) {
      if (rossini_core::capsuleDistance({c.a, c.b, c.radius + padding_}, h).distance <= 0.0) {
        if (why) *why = "link " + lc.link + " collides with the human";
        return false;
      }
    }
  }
  return true;
}

double CollisionChecker::clearance(const Eigen::VectorXd& q) const {
  double best = std::numeric_limits<double>::infinity();
  const auto caps = chain_.capsules(q);
  for (std::size_t k = 0; k < caps.size(); ++k) {
    const auto& lc = chain_.linkCapsules()[k];
    rossini_core::Capsule c{base_ * caps[k].a, base_ * caps[k].b, caps[k].radius};
    if (!mountedOnSurface(chain_, lc)) {
      const auto obj = capsuleObject(c, 0.0);
      for (const auto& s : impl_->statics) {
        fcl::DistanceRequestd req;
        fcl::DistanceResultd res;
        fcl::distance(obj.get(), s.get(), req, res);
        best = std::min(best, res.min_distance);
      }
    }
    for (const auto& h : impl_->humans) best = std::min(best, rossini_core::capsuleDistance(c, h).distance);
  }
  return best;
}

double CollisionChecker::humanDistance(const Eigen::VectorXd& q) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& cap : chain_.capsules(q)) {
    const rossini_core::Capsule c{base_ * cap.a, base_ * cap.b, cap.radius + padding_};
    for (const auto& h : impl_->humans) best = std::min(best, rossini_core::capsuleDistance(c, h).distance);
  }
  return best;
}

}  // namespace rossini_execution
