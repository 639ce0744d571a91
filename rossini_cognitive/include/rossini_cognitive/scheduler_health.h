/// @file scheduler_health.h
/// The health of a scheduler node (scheduler_node, andor_scheduler_node), for an integrator's diagnostics (the nodes
/// publish it with diagnostic_updater on /diagnostics): whether it can command the robot, whether it knows what the
/// operator does, and where the shift is. No roscpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rossini_cognitive {

/// What the scheduler node knows at one moment (filled by the node, judged by schedulerHealth()).
struct SchedulerStatusInputs {
  std::string scheduler;             ///< baseline | rescheduling | penalty | and_or
  std::size_t jobs = 0;              ///< jobs of the shift
  std::size_t job_index = 0;         ///< the job running or next (0-based)
  std::string job;                   ///< its name ("" before the first one)
  bool shift_over = false;           ///< every job done, or the shift stopped
  std::string stopped;               ///< why the shift stopped early ("" when it did not): assignment failed, stuck
  bool execution_connected = false;  ///< the execution layer's ExecuteTask server is connected
  bool robot_present = true;         ///< a robot takes tasks (false: an AND/OR job without it needs no execution layer)
  bool reads_human_state = true;     ///< false: the scheduler takes only the operator's DONE (the AND/OR scheduler)
  bool waiting_for_clock = false;    ///< no /clock yet (sim time)
  std::optional<std::string> robot_task;  ///< the robot's task in flight
  std::optional<std::string> human_task;  ///< the operator's current task
  std::optional<double> human_state_age;  ///< [s] age of the last HumanState (nullopt: none received)
  bool human_state_valid = false;         ///< the last HumanState said valid
  double human_state_timeout = 0.0;       ///< [s] older counts as stale (the node's ~human_state_timeout)
  double job_time = 0.0;                  ///< [s] since the job started
};

struct SchedulerHealth {
  /// diagnostic_msgs/DiagnosticStatus's levels.
  enum class Level : std::uint8_t { Ok = 0, Warn = 1, Error = 2 };
  Level level = Level::Ok;
  std::string message;
  std::vector<std::pair<std::string, std::string>> values;  ///< key, value (units in the key)
};

/// Error: the shift stopped early (the reason), or it is not over, a robot takes tasks and the execution layer's action
/// server is not connected (no robot task can be sent or followed). Warn: a job runs and the operator's HumanState (if
/// the scheduler reads it) is missing, stale or invalid (t_res and the occupied areas then fall back to the task
/// model), or no /clock yet. Ok: a job runs (its tasks named), or the shift is over.
SchedulerHealth schedulerHealth(const SchedulerStatusInputs& s);

}  // namespace rossini_cognitive
