/// @file injected_faults.h
/// The faults a simulated sensor plays on request (rossini_msgs/SimFault on topics::kSimFaults): for each kind,
/// the sim-time window in which it is active. No ROS; the nodes guard it with their own locks.
#pragma once

#include <cstdint>
#include <map>
#include <utility>

namespace rossini_sim {

class InjectedFaults {
 public:
  /// A fault of `kind` from `start` for `duration` [s]; a later one of the same kind replaces it. A
  /// non-positive or non-finite duration clears that kind.
  void inject(std::uint8_t kind, double start, double duration) {
    if (!(duration > 0.0) || !(duration < 1e9)) {
      windows_.erase(kind);
      return;
    }
    windows_[kind] = {start, start + duration};
  }
  /// True when a fault of `kind` covers `now` [s].
  bool active(std::uint8_t kind, double now) const {
    const auto it = windows_.find(kind);
    return it != windows_.end() && now >= it->second.first && now < it->second.second;
  }

 private:
  std::map<std::uint8_t, std::pair<double, double>> windows_;
};

}  // namespace rossini_sim
