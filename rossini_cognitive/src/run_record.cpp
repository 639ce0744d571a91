#include "rossini_cognitive/run_record.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace rossini_cognitive {

RunKpis computeKpis(const Assignment& nominal, const std::vector<ExecutedTask>& record) {
  RunKpis k;
  double first = std::numeric_limits<double>::infinity(), last = 0.0;
  for (const auto& e : record) {
    first = std::min(first, e.start);
    last = std::max(last, e.end);
    (e.agent == Agent::Human ? k.human_busy : k.robot_busy) += e.end - e.start;
    if (e.agent == Agent::Robot && !e.success) ++k.robot_failures;
    if (!e.success || e.task == kHomeTask) continue;
    try {
      const Agent planned = nominal.placement(e.task).first;
      if (planned == Agent::Human && e.agent == Agent::Robot) ++k.robot_did_human_tasks;
      if (planned == Agent::Robot && e.agent == Agent::Human) ++k.human_did_robot_tasks;
    } catch (const std::out_of_range&) {
    }
  }
  k.makespan = record.empty() ? 0.0 : last - first;
  k.human_idle = k.makespan - k.human_busy;
  k.robot_idle = k.makespan - k.robot_busy;
  return k;
}

std::vector<ExecutedTask> nominalTimeline(const Job& job, const Assignment& assignment) {
  std::vector<ExecutedTask> out;
  double level_start = 0.0;
  for (std::size_t l = 0; l < assignment.levels.size(); ++l) {
    const auto& level = assignment.levels[l];
    for (Agent a : {Agent::Human, Agent::Robot}) {
      double t = level_start;
      for (const auto& id : a == Agent::Human ? level.human : level.robot) {
        const double d = job.tasks[job.taskIndex(id)].agent(a).time;
        out.push_back({id, a, l, t, t + d, true, {}});
        t += d;
      }
    }
    level_start += level.cycle_time;
  }
  return out;
}

namespace {

void emitTimeline(YAML::Emitter& y, const std::vector<ExecutedTask>& tl) {
  y << YAML::BeginSeq;
  for (const auto& e : tl) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "task" << YAML::Value << e.task;
    y << YAML::Key << "agent" << YAML::Value << toString(e.agent);
    y << YAML::Key << "level" << YAML::Value << e.level + 1;
    y << YAML::Key << "start" << YAML::Value << e.start;
    y << YAML::Key << "end" << YAML::Value << e.end;
    y << YAML::Key << "success" << YAML::Value << e.success;
    if (!e.detail.empty()) y << YAML::Key << "detail" << YAML::Value << e.detail;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
}

}  // namespace

void writeRunRecord(const std::string& path, const Job& job, const Assignment& assignment, const std::string& scheduler,
                    const std::vector<ExecutedTask>& record, const std::vector<SchedulerEvent>& events,
                    const std::vector<double>& job_quality) {
  const RunKpis k = computeKpis(assignment, record);
  YAML::Emitter y;
  y.SetDoublePrecision(6);
  y << YAML::BeginMap;
  y << YAML::Key << "job" << YAML::Value << job.name;
  y << YAML::Key << "scheduler" << YAML::Value << scheduler;
  y << YAML::Key << "kpis" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "makespan" << YAML::Value << k.makespan;
  y << YAML::Key << "nominal_makespan" << YAML::Value << assignment.cycle_time;
  y << YAML::Key << "human_idle" << YAML::Value << k.human_idle;
  y << YAML::Key << "robot_idle" << YAML::Value << k.robot_idle;
  y << YAML::Key << "robot_failures" << YAML::Value << k.robot_failures;
  y << YAML::Key << "robot_did_human_tasks" << YAML::Value << k.robot_did_human_tasks;
  y << YAML::Key << "human_did_robot_tasks" << YAML::Value << k.human_did_robot_tasks;
  y << YAML::EndMap;
  y << YAML::Key << "job_quality" << YAML::Value << YAML::BeginMap;
  for (std::size_t m = 0; m < job.metrics.size() && m < job_quality.size(); ++m)
    y << YAML::Key << job.metrics[m].name << YAML::Value << job_quality[m];
  y << YAML::EndMap;
  y << YAML::Key << "assignment" << YAML::Value << YAML::BeginMap;  // the MILP (2.3) result the job started from
  y << YAML::Key << "objective" << YAML::Value << assignment.objective;
  y << YAML::Key << "cycle_time" << YAML::Value << assignment.cycle_time;
  y << YAML::Key << "levels" << YAML::Value << YAML::BeginSeq;
  for (const auto& l : assignment.levels)
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "human" << YAML::Value << YAML::Flow << l.human << YAML::Key
      << "robot" << YAML::Value << YAML::Flow << l.robot << YAML::Key << "cycle_time" << YAML::Value << l.cycle_time
      << YAML::Key << "human_busy" << YAML::Value << l.human_busy << YAML::Key << "robot_busy" << YAML::Value
      << l.robot_busy << YAML::EndMap;
  y << YAML::EndSeq;
  y << YAML::Key << "estimated_quality" << YAML::Value << YAML::BeginMap;
  for (std::size_t m = 0; m < job.metrics.size() && m < assignment.job_quality.size(); ++m)
    y << YAML::Key << job.metrics[m].name << YAML::Value << assignment.job_quality[m];
  y << YAML::EndMap << YAML::EndMap;
  y << YAML::Key << "nominal" << YAML::Value;
  emitTimeline(y, nominalTimeline(job, assignment));
  y << YAML::Key << "executed" << YAML::Value;
  emitTimeline(y, record);
  y << YAML::Key << "events" << YAML::Value << YAML::BeginSeq;
  for (const auto& e : events) {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "time" << YAML::Value << e.time << YAML::Key << "kind"
      << YAML::Value << toString(e.kind) << YAML::Key << "tasks" << YAML::Value << YAML::Flow << e.tasks << YAML::Key
      << "agent" << YAML::Value << toString(e.agent) << YAML::Key << "what" << YAML::Value << e.what << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the run record");
  out << y.c_str() << "\n";
}

}  // namespace rossini_cognitive
