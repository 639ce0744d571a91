/// @file run_record.h
/// The record of one executed job: the nominal schedule as a timeline, what was executed, the scheduler's
/// decisions and the KPIs. Written as YAML for tools/gantt.py and reports.
#pragma once

#include "rossini_cognitive/dynamic_scheduler.h"

#include <string>
#include <vector>

namespace rossini_cognitive {

/// KPIs of an execution record.
struct RunKpis {
  double makespan = 0.0;    ///< [s] end of the last task minus start of the first
  double human_busy = 0.0;  ///< [s]
  double robot_busy = 0.0;  ///< [s] (failed attempts included)
  double human_idle = 0.0;  ///< [s] makespan - busy
  double robot_idle = 0.0;  ///< [s]
  int robot_failures = 0;
  int robot_did_human_tasks = 0;  ///< tasks the assignment gave the human but the robot did
  int human_did_robot_tasks = 0;
};

RunKpis computeKpis(const Assignment& nominal, const std::vector<ExecutedTask>& record);

/// The nominal schedule as a timeline: within a level each agent runs its tasks back to back from the level
/// start; level l + 1 starts c_l after level l.
std::vector<ExecutedTask> nominalTimeline(const Job& job, const Assignment& assignment);

/// Writes the run as YAML: job, scheduler, kpis, job_quality (K_m,0 after the job, from updateJQ),
/// assignment (levels with S_H, S_R and c_l, objective, the quality the assignment estimated), nominal,
/// executed, events. Throws std::runtime_error naming the path if it cannot be written.
void writeRunRecord(const std::string& path, const Job& job, const Assignment& assignment, const std::string& scheduler,
                    const std::vector<ExecutedTask>& record, const std::vector<SchedulerEvent>& events,
                    const std::vector<double>& job_quality);

}  // namespace rossini_cognitive
