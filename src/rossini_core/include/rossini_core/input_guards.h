/// @file input_guards.h
/// Guards on inputs that come from outside the safety stack: a frozen sensor and a flood of commands.
///
/// FrozenInputDetector, a frozen sensor: a driver that hangs and keeps re-stamping its last sample delivers data that
/// look fresh by their stamps but carry no new measurement. A live depth camera or tracker never repeats a
/// sample bit for bit (its noise changes every sample), so a run of identical samples with new stamps is the
/// signature (issue 21 item 2). ROS-free; RS4 keeps one detector per camera, the safety shells one per tracker.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

namespace rossini_core {

class FrozenInputDetector {
 public:
  /// `frozen_after`: samples in a row with new stamps and identical data (the first one included) that make the
  /// input frozen; 0 turns the check off. Throws std::invalid_argument for 1 or a negative value (every sample
  /// would be frozen).
  explicit FrozenInputDetector(int frozen_after = 3) : frozen_after_(frozen_after) {
    if (frozen_after != 0 && frozen_after < 2)
      throw std::invalid_argument("frozen sample count must be 0 (off) or >= 2, got " + std::to_string(frozen_after));
  }

  /// Feeds one sample with its stamp [s] and fingerprint(); a sample with the stamp of the previous one is the
  /// same sample seen again and counts nothing. A fingerprint of 0 ("nothing to judge", e.g. no finite point)
  /// restarts the count. Returns frozen().
  bool observe(double stamp, std::uint64_t fingerprint) {
    if (stamp != stamp_) {
      repeats_ = fingerprint != 0 && fingerprint == fingerprint_ ? repeats_ + 1 : 1;
      fingerprint_ = fingerprint;
      stamp_ = stamp;
    }
    return frozen();
  }
  bool frozen() const { return frozen_after_ > 0 && repeats_ >= frozen_after_; }
  /// Samples in a row with the same data, the first one included.
  int repeats() const { return repeats_; }
  int frozenAfter() const { return frozen_after_; }

  /// 64-bit FNV-1a over `bytes` bytes (8 at a time, then the rest), never 0.
  static std::uint64_t fingerprint(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::uint64_t h = 1469598103934665603ull ^ bytes;
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
      std::uint64_t w = 0;
      for (int k = 0; k < 8; ++k) w |= static_cast<std::uint64_t>(p[i + k]) << (8 * k);
      h = (h ^ w) * 1099511628211ull;
    }
    for (; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h == 0 ? 1 : h;
  }

 private:
  int frozen_after_;
  double stamp_ = -std::numeric_limits<double>::infinity();
  std::uint64_t fingerprint_ = 0;
  int repeats_ = 0;
};

/// At most `max_events` accepted in any `window` seconds (a sliding window): the scheduler's guard against a
/// flood of HMI commands (issue 21 item 6). Times must not go backwards; refused events do not count.
class RateLimiter {
 public:
  /// Throws std::invalid_argument unless max_events >= 1 and window > 0.
  RateLimiter(int max_events, double window) : max_events_(max_events), window_(window) {
    if (max_events < 1 || !(window > 0.0))
      throw std::invalid_argument("rate limit needs max_events >= 1 and window > 0 s");
  }
  /// True (and counted) when an event at `now` [s] is within the limit.
  bool allow(double now) {
    while (!accepted_.empty() && accepted_.front() <= now - window_) accepted_.pop_front();
    if (static_cast<int>(accepted_.size()) >= max_events_) return false;
    accepted_.push_back(now);
    return true;
  }
  int maxEvents() const { return max_events_; }
  double window() const { return window_; }

 private:
  int max_events_;
  double window_;
  std::deque<double> accepted_;
};

}  // namespace rossini_core
