/// @file scheduler_checkpoint.h
/// The scheduler node's persistent state (issue 21 item 3): where the work shift is, the job quality carried
/// between its jobs (updateJQ), the current job's assignment and the DynamicScheduler's snapshot, and the
/// robot task in flight with the request id the execution layer knows it by. Written atomically (a
/// temporary file, fsync, rename) on every change, so that a scheduler killed at any moment and respawned
/// resumes the job rather than starting it again. No ROS.
#pragma once

#include "rossini_cognitive/dynamic_scheduler.h"
#include "rossini_core/atomic_file.h"

#include <optional>
#include <string>
#include <vector>

namespace rossini_cognitive {

struct SchedulerCheckpoint {
  /// The launch the state belongs to (the master's /run_id): a new launch never resumes an old run's shift.
  std::string run_id;
  std::string scheduler;                      ///< variant name (schedulerVariantFromString)
  std::vector<std::string> jobs;              ///< the shift's job names, in order (checked against the job files)
  std::size_t job_index = 0;                  ///< the job running or next; == jobs.size() when the shift is over
  bool shift_over = false;                    ///< the shift ended (completed or aborted): a respawned scheduler idles
  std::vector<MetricState> shift;             ///< job quality accumulators after the finished jobs (one per metric)
  double job_start = 0.0;                     ///< [s] clock time (sim time) at which the current job started: its t = 0
  std::optional<Assignment> assignment;       ///< of the current job (empty between jobs)
  std::optional<SchedulerSnapshot> schedule;  ///< of the current job (empty between jobs)
  /// The request id of the robot task in flight (ExecuteTask goal.request_id; empty when none).
  std::string robot_request;
  std::uint64_t requests_sent = 0;  ///< request ids are "<run_id>/<n>", n counted over restarts
};

/// YAML text of a checkpoint (doubles with 17 significant digits: a round trip is exact).
std::string toYaml(const SchedulerCheckpoint& checkpoint);
/// Parses a checkpoint. Throws rossini_core::DescriptionError naming `file`, the key and the reason.
SchedulerCheckpoint checkpointFromYaml(const std::string& text, const std::string& file);

using rossini_core::writeFileAtomically;  ///< the checkpoint's writer (rossini_core/atomic_file.h)
/// The checkpoint in `path`, or nullopt when there is no such file. Throws as checkpointFromYaml.
std::optional<SchedulerCheckpoint> readCheckpoint(const std::string& path);

}  // namespace rossini_cognitive
