#include "rossini_cognitive/job_simulation.h"

#include <algorithm>
#include <limits>

namespace rossini_cognitive {

SimulationResult simulateJob(const Job& job, const Assignment& assignment, SchedulerVariant variant,
                             const HumanBehaviour& human, const RobotBehaviour& robot,
                             const DynamicScheduler::Params& params, const DecisionHook& after_decision) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  DynamicScheduler scheduler(job, assignment, variant, params);
  SimulationResult result;
  double now = 0.0, human_end = kNever, robot_end = kNever;
  bool robot_will_fail = false;
  std::map<std::string, int> failures_left = robot.failures;
  std::vector<HumanBehaviour::Message> pending = human.messages;
  std::sort(pending.begin(), pending.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  std::size_t next_message = 0;

  auto humanArea = [&]() -> std::vector<std::string> {
    if (!scheduler.humanTask()) return {};
    const std::string& area = job.tasks[job.taskIndex(*scheduler.humanTask())].area;
    return area.empty() ? std::vector<std::string>{} : std::vector<std::string>{area};
  };
  auto realHuman = [&](const std::string& t) {
    auto it = human.durations.find(t);
    return it != human.durations.end() ? it->second : job.tasks[job.taskIndex(t)].human.time * human.slowdown;
  };

  for (int guard = 0; guard < 100000; ++guard) {
    scheduler.setHumanMonitoring(
        human.monitored && scheduler.humanTask() ? std::optional<double>(human_end - now) : std::nullopt, humanArea());
    const auto actions = scheduler.step(now);
    if (actions.abort_robot) robot_end = kNever;
    if (actions.human_start) human_end = now + realHuman(*actions.human_start);
    if (actions.robot_start) {
      const std::string& t = *actions.robot_start;
      const double nominal = t == kHomeTask ? params.homing_time : job.tasks[job.taskIndex(t)].robot.time;
      robot_will_fail = false;
      if (t != kHomeTask) {
        const std::string& area = job.tasks[job.taskIndex(t)].area;
        const auto occupied = humanArea();
        if (robot.fails_in_human_area && !area.empty() && std::count(occupied.begin(), occupied.end(), area))
          robot_will_fail = true;
        if (failures_left[t] > 0) {
          --failures_left[t];
          robot_will_fail = true;
        }
      }
      robot_end = now + (robot_will_fail ? robot.failure_time : nominal * robot.slowdown);
    }
    if (after_decision) after_decision(scheduler, now);
    if (scheduler.finished() || scheduler.stuck()) break;
    const double message_time = next_message < pending.size() ? std::max(pending[next_message].time, now) : kNever;
    const double t_next = std::min({human_end, robot_end, message_time});
    if (t_next == kNever) {
      result.error = "deadlock: no agent is working and no message is pending";
      break;
    }
    now = t_next;
    if (robot_end <= now) {
      robot_end = kNever;
      if (robot_will_fail) ++result.robot_failures;
      scheduler.robotFinished(!robot_will_fail, now, robot_will_fail ? "no collision-free plan" : "");
    }
    if (human_end <= now) {
      human_end = kNever;
      scheduler.humanFinished(now);
    }
    while (next_message < pending.size() && pending[next_message].time <= now) {
      const auto& m = pending[next_message++];
      const bool was_human_task = scheduler.humanTask() && *scheduler.humanTask() == m.task;
      const std::string refusal = scheduler.humanMessage(m.message, m.task, now);
      if (!refusal.empty()) result.error += (result.error.empty() ? "" : "; ") + std::string("refused: ") + refusal;
      if (refusal.empty() && m.message == DynamicScheduler::HumanMessage::Delegate && was_human_task)
        human_end = kNever;
    }
  }
  result.completed = scheduler.finished();
  if (scheduler.stuck()) result.error = scheduler.stuckReason();
  result.record = scheduler.record();
  result.events = scheduler.events();
  for (const auto& e : result.record) {
    result.makespan = std::max(result.makespan, e.end);
    (e.agent == Agent::Human ? result.human_busy : result.robot_busy) += e.end - e.start;
  }
  result.human_idle = result.makespan - result.human_busy;
  result.robot_idle = result.makespan - result.robot_busy;
  return result;
}

}  // namespace rossini_cognitive
