#include "rossini_execution/braking_envelope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rossini_execution {

namespace {

constexpr int kMaxIntervals = 64;  ///< per phase (reaction, braking)
constexpr double kChordToPath =
    0.55;  ///< see the header: half of L per unit of chord (L <= 1.1 chord for arcs up to 1 rad)

}  // namespace

void StoppingPerformance::validate(std::size_t dof) const {
  if (static_cast<std::size_t>(deceleration.size()) != dof)
    throw std::invalid_argument("StoppingPerformance: deceleration has " + std::to_string(deceleration.size()) +
                                " entries, the chain has " + std::to_string(dof) + " joints");
  for (Eigen::Index j = 0; j < deceleration.size(); ++j)
    if (!std::isfinite(deceleration[j]) || !(deceleration[j] > 0.0))
      throw std::invalid_argument("StoppingPerformance: deceleration[" + std::to_string(j) +
                                  "] must be finite and > 0");
  if (!std::isfinite(reaction_time) || reaction_time < 0.0)
    throw std::invalid_argument("StoppingPerformance: reaction_time must be finite and >= 0 s");
}

double HumanMotionBound::reach(double speed, double t) const {
  const double v0 = std::max(0.0, speed), cap = std::max(v0, max_speed);
  if (max_acceleration == 0.0) return v0 * t;  // the measured speed holds (the thesis' eq. 3.14 model)
  const double t1 = std::min(t, (cap - v0) / max_acceleration);  // speeding up until t1
  return v0 * t1 + 0.5 * max_acceleration * t1 * t1 + cap * (t - t1);
}

void HumanMotionBound::validate() const {
  if (!std::isfinite(max_speed) || !(max_speed > 0.0))
    throw std::invalid_argument("HumanMotionBound: max_speed must be finite and > 0 m/s");
  if (!std::isfinite(max_acceleration) || !(max_acceleration >= 0.0))
    throw std::invalid_argument("HumanMotionBound: max_acceleration must be finite and >= 0 m/s^2");
}

BrakingEnvelope::BrakingEnvelope(StoppingPerformance performance, HumanMotionBound human,
                                 rossini_core::SsmParameters ssm, std::size_t dof)
    : performance_(std::move(performance)), human_(human), ssm_(ssm) {
  performance_.validate(dof);
  human_.validate();
  ssm_.validate();
}

double BrakingEnvelope::stoppingTime(const Eigen::VectorXd& velocity) const {
  double t_s = 0.0;
  for (Eigen::Index j = 0; j < velocity.size(); ++j)
    t_s = std::max(t_s, std::abs(velocity[j]) / performance_.deceleration[j]);
  return performance_.reaction_time + t_s;
}

Eigen::VectorXd BrakingEnvelope::configurationAt(const Eigen::VectorXd& q, const Eigen::VectorXd& velocity,
                                                 double t) const {
  const double t_r = performance_.reaction_time;
  Eigen::VectorXd out = q + velocity * std::min(t, t_r);
  const double tb = std::max(0.0, t - t_r);
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    const double v = std::abs(velocity[j]), a = performance_.deceleration[j];
    const double tj = std::min(tb, v / a);  // joint j rests after v / a
    out[j] += std::copysign(v * tj - 0.5 * a * tj * tj, velocity[j]);
  }
  return out;
}

double BrakingEnvelope::robotReach(const rossini_core::KinematicChain& chain, const Eigen::VectorXd& q,
                                   const std::vector<rossini_core::Capsule>& now,
                                   const Eigen::VectorXd& velocity) const {
  // With Theta the joints' total travel and rho0 the largest distance of a capsule end or a link origin from
  // the root, no point moves farther than rho0 (exp(2 Theta) - 1) (|p_dot| <= sum_j |theta_dot_j| 2 rho,
  // rho >= 1/2 also covers prismatic joints).
  double rho = 0.5, travel = 0.0;
  for (const auto& c : now) rho = std::max({rho, c.a.norm(), c.b.norm()});
  for (const auto& pose : chain.linkPoses(q)) rho = std::max(rho, pose.translation().norm());
  for (Eigen::Index j = 0; j < velocity.size(); ++j) {
    const double v = std::abs(velocity[j]);
    travel += v * performance_.reaction_time + v * v / (2.0 * performance_.deceleration[j]);
  }
  return rho * std::expm1(2.0 * travel);
}

std::vector<double> BrakingEnvelope::sampleTimes(const Eigen::VectorXd& velocity, double t_end,
                                                 double joint_step) const {
  // The reaction phase, then the braking phase, each split so that no joint moves more than joint_step between
  // two samples; then at rest until t_end.
  const double t_r = performance_.reaction_time, t_total = stoppingTime(velocity);
  const double v_max = velocity.cwiseAbs().maxCoeff();
  std::vector<double> times{0.0};
  auto split = [&](double from, double to) {
    if (to <= from) return;
    const int k = std::clamp(static_cast<int>(std::ceil(v_max * (to - from) / joint_step)), 1, kMaxIntervals);
    for (int i = 1; i <= k; ++i) times.push_back(from + (to - from) * i / k);
  };
  split(0.0, t_r);
  split(t_r, t_total);
  if (t_end > times.back()) times.push_back(t_end);
  if (times.size() == 1) times.push_back(0.0);  // at rest, no reaction time: one interval [0, 0]
  return times;
}

