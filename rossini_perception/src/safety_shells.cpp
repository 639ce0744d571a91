#include "rossini_perception/safety_shells.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace rossini_perception {

namespace {

struct CellKey {
  long x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    return static_cast<std::size_t>(k.x * 73856093L) ^ static_cast<std::size_t>(k.y * 19349663L) ^
           static_cast<std::size_t>(k.z * 83492791L);
  }
};

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

std::vector<Shell> voxelEnvelope(const std::vector<Vec3>& points, double link_distance, double margin,
                                 const std::string& prefix) {
  std::vector<Shell> out;
  if (points.empty()) return out;
  if (!(link_distance > 0.0)) throw std::invalid_argument("voxelEnvelope: link_distance must be > 0");
  // Grid of cell size link_distance: points closer than link_distance are in the same or adjacent cells.
  std::unordered_map<CellKey, std::vector<std::size_t>, CellHash> grid;
  grid.reserve(points.size());
  const auto key = [&](const Vec3& p) {
    return CellKey{static_cast<long>(std::floor(p.x() / link_distance)),
                   static_cast<long>(std::floor(p.y() / link_distance)),
                   static_cast<long>(std::floor(p.z() / link_distance))};
  };
  for (std::size_t i = 0; i < points.size(); ++i) grid[key(points[i])].push_back(i);
  std::vector<std::size_t> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0);
  const double d2 = link_distance * link_distance;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CellKey k = key(points[i]);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find(CellKey{k.x + dx, k.y + dy, k.z + dz});
          if (it == grid.end()) continue;
          for (std::size_t j : it->second)
            if (j > i && (points[i] - points[j]).squaredNorm() <= d2) parent[findRoot(parent, i)] = findRoot(parent, j);
        }
  }
  std::unordered_map<std::size_t, std::vector<std::size_t>> clusters;
  for (std::size_t i = 0; i < points.size(); ++i) clusters[findRoot(parent, i)].push_back(i);
  std::vector<std::vector<std::size_t>> ordered;
  for (auto& [root, members] : clusters) ordered.push_back(std::move(members));
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  for (const auto& members : ordered) {
    Vec3 mean = Vec3::Zero();
    for (std::size_t i : members) mean += points[i];
    mean /= static_cast<double>(members.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t i : members) cov += (points[i] - mean) * (points[i] - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Vec3 axis = eig.eigenvectors().col(2).normalized();
    double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
    for (std::size_t i : members) {
      const double t = (points[i] - mean).dot(axis);
      tmin = std::min(tmin, t);
      tmax = std::max(tmax, t);
    }
    // Shorten the axis by the perpendicular spread so that the caps, not the axis, reach the extremes.
    double perp = 0.0;
    for (std::size_t i : members) {
      const Vec3 d = points[i] - mean;
      perp = std::max(perp, (d - d.dot(axis) * axis).norm());
    }
    const double shrink = std::min(perp, 0.5 * (tmax - tmin));
    Shell s;
    s.id = prefix + std::to_string(out.size());
    s.capsule.a = mean + (tmin + shrink) * axis;
    s.capsule.b = mean + (tmax - shrink) * axis;
    double r = 0.0;
    for (std::size_t i : members)
      r = std::max(r, rossini_core::closestPointOnSegment(points[i], s.capsule.a, s.capsule.b).distance);
    s.capsule.radius = r + margin;
    out.push_back(std::move(s));
  }
  return out;
}

// ------------------------------------------------------------------ human

HumanShells::HumanShells(rossini_core::HumanModel model, Params params) : model_(std::move(model)), params_(params) {
  if (!(params_.latency >= 0 && params_.reaction_time >= 0 && params_.padding >= 0 && params_.voxel_margin >= 0 &&
        params_.fusion_distance >= 0 && params_.cluster_distance > 0 && params_.max_human_speed >= 0))
    throw std::invalid_argument("HumanShells: times, margins and speeds must be >= 0 (cluster_distance > 0)");
  for (const auto& c : model_.capsules) {
    ia_.push_back(model_.jointIndex(c.a));
    ib_.push_back(model_.jointIndex(c.b));
  }
  delta_.assign(model_.capsules.size(), 0.0);
}

void HumanShells::baseShells(const std::vector<Vec3>& p, const std::vector<Vec3>& v, std::vector<Shell>& out) const {
  if (p.size() != model_.joints.size())
    throw std::invalid_argument("HumanShells: " + std::to_string(p.size()) + " joint positions, the model has " +
                                std::to_string(model_.joints.size()));
  const bool have_v = v.size() == p.size();
  const double horizon = params_.latency + params_.reaction_time;
  out.resize(model_.capsules.size());
  for (std::size_t i = 0; i < model_.capsules.size(); ++i) {
    Shell& s = out[i];
    s.id = model_.capsules[i].name;
    s.capsule.a = p[ia_[i]];
    s.capsule.b = p[ib_[i]];
    if (have_v)
      s.velocity = v[ia_[i]].squaredNorm() >= v[ib_[i]].squaredNorm() ? v[ia_[i]] : v[ib_[i]];
    else
      s.velocity.setZero();
    s.capsule.radius = model_.capsules[i].radius + s.velocity.norm() * horizon + params_.padding;
  }
}

