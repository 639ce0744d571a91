#include "rossini_execution/ground_truth_check.h"

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace rossini_execution {

using rossini_core::Capsule;
using rossini_core::Vec3;

void GroundTruthCheck::checkZones(double t, const Eigen::VectorXd& q) {
  if (zones_.empty()) return;
  const auto links = chain_.capsules(q);
  bool inside = false;
  for (std::size_t k = 0; k < links.size(); ++k) {
    const Capsule world{base_ * links[k].a, base_ * links[k].b, links[k].radius};
    for (const auto& z : zones_) {
      const double d = rossini_core::capsuleBoxDistance(world, z.min, z.max);
      tally_.min_zone_clearance = std::min(tally_.min_zone_clearance, d);
      if (d > 0.0 || inside) continue;
      inside = true;
      if (tally_.first_intrusions.size() < kKeptViolations) {
        char line[200];
        std::snprintf(line, sizeof line, "t %.3f s %s: %.3f m into zone %s", t, chain_.linkCapsules()[k].link.c_str(),
                      -d, z.name.c_str());
        tally_.first_intrusions.emplace_back(line);
      }
    }
  }
  if (inside) ++tally_.zone_intrusions;
}

GroundTruthCheck::GroundTruthCheck(rossini_core::KinematicChain chain, Eigen::Isometry3d base,
                                   rossini_core::SsmParameters ssm)
    : chain_(std::move(chain)), base_(base), ssm_(ssm) {}

void GroundTruthCheck::check(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& q_dot,
                             const std::vector<TrueHumanCapsule>& human) {
  if (q.size() != static_cast<Eigen::Index>(chain_.dof()) || q_dot.size() != q.size() || !q.allFinite() ||
      !q_dot.allFinite())
    throw std::invalid_argument("GroundTruthCheck: q and q_dot must have " + std::to_string(chain_.dof()) +
                                " finite entries");
  ++tally_.cycles;
  checkZones(t, q);
  if (human.empty() || q_dot.cwiseAbs().maxCoeff() <= kMoving) return;
  ++tally_.moving;
  // Everything in the chain's root frame, as the controller's rows are.
  std::vector<Capsule> body;
  for (const auto& h : human)
    body.push_back({base_.inverse() * h.capsule.a, base_.inverse() * h.capsule.b, h.capsule.radius});
  const auto poses = chain_.linkPoses(q);
  const auto links = chain_.capsules(q);
  for (std::size_t k = 0; k < links.size(); ++k) {
    const auto& lc = chain_.linkCapsules()[k];
    if (lc.segment == rossini_core::LinkCapsule::kRoot) continue;
    const auto best = rossini_core::minimumDistance({links[k]}, body);
    const double d = best.closest.distance;
    ++tally_.rows;
    tally_.min_distance = std::min(tally_.min_distance, d);
    const auto describe = [&](const char* what, double toward, double v_max, double v_h) {
      if (tally_.first_violations.size() >= kKeptViolations) return;
      char line[300];
      std::snprintf(line, sizeof line,
                    "t %.3f s %s: %s (speed toward the true human %.3f m/s, v_max %.3f m/s at true d "
                    "%.3f m, true v_h %.2f m/s)",
                    t, lc.link.c_str(), what, toward, v_max, d, v_h);
      tally_.first_violations.emplace_back(line);
    };
    const Vec3& n = best.closest.direction;
    const auto J = chain_.pointJacobian(q, lc.segment, poses[lc.segment].inverse() * best.closest.on_first);
    const double toward = n.dot(J.topRows<3>() * q_dot);
    const double v_h = std::max(0.0, -(base_.linear().transpose() * human[best.second].velocity).dot(n));
    if (d <= 0.0) {
      ++tally_.contacts;
      describe("contact while moving", toward, 0.0, v_h);
      continue;
    }
    const double v_max = rossini_core::maxRobotSpeed(d, v_h, ssm_);
    if (toward > v_max + kTolerance) {
      ++tally_.violations;
      describe("too fast toward the human", toward, v_max, v_h);
    }
    if (v_max > 1e-9) tally_.max_ratio = std::max(tally_.max_ratio, toward / v_max);
  }
}

}  // namespace rossini_execution