void BrakingEnvelope::sweep(const rossini_core::KinematicChain& chain, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& velocity, const std::vector<rossini_core::Capsule>& now,
                            const std::vector<double>& times, const std::vector<rossini_core::Capsule>& human,
                            const std::vector<rossini_core::Vec3>& human_velocities, double age,
                            EnvelopeCheck* out) const {
  std::vector<std::vector<rossini_core::Capsule>> robot;
  robot.reserve(times.size());
  robot.push_back(now);  // times[0] = 0
  for (std::size_t i = 1; i < times.size(); ++i)
    robot.push_back(chain.capsules(configurationAt(q, velocity, times[i])));
  out->samples = static_cast<int>(times.size());
  out->clearance = std::numeric_limits<double>::infinity();
  const double keep = ssm_.constantTerms();  // C + Z_d + Z_r
  std::vector<rossini_core::Capsule> grown = human;
  const auto& links = chain.linkCapsules();
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    const std::size_t next = i + 1;
    for (std::size_t h = 0; h < human.size(); ++h)
      grown[h].radius = human[h].radius + human_.reach(human_velocities[h].norm(), age + times[next]);
    for (std::size_t l = 0; l < links.size(); ++l) {
      if (links[l].segment == rossini_core::LinkCapsule::kRoot) continue;  // the base does not move
      // Every point of the capsule travels at most `path` between the two samples, and its distance to the
      // human changes no faster than it moves: over the interval the distance is at least
      // max(d_i - x, d_next - (path - x)) >= (d_i + d_next - path) / 2 (a capsule moving straight away keeps d_i,
      // one passing by loses path / 2).
      const double chord =
          std::max((robot[next][l].a - robot[i][l].a).norm(), (robot[next][l].b - robot[i][l].b).norm());
      const double path = 2.0 * kChordToPath * chord;
      for (std::size_t h = 0; h < human.size(); ++h) {
        const double d_i = rossini_core::capsuleDistance(robot[i][l], grown[h]).distance;
        const double d_next = rossini_core::capsuleDistance(robot[next][l], grown[h]).distance;
        const double margin = std::min({d_i, d_next, 0.5 * (d_i + d_next - path)}) - keep;
        if (margin < out->clearance) {
          out->clearance = margin;
          out->link = l;
          out->human = h;
          out->time = d_i <= d_next ? times[i] : times[next];
        }
      }
    }
  }
  out->stop = out->clearance < 0.0;
}

EnvelopeCheck BrakingEnvelope::check(const rossini_core::KinematicChain& chain, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& velocity, const std::vector<rossini_core::Capsule>& human,
                                     const std::vector<rossini_core::Vec3>& human_velocities, double human_age,
                                     double min_duration, double joint_step) const {
  EnvelopeCheck out;
  const auto n = static_cast<Eigen::Index>(chain.dof());
  out.stopping_time = performance_.reaction_time;
  if (human.empty()) return out;
  // Fail safe: what cannot be evaluated stops the robot.
  out.stop = true;
  out.clearance = -std::numeric_limits<double>::infinity();
  if (q.size() != n || velocity.size() != n || performance_.deceleration.size() != n ||
      human_velocities.size() != human.size())
    return out;
  if (!q.allFinite() || !velocity.allFinite() || !std::isfinite(human_age) || !std::isfinite(min_duration) ||
      !(joint_step > 0.0))
    return out;
  double human_speed = 0.0;
  for (std::size_t h = 0; h < human.size(); ++h) {
    if (!human[h].a.allFinite() || !human[h].b.allFinite() || !human_velocities[h].allFinite() ||
        !std::isfinite(human[h].radius))
      return out;
    human_speed = std::max(human_speed, human_velocities[h].norm());
  }
  const double age = std::max(0.0, human_age);
  out.stopping_time = stoppingTime(velocity);
  out.duration = std::max(out.stopping_time, min_duration);

  // A bound first: no robot point moves farther than robotReach, no human point farther than its reach over
  // age + the envelope's duration.
  const std::vector<rossini_core::Capsule> now = chain.capsules(q);
  const rossini_core::CapsuleSetDistance d0 = rossini_core::minimumDistance(now, human);
  const double bound = d0.closest.distance - robotReach(chain, q, now, velocity) -
                       human_.reach(human_speed, age + out.duration) - ssm_.constantTerms();
  if (bound > 0.0) {
    out.stop = false;
    out.clearance = bound;
    out.link = d0.first;
    out.human = d0.second;
    return out;
  }
  sweep(chain, q, velocity, now, sampleTimes(velocity, out.duration, joint_step), human, human_velocities, age, &out);
  return out;
}

}  // namespace rossini_execution
