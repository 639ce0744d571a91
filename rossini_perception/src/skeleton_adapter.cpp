#include "rossini_perception/skeleton_adapter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rossini_perception {

SkeletonAdapter::SkeletonAdapter(std::vector<std::string> names, const std::vector<std::string>& model_joints,
                                 double max_gap)
    : names_(std::move(names)), max_gap_(max_gap) {
  if (names_.empty()) throw std::invalid_argument("SkeletonAdapter: no joint names");
  if (!(max_gap_ > 0.0)) throw std::invalid_argument("SkeletonAdapter: max_gap must be > 0 s");
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (std::find(model_joints.begin(), model_joints.end(), names_[i]) == model_joints.end())
      throw std::invalid_argument("SkeletonAdapter: '" + names_[i] + "' is not a joint of the human model");
    if (std::find(names_.begin(), names_.begin() + static_cast<std::ptrdiff_t>(i), names_[i]) !=
        names_.begin() + static_cast<std::ptrdiff_t>(i))
      throw std::invalid_argument("SkeletonAdapter: joint '" + names_[i] + "' is named twice");
  }
}

SkeletonAdapter::Sample SkeletonAdapter::convert(double stamp, const std::vector<rossini_core::Vec3>& positions) {
  Sample s;
  if (positions.size() != names_.size()) {
    s.error = "the sample has " + std::to_string(positions.size()) + " entries, expected " +
              std::to_string(names_.size()) + " (one per joint name)";
    return s;
  }
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!positions[i].allFinite()) {
      s.error = "the position of " + names_[i] + " (entry " + std::to_string(i) + ") is not finite";
      return s;
    }
  if (!std::isfinite(stamp) || (have_last_ && stamp <= last_stamp_)) {
    s.error = "the stamp " + std::to_string(stamp) + " s does not advance past the last sample's";
    return s;
  }
  s.ok = true;
  s.names = names_;
  s.positions = positions;
  if (have_last_ && stamp - last_stamp_ <= max_gap_)
    for (std::size_t i = 0; i < positions.size(); ++i)
      s.velocities.push_back((positions[i] - last_[i]) / (stamp - last_stamp_));
  have_last_ = true;
  last_stamp_ = stamp;
  last_ = positions;
  return s;
}

}  // namespace rossini_perception