std::vector<Shell> HumanShells::update(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities) {
  std::vector<Shell> out;
  out.reserve(model_.capsules.size() + orphans_.size());
  baseShells(positions, velocities, out);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].capsule.radius += delta_[i];
  out.insert(out.end(), orphans_.begin(), orphans_.end());
  return out;
}

void HumanShells::fuseVoxels(const std::vector<Vec3>& voxels, const std::vector<Vec3>& positions,
                             const std::vector<Vec3>& velocities) {
  std::vector<Shell> base;
  baseShells(positions, velocities, base);
  std::fill(delta_.begin(), delta_.end(), 0.0);
  std::vector<Vec3> orphans;
  for (const Vec3& p : voxels) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_i = 0;
    double best_axis = 0.0;
    for (std::size_t i = 0; i < base.size(); ++i) {
      const double axis = rossini_core::closestPointOnSegment(p, base[i].capsule.a, base[i].capsule.b).distance;
      const double surface = axis - base[i].capsule.radius;
      if (surface < best) {
        best = surface;
        best_i = i;
        best_axis = axis;
      }
    }
    if (best + params_.voxel_margin <= 0.0) continue;  // already covered
    if (best <= params_.fusion_distance) {
      delta_[best_i] = std::max(delta_[best_i], best_axis + params_.voxel_margin - base[best_i].capsule.radius);
    } else {
      orphans.push_back(p);
    }
  }
  const double growth = params_.max_human_speed * (params_.latency + params_.reaction_time) + params_.padding;
  orphans_ = voxelEnvelope(orphans, params_.cluster_distance, params_.voxel_margin + growth, "voxels_");
}

std::vector<Shell> HumanShells::staleEnvelope(const std::vector<Vec3>& voxels, double age) const {
  const double growth = params_.max_human_speed * (std::max(0.0, age) + params_.reaction_time) + params_.padding;
  return voxelEnvelope(voxels, params_.cluster_distance, params_.voxel_margin + growth, "envelope_");
}

// ------------------------------------------------------------------ robot

RobotShells::RobotShells(std::string name, rossini_core::KinematicChain chain, const Eigen::Isometry3d& base_pose,
                         Params params)
    : name_(std::move(name)), chain_(std::move(chain)), base_(base_pose), params_(params) {
  if (!(params_.latency >= 0 && params_.reaction_time >= 0 && params_.padding >= 0))
    throw std::invalid_argument("RobotShells: latency, reaction_time and padding must be >= 0");
}

std::vector<Shell> RobotShells::update(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) const {
  const bool have_v = qdot.size() != 0;
  if (have_v && (qdot.size() != q.size() || !qdot.allFinite()))
    throw std::invalid_argument("RobotShells " + name_ + ": joint velocities of wrong size or not finite");
  const auto poses = chain_.linkPoses(q);  // checks q
  const double horizon = params_.latency + params_.reaction_time;
  std::vector<Shell> out;
  out.reserve(chain_.linkCapsules().size());
  for (const auto& lc : chain_.linkCapsules()) {
    const Eigen::Isometry3d link = lc.segment == rossini_core::LinkCapsule::kRoot ? base_ : base_ * poses[lc.segment];
    Shell s;
    s.id = name_ + "/" + lc.link;
    s.capsule.a = link * lc.a;
    s.capsule.b = link * lc.b;
    if (have_v && lc.segment != rossini_core::LinkCapsule::kRoot) {
      const Vec3 va = base_.linear() * (chain_.pointJacobian(q, lc.segment, lc.a).topRows<3>() * qdot);
      const Vec3 vb = base_.linear() * (chain_.pointJacobian(q, lc.segment, lc.b).topRows<3>() * qdot);
      s.velocity = va.squaredNorm() >= vb.squaredNorm() ? va : vb;
    }
    s.capsule.radius = lc.radius + params_.padding + s.velocity.norm() * horizon;
    out.push_back(std::move(s));
  }
  return out;
}

bool shellsContain(const std::vector<Shell>& shells, const std::vector<Vec3>& points, double tolerance) {
  for (const Vec3& p : points) {
    bool in = false;
    for (const Shell& s : shells)
      if (rossini_core::closestPointOnSegment(p, s.capsule.a, s.capsule.b).distance <= s.capsule.radius + tolerance) {
        in = true;
        break;
      }
    if (!in) return false;
  }
  return true;
}

}  // namespace rossini_perception
