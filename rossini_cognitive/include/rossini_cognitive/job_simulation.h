/// @file job_simulation.h
/// A discrete-event simulation of one job executed by a human and a robot under a DynamicScheduler:
/// scripted human speed and messages, robot failures (e.g. the planner failing while the human works in the
/// task's area). Used by the tests, the `simulate_job` command and the benchmarks to compare schedulers
/// without running ROS.
#pragma once

#include "rossini_cognitive/dynamic_scheduler.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rossini_cognitive {

struct HumanBehaviour {
  double slowdown = 1.0;                    ///< real time = nominal t_H * slowdown
  std::map<std::string, double> durations;  ///< [s] real durations overriding the slowdown
  struct Message {
    double time = 0.0;  ///< [s] the message is sent at the first decision point after this time
    DynamicScheduler::HumanMessage message = DynamicScheduler::HumanMessage::Done;
    std::string task;
  };
  std::vector<Message> messages;
  /// true: monitoring reports the true remaining time (what OE-DTW estimates); false: the scheduler only
  /// knows the nominal time.
  bool monitored = true;
};

struct RobotBehaviour {
  double slowdown = 1.0;  ///< real time = nominal t_R * slowdown
  /// A robot task fails when the human works in its area when it starts (the planner finds no path).
  bool fails_in_human_area = false;
  double failure_time = 3.0;            ///< [s] the planner's search before it reports a failure
  std::map<std::string, int> failures;  ///< scripted: task -> number of failed attempts before success
};

struct SimulationResult {
  double makespan = 0.0;                      ///< [s]
  double human_busy = 0.0, robot_busy = 0.0;  ///< [s] time spent on tasks (failed attempts included)
  double human_idle = 0.0, robot_idle = 0.0;  ///< [s] makespan - busy
  int robot_failures = 0;
  bool completed = false;
  std::string error;
  std::vector<ExecutedTask> record;
  std::vector<SchedulerEvent> events;
};

/// Called after every decision of the scheduler with the simulated time [s] (tests checkpoint and restore the
/// scheduler here, as a scheduler node that restarts would).
using DecisionHook = std::function<void(DynamicScheduler& scheduler, double now)>;

SimulationResult simulateJob(const Job& job, const Assignment& assignment, SchedulerVariant variant,
                             const HumanBehaviour& human, const RobotBehaviour& robot,
                             const DynamicScheduler::Params& params = {}, const DecisionHook& after_decision = {});

}  // namespace rossini_cognitive
