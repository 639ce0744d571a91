#include "rossini_rs4/cloud_set_assembler.h"

#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace rossini_rs4 {

CloudSetAssembler::CloudSetAssembler(std::vector<double> periods) : periods_(std::move(periods)) {
  if (periods_.empty()) throw std::invalid_argument("CloudSetAssembler: no camera");
  for (std::size_t i = 0; i < periods_.size(); ++i) {
    if (!(std::isfinite(periods_[i]) && periods_[i] > 0.0))
      throw std::invalid_argument("CloudSetAssembler: camera " + std::to_string(i) + ": period " +
                                  std::to_string(periods_[i]) + " s is not finite and > 0");
    if (periods_[i] > periods_[anchor_]) anchor_ = i;
  }
  held_.resize(periods_.size());
  clear();
}

void CloudSetAssembler::clear() {
  for (auto& h : held_) h.clear();
  last_used_.assign(periods_.size(), -std::numeric_limits<double>::infinity());
}

void CloudSetAssembler::forget(std::size_t camera) { held_.at(camera).clear(); }

std::optional<std::vector<CameraCloud>> CloudSetAssembler::add(std::size_t camera, CameraCloud cloud) {
  std::deque<CameraCloud>& h = held_.at(camera);
  if ((!h.empty() && cloud.stamp < h.back().stamp) || cloud.stamp < last_used_[camera]) clear();
  h.push_back(std::move(cloud));
  while (h.size() > kHeld) h.pop_front();
  return complete();
}

CloudSetAssembler::Pick CloudSetAssembler::pick(const CameraCloud& anchor,
                                                std::vector<const CameraCloud*>& picked) const {
  const double t0 = anchor.stamp;
  picked.assign(periods_.size(), nullptr);
  picked[anchor_] = &anchor;
  bool reused = false;
  for (std::size_t c = 0; c < periods_.size(); ++c) {
    if (c == anchor_) continue;
    const CameraCloud* before = nullptr;
    const CameraCloud* after = nullptr;
    for (const CameraCloud& cl : held_[c]) {
      if (cl.stamp <= t0)
        before = &cl;
      else if (after == nullptr)
        after = &cl;
    }
    // The camera's next cloud comes a period after `before`: if `before` is within half a period of t0, nothing
    // later can be nearer, and waiting would only add latency.
    if (before != nullptr && t0 - before->stamp <= 0.5 * periods_[c])
      picked[c] = before;
    else if (after != nullptr)
      picked[c] = before != nullptr && t0 - before->stamp <= after->stamp - t0 ? before : after;
    else
      return Pick::Waiting;
    reused = reused || !(picked[c]->stamp > last_used_[c]);
  }
  return reused ? Pick::Reused : Pick::Complete;
}

std::optional<std::vector<CameraCloud>> CloudSetAssembler::complete() {
  const std::deque<CameraCloud>& anchors = held_[anchor_];
  std::vector<const CameraCloud*> picked;
  // Newest open frame first: a camera that was silent completes the frame nearest its new cloud, not the oldest
  // one waiting. A frame that still waits for a camera does not hold up an older one that can be completed.
  for (auto it = anchors.rbegin(); it != anchors.rend() && it->stamp > last_used_[anchor_]; ++it) {
    const Pick p = pick(*it, picked);
    if (p == Pick::Waiting) continue;
    const double closed_before = last_used_[anchor_];
    last_used_[anchor_] = it->stamp;  // this frame and every older one are closed
    if (p == Pick::Reused) {
      // The nearest cloud of some camera went into the last frame already (the first frame had to take a
      // camera's first cloud after its anchor): this anchor has no frame of new clouds, the next one has.
      return std::nullopt;
    }
    for (auto older = std::next(it); older != anchors.rend() && older->stamp > closed_before; ++older) ++superseded_;
    std::vector<CameraCloud> frame;
    frame.reserve(picked.size());
    for (std::size_t c = 0; c < picked.size(); ++c) {
      frame.push_back(*picked[c]);
      last_used_[c] = picked[c]->stamp;
    }
    return frame;
  }
  return std::nullopt;
}

}  // namespace rossini_rs4
