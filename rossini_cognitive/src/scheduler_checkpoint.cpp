#include "rossini_cognitive/scheduler_checkpoint.h"

#include "rossini_core/yaml_field.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rossini_cognitive {
namespace {

using rossini_core::Field;

template <typename Range>
void emitStrings(YAML::Emitter& y, const Range& items) {
  y << YAML::Flow << YAML::BeginSeq;
  for (const auto& t : items) y << t;
  y << YAML::EndSeq;
}

void emitAssignment(YAML::Emitter& y, const Assignment& a) {
  y << YAML::BeginMap;
  y << YAML::Key << "status" << YAML::Value << toString(a.status);
  y << YAML::Key << "message" << YAML::Value << a.message;
  y << YAML::Key << "objective" << YAML::Value << a.objective;
  y << YAML::Key << "cycle_time" << YAML::Value << a.cycle_time;
  y << YAML::Key << "solve_ms" << YAML::Value << a.solve_ms;
  y << YAML::Key << "level_count" << YAML::Value << a.level_count;
  y << YAML::Key << "levels_searched" << YAML::Value << a.levels_searched;
  y << YAML::Key << "job_quality" << YAML::Value << YAML::Flow << a.job_quality;
  y << YAML::Key << "levels" << YAML::Value << YAML::BeginSeq;
  for (const auto& l : a.levels) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "human" << YAML::Value;
    emitStrings(y, l.human);
    y << YAML::Key << "robot" << YAML::Value;
    emitStrings(y, l.robot);
    y << YAML::Key << "cycle_time" << YAML::Value << l.cycle_time;
    y << YAML::Key << "human_busy" << YAML::Value << l.human_busy;
    y << YAML::Key << "robot_busy" << YAML::Value << l.robot_busy;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
}

void emitSchedule(YAML::Emitter& y, const SchedulerSnapshot& s) {
  y << YAML::BeginMap;
  y << YAML::Key << "level" << YAML::Value << s.level;
  y << YAML::Key << "levels" << YAML::Value << YAML::BeginSeq;
  for (const auto& l : s.levels) {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "human" << YAML::Value;
    emitStrings(y, l.human);
    y << YAML::Key << "robot" << YAML::Value;
    emitStrings(y, l.robot);
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  auto active = [&](const char* name, const std::optional<std::string>& task, double started, std::size_t index) {
    if (!task) return;
    y << YAML::Key << (std::string(name) + "_task") << YAML::Value << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "task" << YAML::Value << *task << YAML::Key << "started" << YAML::Value << started;
    y << YAML::Key << "record" << YAML::Value << index << YAML::EndMap;
  };
  active("human", s.human_task, s.human_started, s.human_record);
  active("robot", s.robot_task, s.robot_started, s.robot_record);
  y << YAML::Key << "done" << YAML::Value;
  emitStrings(y, s.done);
  y << YAML::Key << "failed_areas" << YAML::Value;
  emitStrings(y, s.failed_areas);
  y << YAML::Key << "attempts" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& [task, n] : s.attempts) y << YAML::Key << task << YAML::Value << n;
  y << YAML::EndMap;
  y << YAML::Key << "abort_pending" << YAML::Value << s.abort_pending;
  y << YAML::Key << "stuck_reason" << YAML::Value << s.stuck_reason;
  y << YAML::Key << "record" << YAML::Value << YAML::BeginSeq;
  for (const auto& e : s.record) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "task" << YAML::Value << e.task << YAML::Key << "agent" << YAML::Value << toString(e.agent);
    y << YAML::Key << "level" << YAML::Value << e.level << YAML::Key << "start" << YAML::Value << e.start;
    y << YAML::Key << "end" << YAML::Value << e.end << YAML::Key << "success" << YAML::Value << e.success;
    y << YAML::Key << "detail" << YAML::Value << e.detail << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "events" << YAML::Value << YAML::BeginSeq;
  for (const auto& e : s.events) {
    y << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "time" << YAML::Value << e.time << YAML::Key << "kind" << YAML::Value << toString(e.kind);
    y << YAML::Key << "tasks" << YAML::Value;
    emitStrings(y, e.tasks);
    y << YAML::Key << "agent" << YAML::Value << toString(e.agent) << YAML::Key << "what" << YAML::Value << e.what;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
}

Agent readAgent(const Field& f) {
  const std::string s = f.str();
  if (s == toString(Agent::Human)) return Agent::Human;
  if (s == toString(Agent::Robot)) return Agent::Robot;
  f.fail("must be " + std::string(toString(Agent::Human)) + " or " + toString(Agent::Robot) + ", got '" + s + "'");
}

std::size_t readIndex(const Field& f) {
  const int v = f.integer();
  if (v < 0) f.fail("must be >= 0");
  return static_cast<std::size_t>(v);
}

Assignment::Status readStatus(const Field& f) {
  const std::string s = f.str();
  for (auto st : {Assignment::Status::Optimal, Assignment::Status::Feasible, Assignment::Status::Infeasible,
                  Assignment::Status::Error})
    if (s == toString(st)) return st;
  f.fail("unknown assignment status '" + s + "'");
}

SchedulerEvent::Kind readEventKind(const Field& f) {
  const std::string s = f.str();
  for (auto k : {SchedulerEvent::Kind::LevelStarted, SchedulerEvent::Kind::Reassigned, SchedulerEvent::Kind::Retry,
                 SchedulerEvent::Kind::Stuck, SchedulerEvent::Kind::Resumed})
    if (s == toString(k)) return k;
  f.fail("unknown event kind '" + s + "'");
}

std::deque<std::string> readTasks(const Field& f) {
  std::deque<std::string> out;
  for (const Field& t : f.list()) out.push_back(t.id());
  return out;
}

Assignment readAssignment(const Field& f) {
  f.allowKeys({"status", "message", "objective", "cycle_time", "solve_ms", "level_count", "levels_searched",
               "job_quality", "levels"});
  Assignment a;
  a.status = readStatus(f["status"]);
  a.message = f["message"].isNull() ? "" : f["message"].str();
  a.objective = f["objective"].number();
  a.cycle_time = f["cycle_time"].nonNegative();
  a.solve_ms = f["solve_ms"].nonNegative();
  a.level_count = readIndex(f["level_count"]);
  a.levels_searched = readIndex(f["levels_searched"]);
  for (const Field& q : f["job_quality"].list()) a.job_quality.push_back(q.number());
  for (const Field& l : f["levels"].list()) {
    l.allowKeys({"human", "robot", "cycle_time", "human_busy", "robot_busy"});
    AssignmentLevel level;
    for (const auto& t : readTasks(l["human"])) level.human.push_back(t);
    for (const auto& t : readTasks(l["robot"])) level.robot.push_back(t);
    level.cycle_time = l["cycle_time"].nonNegative();
    level.human_busy = l["human_busy"].nonNegative();
    level.robot_busy = l["robot_busy"].nonNegative();
    a.levels.push_back(level);
  }
  return a;
}

std::string optionalText(const Field& f, const std::string& key) {
  const auto v = f.optional(key);
  return v && !v->isNull() ? v->str() : std::string();
}

SchedulerSnapshot readSchedule(const Field& f) {
  f.allowKeys({"level", "levels", "human_task", "robot_task", "done", "failed_areas", "attempts", "abort_pending",
               "stuck_reason", "record", "events"});
  SchedulerSnapshot s;
  s.level = readIndex(f["level"]);
  for (const Field& l : f["levels"].list()) {
    l.allowKeys({"human", "robot"});
    s.levels.push_back({readTasks(l["human"]), readTasks(l["robot"])});
  }
  auto active = [&](const char* key, std::optional<std::string>& task, double& started, std::size_t& index) {
    const auto a = f.optional(key);
    if (!a) return;
    a->allowKeys({"task", "started", "record"});
    task = (*a)["task"].id();
    started = (*a)["started"].number();
    index = readIndex((*a)["record"]);
  };
  active("human_task", s.human_task, s.human_started, s.human_record);
  active("robot_task", s.robot_task, s.robot_started, s.robot_record);
  for (const Field& t : f["done"].list()) s.done.insert(t.id());
  for (const Field& a : f["failed_areas"].list()) s.failed_areas.insert(a.id());
  for (const auto& [task, n] : f["attempts"].entries()) s.attempts[task] = n.integer();
  s.abort_pending = f["abort_pending"].boolean();
  s.stuck_reason = optionalText(f, "stuck_reason");
  for (const Field& e : f["record"].list()) {
    e.allowKeys({"task", "agent", "level", "start", "end", "success", "detail"});
    ExecutedTask x;
    x.task = e["task"].id();
    x.agent = readAgent(e["agent"]);
    x.level = readIndex(e["level"]);
    x.start = e["start"].number();
    x.end = e["end"].number();
    x.success = e["success"].boolean();
    x.detail = optionalText(e, "detail");
    s.record.push_back(x);
  }
  for (const Field& e : f["events"].list()) {
    e.allowKeys({"time", "kind", "tasks", "agent", "what"});
    SchedulerEvent x;
    x.time = e["time"].number();
    x.kind = readEventKind(e["kind"]);
    for (const Field& t : e["tasks"].list()) x.tasks.push_back(t.id());
    x.agent = readAgent(e["agent"]);
    x.what = optionalText(e, "what");
    s.events.push_back(x);
  }
  return s;
}

}  // namespace

std::string toYaml(const SchedulerCheckpoint& c) {
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap;
  y << YAML::Key << "run_id" << YAML::Value << c.run_id;
  y << YAML::Key << "scheduler" << YAML::Value << c.scheduler;
  y << YAML::Key << "jobs" << YAML::Value;
  emitStrings(y, c.jobs);
  y << YAML::Key << "job_index" << YAML::Value << c.job_index;
  y << YAML::Key << "shift_over" << YAML::Value << c.shift_over;
  y << YAML::Key << "shift" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : c.shift)
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "K0" << YAML::Value << m.K0 << YAML::Key << "t_e" << YAML::Value
      << m.t_e << YAML::Key << "t_m" << YAML::Value << m.t_m << YAML::EndMap;
  y << YAML::EndSeq;
  y << YAML::Key << "job_start" << YAML::Value << c.job_start;
  y << YAML::Key << "robot_request" << YAML::Value << c.robot_request;
  y << YAML::Key << "requests_sent" << YAML::Value << c.requests_sent;
  if (c.assignment) {
    y << YAML::Key << "assignment" << YAML::Value;
    emitAssignment(y, *c.assignment);
  }
  if (c.schedule) {
    y << YAML::Key << "schedule" << YAML::Value;
    emitSchedule(y, *c.schedule);
  }
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

SchedulerCheckpoint checkpointFromYaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw rossini_core::DescriptionError(file, "", std::string("YAML syntax error: ") + e.what());
  }
  if (!root || !root.IsMap()) throw rossini_core::DescriptionError(file, "", "the document must be a mapping");
  const Field f(root, file, "");
  f.allowKeys({"run_id", "scheduler", "jobs", "job_index", "shift_over", "shift", "job_start", "robot_request",
               "requests_sent", "assignment", "schedule"});
  SchedulerCheckpoint c;
  c.run_id = f["run_id"].str();
  c.scheduler = f["scheduler"].str();
  c.jobs = f["jobs"].strings();
  c.job_index = readIndex(f["job_index"]);
  if (c.job_index > c.jobs.size()) f["job_index"].fail("beyond the shift's " + std::to_string(c.jobs.size()) + " jobs");
  c.shift_over = f["shift_over"].boolean();
  for (const Field& m : f["shift"].list()) {
    m.allowKeys({"K0", "t_e", "t_m"});
    c.shift.push_back({m["K0"].number(), m["t_e"].nonNegative(), m["t_m"].nonNegative()});
  }
  c.job_start = f["job_start"].nonNegative();
  c.robot_request = optionalText(f, "robot_request");
  const int sent = f["requests_sent"].integer();
  if (sent < 0) f["requests_sent"].fail("must be >= 0");
  c.requests_sent = static_cast<std::uint64_t>(sent);
  if (const auto a = f.optional("assignment")) c.assignment = readAssignment(*a);
  if (const auto s = f.optional("schedule")) c.schedule = readSchedule(*s);
  if (c.schedule.has_value() != c.assignment.has_value())
    f.fail("a job's schedule and its assignment come together (one of them is missing)");
  if (c.schedule && c.schedule->robot_task && c.robot_request.empty())
    f.fail("the robot task '" + *c.schedule->robot_task + "' is active but robot_request is empty");
  return c;
}

std::optional<SchedulerCheckpoint> readCheckpoint(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    if (!std::filesystem::exists(path)) return std::nullopt;
    throw rossini_core::DescriptionError(path, "", "cannot be read");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return checkpointFromYaml(text.str(), path);
}

}  // namespace rossini_cognitive
