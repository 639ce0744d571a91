#include "rossini_cognitive/scheduler_health.h"

#include <cstdio>

namespace rossini_cognitive {
namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", s);
  return buf;
}

}  // namespace

SchedulerHealth schedulerHealth(const SchedulerStatusInputs& s) {
  SchedulerHealth h;
  const std::string job = s.job.empty() ? "job " + std::to_string(s.job_index + 1) : "job '" + s.job + "'";
  h.values = {{"scheduler", s.scheduler},
              {"job", s.job.empty() ? "(none yet)" : s.job},
              {"job of shift", std::to_string(s.job_index + (s.shift_over ? 0 : 1)) + " of " + std::to_string(s.jobs)},
              {"robot task", s.robot_task.value_or("")},
              {"human task", s.human_task.value_or("")},
              {"execution layer", !s.robot_present        ? "not needed (no robot)"
                                  : s.execution_connected ? "connected"
                                                          : "not connected"},
              {"job time [s]", seconds(s.job_time)}};
  if (s.reads_human_state)
    h.values.emplace_back("human state age [s]", s.human_state_age ? seconds(*s.human_state_age) : "none received");
  if (!s.stopped.empty()) {
    h.level = SchedulerHealth::Level::Error;
    h.message = "shift stopped: " + s.stopped;
    return h;
  }
  if (s.shift_over) {
    h.message = "shift over (" + std::to_string(s.jobs) + " job" + (s.jobs == 1 ? "" : "s") + ")";
    return h;
  }
  if (s.robot_present && !s.execution_connected) {
    h.level = SchedulerHealth::Level::Error;
    h.message = "no execution layer: its ExecuteTask action server is not connected (" + job +
                (s.robot_task ? ", robot task " + *s.robot_task + " in flight" : std::string(", waiting")) + ")";
    return h;
  }
  if (s.waiting_for_clock) {
    h.level = SchedulerHealth::Level::Warn;
    h.message = "waiting for /clock";
    return h;
  }
  const bool running = !s.job.empty();
  const bool human_ok = s.human_state_age && *s.human_state_age <= s.human_state_timeout && s.human_state_valid;
  if (running && s.reads_human_state && !human_ok) {
    h.level = SchedulerHealth::Level::Warn;
    h.message = !s.human_state_age ? "no HumanState received: t_res and the occupied areas come from the task model"
                : !s.human_state_valid
                    ? "HumanState invalid: t_res and the occupied areas come from the task model"
                    : "HumanState stale (" + seconds(*s.human_state_age) + " s > " + seconds(s.human_state_timeout) +
                          " s): t_res and the occupied areas come from the task model";
    return h;
  }
  h.message = running ? job + ": robot " + (s.robot_task ? "on task " + *s.robot_task : std::string("idle")) +
                            ", human " + (s.human_task ? "on task " + *s.human_task : std::string("idle"))
                      : "starting the shift";
  return h;
}

}  // namespace rossini_cognitive
