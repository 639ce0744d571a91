#include "rossini_sim/task_motion.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace rossini_sim {
namespace {

using rossini_core::Vec3;

/// FNV-1a: a hash that is the same on every platform and standard library (std::hash is not).
std::uint32_t taskHash(const std::string& task) {
  std::uint32_t h = 2166136261u;
  for (const unsigned char c : task) h = (h ^ c) * 16777619u;
  return h;
}

double minimumJerk(double f) { return f * f * f * (10.0 + f * (-15.0 + 6.0 * f)); }

}  // namespace

TaskMotion::TaskMotion(const std::string& task, double amplitude, const TaskMotionVariation& v) {
  if (!(amplitude >= 0.0)) throw std::invalid_argument("task motion: amplitude must be >= 0 m");
  if (!(v.speed >= 0.0 && v.speed < 1.0) || !(v.amplitude >= 0.0 && v.amplitude < 1.0))
    throw std::invalid_argument("task motion: speed and amplitude variations must be in [0, 1)");
  if (v.pauses < 0 || !(v.pause_share >= 0.0) || v.pauses * v.pause_share > 0.5)
    throw std::invalid_argument("task motion: pauses must be >= 0 and take at most half of the work time");
  std::mt19937 shape(taskHash(task));
  std::uniform_real_distribution<double> unit(-1.0, 1.0), forward(0.2, 1.0);
  keyframes_.emplace_back(Vec3::Zero(), Vec3::Zero());
  for (int k = 1; k + 1 < kKeyframes; ++k) {
    const Vec3 left(amplitude * forward(shape), 0.5 * amplitude * unit(shape), 0.5 * amplitude * unit(shape));
    const Vec3 right(amplitude * forward(shape), 0.5 * amplitude * unit(shape), 0.5 * amplitude * unit(shape));
    keyframes_.emplace_back(left, right);
  }
  keyframes_.emplace_back(Vec3::Zero(), Vec3::Zero());

  std::mt19937 run(v.seed);
  const double scale = 1.0 + v.amplitude * unit(run);
  for (auto& [l, r] : keyframes_) {
    l *= scale;
    r *= scale;
  }
  std::vector<double> weights(kKeyframes - 1);
  for (double& w : weights) w = 1.0 + v.speed * unit(run);
  std::vector<double> pause_at(kKeyframes, 0.0);
  const int pauses = v.pauses > 0 ? std::uniform_int_distribution<int>(0, v.pauses)(run) : 0;
  for (int p = 0; p < pauses; ++p)
    pause_at[static_cast<std::size_t>(std::uniform_int_distribution<int>(1, kKeyframes - 2)(run))] += v.pause_share;
  double weight_sum = 0.0;
  for (double w : weights) weight_sum += w;
  const double stroke_share = 1.0 - pauses * v.pause_share;
  double phase = 0.0;
  phases_ = {0.0};
  positions_ = {0.0};
  for (int k = 1; k < kKeyframes; ++k) {
    phase += stroke_share * weights[static_cast<std::size_t>(k - 1)] / weight_sum;
    phases_.push_back(phase);
    positions_.push_back(k);
    if (pause_at[static_cast<std::size_t>(k)] > 0.0) {
      phase += pause_at[static_cast<std::size_t>(k)];
      phases_.push_back(phase);
      positions_.push_back(k);
    }
  }
  phases_.back() = 1.0;  // rounding: the motion ends exactly at the end of the work
}

double TaskMotion::keyframeAt(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  const auto it = std::upper_bound(phases_.begin(), phases_.end(), s);
  if (it == phases_.end()) return positions_.back();
  const std::size_t k = static_cast<std::size_t>(it - phases_.begin());
  const double span = phases_[k] - phases_[k - 1];
  const double f = span > 0.0 ? (s - phases_[k - 1]) / span : 1.0;
  return positions_[k - 1] + f * (positions_[k] - positions_[k - 1]);
}

std::pair<Vec3, Vec3> TaskMotion::offsets(double s) const {
  const double position = keyframeAt(s);
  const int k = std::min(static_cast<int>(std::floor(position)), kKeyframes - 2);
  const double b = minimumJerk(position - k);
  const auto& a = keyframes_[static_cast<std::size_t>(k)];
  const auto& c = keyframes_[static_cast<std::size_t>(k + 1)];
  return {a.first + b * (c.first - a.first), a.second + b * (c.second - a.second)};
}

double TaskMotion::pathProgress(double s) const { return keyframeAt(s) / (kKeyframes - 1); }

double TaskMotion::peakSpeed(double duration) const {
  if (!(duration > 0.0)) throw std::invalid_argument("task motion: duration must be > 0 s");
  const int n = 2000;
  double peak = 0.0;
  auto previous = offsets(0.0);
  for (int i = 1; i <= n; ++i) {
    const auto now = offsets(static_cast<double>(i) / n);
    const double d = std::max((now.first - previous.first).norm(), (now.second - previous.second).norm());
    peak = std::max(peak, d * n / duration);
    previous = now;
  }
  return peak;
}

}  // namespace rossini_sim
