/// @file execution_health.h
/// The execution layer's health, for an integrator's diagnostics (the nodelet publishes it with diagnostic_updater on
/// /diagnostics): what the last control cycle did and why, how many cycles each cause held the robot since the
/// start, and whether the joint states still come. No roscpp.
#pragma once

#include "rossini_execution/execution_controller.h"

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rossini_execution {

class ExecutionHealth {
 public:
  /// diagnostic_msgs/DiagnosticStatus's levels.
  enum class Level : std::uint8_t { Ok = 0, Warn = 1, Error = 2 };
  struct Status {
    Level level = Level::Ok;
    std::string message;
    std::vector<std::pair<std::string, std::string>> values;  ///< key, value (units in the key)
  };

  /// `input_timeout` [s] (wall time): no control cycle for longer than this is an error (no joint states).
  explicit ExecutionHealth(double input_timeout) : input_timeout_(input_timeout) {}

  /// Records one control cycle that ended at wall time `wall` [s].
  void recordCycle(const ControlOutput& out, double wall);

  /// The status at wall time `wall` [s]; `goal` names the running goal ("" when none). Error: no cycle yet or none
  /// for longer than input_timeout, or the last cycle held the robot for a missing, stale or invalid input (joint
  /// state, RS4 separation, human shells). Warn: held by an RS4 stop, by a hold request, by a failed replan, or in a
  /// protective stop. Ok: idle, or running with alpha > 0 (the binding constraint of (3.16) named).
  Status status(double wall, const std::string& goal) const;

 private:
  static constexpr std::size_t kCauses = 8;  ///< the values of HoldCause
  /// What the status needs of the last cycle (not the whole ControlOutput: recordCycle runs every control cycle).
  struct LastCycle {
    HoldCause hold_cause = HoldCause::None;
    std::string hold_reason;
    bool protective_stop = false;
    std::string protective_detail;
    double alpha = 0.0;
    std::string binding;
  };
  double input_timeout_;
  bool have_cycle_ = false;
  double last_wall_ = 0.0;
  LastCycle last_;
  std::uint64_t cycles_ = 0, protective_stop_cycles_ = 0;
  std::array<std::uint64_t, kCauses> held_cycles_{};  ///< by HoldCause (None and Idle counted too)
};

/// A HoldCause's name in the diagnostics ("joint state", "RS4 separation", ...).
const char* holdCauseName(HoldCause cause);

}  // namespace rossini_execution
