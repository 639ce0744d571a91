#include "rossini_cognitive/dynamic_scheduler.h"
#include <deque>
#include <limits>
#include <map>

#include <algorithm>
#include <stdexcept>

namespace rossini_cognitive {

SchedulerVariant schedulerVariantFromString(const std::string& name) {
  if (name == "baseline") return SchedulerVariant::Baseline;
  if (name == "rescheduling") return SchedulerVariant::Rescheduling;
  if (name == "penalty") return SchedulerVariant::Penalty;
  throw std::invalid_argument("unknown scheduler variant '" + name + "' (known: baseline, rescheduling, penalty)");
}

const char* toString(SchedulerVariant v) {
  switch (v) {
    case SchedulerVariant::Baseline: return "baseline";
    case SchedulerVariant::Rescheduling: return "rescheduling";
    case SchedulerVariant::Penalty: return "penalty";
  }
  return "unknown";
}

ScheduleState::ScheduleState(Job job_in, const Assignment& assignment, SchedulerParams params_in)
    : job(std::move(job_in)), params(params_in) {
  if (!assignment.ok())
    throw std::invalid_argument("the dynamic scheduler needs a feasible assignment: " + assignment.message);
  for (const auto& l : assignment.levels) {
    Level lv;
    lv.human.assign(l.human.begin(), l.human.end());
    lv.robot.assign(l.robot.begin(), l.robot.end());
    levels.push_back(lv);
  }
}

const char* toString(SchedulerEvent::Kind kind) {
  switch (kind) {
    case SchedulerEvent::Kind::LevelStarted: return "level_started";
    case SchedulerEvent::Kind::Reassigned: return "reassigned";
    case SchedulerEvent::Kind::Retry: return "retry";
    case SchedulerEvent::Kind::Stuck: return "stuck";
    case SchedulerEvent::Kind::Resumed: return "resumed";
  }
  return "?";
}

void ScheduleState::log(double now, SchedulerEvent::Kind kind, std::vector<std::string> tasks, Agent agent,
                        std::string what) {
  events.push_back({now, kind, std::move(tasks), agent, std::move(what)});
}

bool ScheduleState::exRobot(const std::string& task) const {
  return task == kHomeTask || job.tasks[job.taskIndex(task)].robot.capable;
}
bool ScheduleState::exHuman(const std::string& task) const {
  return task != kHomeTask && job.tasks[job.taskIndex(task)].human.capable;
}

double ScheduleState::nominal(const std::string& task, Agent a) const {
  if (task == kHomeTask) return a == Agent::Robot ? params.homing_time : 0.0;
  return job.tasks[job.taskIndex(task)].agent(a).time;
}

int ScheduleState::unfinishedPredecessors(const std::string& task) const {
  if (task == kHomeTask) return 0;
  int n = 0;
  for (std::size_t p : job.predecessors(job.taskIndex(task))) n += isDone(job.tasks[p].id) ? 0 : 1;
  return n;
}

int ScheduleState::unfinishedSuccessors(const std::string& task) const {
  if (task == kHomeTask) return 0;
  int n = 0;
  for (std::size_t x : job.successors(job.taskIndex(task))) n += isDone(job.tasks[x].id) ? 0 : 1;
  return n;
}

double ScheduleState::humanRemaining(double now) const {
  if (!human_task) return 0.0;
  if (human_remaining) return std::max(0.0, *human_remaining);
  return std::max(0.0, nominal(*human_task, Agent::Human) - (now - human_started));
}

double ScheduleState::humanSpeedRatio(double now) const {
  // updateG(t_real): real / nominal time of the human so far (finished tasks, plus the current one when it
  // is monitored), so that projections of the human's queued tasks use the human's actual pace.
  double real = 0.0, nominal_sum = 0.0;
  for (const auto& e : record) {
    if (e.agent != Agent::Human || !e.success || e.end <= e.start || !isDone(e.task)) continue;
    real += e.end - e.start;
    nominal_sum += nominal(e.task, Agent::Human);
  }
  if (human_task && human_remaining) {
    real += (now - human_started) + std::max(0.0, *human_remaining);
    nominal_sum += nominal(*human_task, Agent::Human);
  }
  return nominal_sum > 0.0 ? real / nominal_sum : 1.0;
}

double ScheduleState::projectedMakespan(const std::vector<Level>& plan, double now) const {
  // The time until both agents are done with what is left. In Alg. 6 levels are not barriers: each agent takes
  // its queued tasks in order, each once its predecessors are done. So the projection is that list schedule:
  // the human from the end of his current task, at his observed pace, the robot from now, a task starting when
  // its agent is free and its predecessors have ended. (Without the precedences, a job whose second level
  // needs all of the first (Datalogic, Table 4.5) looked 10 s shorter with a human task moved to the robot at
  // t = 0, although no schedule can end before the MILP's c.)
  const double pace = humanSpeedRatio(now);
  std::deque<std::string> queue[2];
  for (std::size_t l = level; l < plan.size(); ++l) {
    queue[0].insert(queue[0].end(), plan[l].human.begin(), plan[l].human.end());
    queue[1].insert(queue[1].end(), plan[l].robot.begin(), plan[l].robot.end());
  }
  double free_at[2] = {humanRemaining(now), 0.0};
  std::map<std::string, double> end;  // projected end of the tasks not yet done [s from now]
  if (human_task) end[*human_task] = free_at[0];
  if (robot_task) end[*robot_task] = 0.0;
  // When a task's predecessor is neither done, running nor projected yet (it waits later in a queue), the
  // task waits for it; if both agents wait, the plan's order cannot be executed: the projection is infinite.
  const auto readyAt = [&](const std::string& t, double* at) {
    *at = 0.0;
    if (t == kHomeTask) return true;
    for (std::size_t p : job.predecessors(job.taskIndex(t))) {
      const std::string& id = job.tasks[p].id;
      if (isDone(id)) continue;
      const auto e = end.find(id);
      if (e == end.end()) return false;
      *at = std::max(*at, e->second);
    }
    return true;
  };
  while (!queue[0].empty() || !queue[1].empty()) {
    int best = -1;
    double best_start = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 2; ++a) {
      double ready = 0.0;
      if (queue[a].empty() || !readyAt(queue[a].front(), &ready)) continue;
      const double start = std::max(free_at[a], ready);
      if (start < best_start) best_start = start, best = a;
    }
    if (best < 0) return std::numeric_limits<double>::infinity();
    const std::string t = queue[best].front();
    queue[best].pop_front();
    free_at[best] = best_start + (best == 0 ? nominal(t, Agent::Human) * pace : nominal(t, Agent::Robot));
    end[t] = free_at[best];
  }
  return std::max(free_at[0], free_at[1]);
}

bool ScheduleState::removeFromPlan(const std::string& task, Agent* owner, std::size_t* at_level) {
  for (std::size_t l = 0; l < levels.size(); ++l) {
    for (Agent a : {Agent::Human, Agent::Robot}) {
      auto& q = a == Agent::Human ? levels[l].human : levels[l].robot;
      auto it = std::find(q.begin(), q.end(), task);
      if (it != q.end()) {
        q.erase(it);
        if (owner) *owner = a;
        if (at_level) *at_level = l;
        return true;
      }
    }
  }
  return false;
}

bool ScheduleState::queued(const std::string& task, Agent agent) const {
  for (std::size_t l = level; l < levels.size(); ++l) {
    const auto& q = agent == Agent::Human ? levels[l].human : levels[l].robot;
    if (std::count(q.begin(), q.end(), task)) return true;
  }
  return false;
}

DynamicScheduler::DynamicScheduler(Job job, const Assignment& assignment, std::unique_ptr<SchedulingStrategy> strategy,
                                   Params params)
    : s_(std::move(job), assignment, params), strategy_(std::move(strategy)) {
  if (!strategy_) throw std::invalid_argument("the dynamic scheduler needs a scheduling strategy");
}

void DynamicScheduler::setHumanMonitoring(std::optional<double> remaining_time,
                                          std::vector<std::string> occupied_areas) {
  s_.human_remaining = remaining_time;
  s_.occupied_areas = std::move(occupied_areas);
}

bool DynamicScheduler::finished() const {
  if (s_.human_task || s_.robot_task) return false;
  for (std::size_t l = s_.level; l < s_.levels.size(); ++l)
    if (!s_.levels[l].human.empty() || !s_.levels[l].robot.empty()) return false;
  return true;
}

SchedulerSnapshot DynamicScheduler::snapshot() const {
  SchedulerSnapshot out;
  out.levels = s_.levels;
  out.level = s_.level;
  out.human_task = s_.human_task;
  out.robot_task = s_.robot_task;
  out.human_started = s_.human_started;
  out.robot_started = s_.robot_started;
  out.human_record = s_.human_record;
  out.robot_record = s_.robot_record;
  out.failed_areas = s_.failed_areas;
  out.attempts = s_.attempts;
  out.done = s_.done;
  out.record = s_.record;
  out.events = s_.events;
  out.abort_pending = abort_pending_;
  out.stuck_reason = stuck_reason_;
  return out;
}

void DynamicScheduler::restore(const SchedulerSnapshot& snap) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("the scheduler's snapshot does not fit job '" + s_.job.name + "': " + why);
  };
  // Every task of the job is in exactly one place: planned, active or done. T_home may be anywhere, often.
  std::map<std::string, std::string> where;
  auto place = [&](const std::string& task, const std::string& at, bool home_allowed) {
    if (task == kHomeTask) {
      if (!home_allowed) fail("'" + task + "' " + at + " is not a job task");
      return;
    }
    try {
      s_.job.taskIndex(task);
    } catch (const std::out_of_range&) {
      fail("unknown task '" + task + "' " + at);
    }
    const auto [it, fresh] = where.emplace(task, at);
    if (!fresh) fail("task '" + task + "' is both " + it->second + " and " + at);
  };
  for (std::size_t l = 0; l < snap.levels.size(); ++l) {
    for (const auto& t : snap.levels[l].human)
      place(t, "planned for the human in level " + std::to_string(l + 1), false);
    for (const auto& t : snap.levels[l].robot)
      place(t, "planned for the robot in level " + std::to_string(l + 1), true);
  }
  for (const auto& t : snap.done) place(t, "done", false);
  if (snap.level > snap.levels.size())
    fail("level " + std::to_string(snap.level + 1) + " of " + std::to_string(snap.levels.size()));
  auto active = [&](const std::optional<std::string>& task, std::size_t index, Agent agent) {
    if (!task) return;
    place(*task, std::string("active for the ") + toString(agent), agent == Agent::Robot);
    if (index >= snap.record.size() || snap.record[index].task != *task || snap.record[index].agent != agent)
      fail(std::string("the ") + toString(agent) + "'s active task '" + *task + "' has no open record entry");
  };
  active(snap.human_task, snap.human_record, Agent::Human);
  active(snap.robot_task, snap.robot_record, Agent::Robot);
  for (const auto& t : s_.job.tasks)
    if (!where.count(t.id)) fail("task '" + t.id + "' is neither planned, active nor done");
  for (const auto& e : snap.record)
    if (e.task != kHomeTask &&
        std::none_of(s_.job.tasks.begin(), s_.job.tasks.end(), [&](const Task& t) { return t.id == e.task; }))
      fail("the record names unknown task '" + e.task + "'");
  s_.levels = snap.levels;
  s_.level = snap.level;
  s_.human_task = snap.human_task;
  s_.robot_task = snap.robot_task;
  s_.human_started = snap.human_started;
  s_.robot_started = snap.robot_started;
  s_.human_record = snap.human_record;
  s_.robot_record = snap.robot_record;
  s_.human_remaining.reset();
  s_.occupied_areas.clear();
  s_.failed_areas = snap.failed_areas;
  s_.attempts = snap.attempts;
  s_.done = snap.done;
  s_.record = snap.record;
  s_.events = snap.events;
  abort_pending_ = snap.abort_pending;
  stuck_reason_ = snap.stuck_reason;
}

void DynamicScheduler::noteResumed(double now, const std::string& what) {
  std::vector<std::string> active;
  if (s_.human_task) active.push_back(*s_.human_task);
  if (s_.robot_task) active.push_back(*s_.robot_task);
  s_.log(now, SchedulerEvent::Kind::Resumed, std::move(active), Agent::Robot, what);
}

std::vector<AssignmentLevel> DynamicScheduler::remainingSchedule() const {
  std::vector<AssignmentLevel> out(s_.levels.size());
  for (std::size_t l = 0; l < s_.levels.size(); ++l) {
    if (l == s_.level) {
      if (s_.human_task) out[l].human.push_back(*s_.human_task);
      if (s_.robot_task) out[l].robot.push_back(*s_.robot_task);
    }
    out[l].human.insert(out[l].human.end(), s_.levels[l].human.begin(), s_.levels[l].human.end());
    out[l].robot.insert(out[l].robot.end(), s_.levels[l].robot.begin(), s_.levels[l].robot.end());
  }
  return out;
}

void DynamicScheduler::interrupt(std::size_t record, double now, const std::string& why) {
  s_.record[record].end = now;
  s_.record[record].success = false;
  s_.record[record].detail = why;
}

std::optional<std::string> DynamicScheduler::nextRobotTask(double now) {
  auto& own = s_.levels[s_.level].robot;
  if (!own.empty() && own.front() == kHomeTask) {  // T_home of Alg. 3 comes first in every variant
    own.pop_front();
    return kHomeTask;
  }
  return strategy_->pickRobotTask(s_, now);
}

void DynamicScheduler::startRobot(const std::string& task, double now) {
  s_.robot_task = task;
  s_.robot_started = now;
  s_.robot_record = s_.record.size();
  s_.record.push_back({task, Agent::Robot, s_.level, now, now, true, {}});
}

void DynamicScheduler::startHuman(const std::string& task, double now) {
  s_.human_task = task;
  s_.human_started = now;
  s_.human_remaining.reset();
  s_.human_record = s_.record.size();
  s_.record.push_back({task, Agent::Human, s_.level, now, now, true, {}});
}

void DynamicScheduler::startRobotIfIdle(double now, Actions& actions) {
  if (s_.robot_task || !stuck_reason_.empty()) return;
  if (auto t = nextRobotTask(now)) {
    startRobot(*t, now);
    actions.robot_start = *t;
  }
}

void DynamicScheduler::stepByPrecedences(double now, Actions& actions) {
  // The human takes its next task in schedule order once its precedences are done (never out of order:
  // reordering the human's tasks confuses the operator, section 2.3).
  if (!s_.human_task) {
    for (std::size_t l = s_.level; l < s_.levels.size(); ++l) {
      if (s_.levels[l].human.empty()) continue;
      const std::string t = s_.levels[l].human.front();
      if (s_.unfinishedPredecessors(t) == 0) {
        s_.levels[l].human.pop_front();
        startHuman(t, now);
        actions.human_start = t;
      }
      break;
    }
  }
  startRobotIfIdle(now, actions);
  while (s_.level + 1 < s_.levels.size() && s_.levels[s_.level].human.empty() && s_.levels[s_.level].robot.empty()) {
    ++s_.level;
    s_.log(now, SchedulerEvent::Kind::LevelStarted, {}, Agent::Robot,
           "level " + std::to_string(s_.level + 1) + " starts");
  }
}

void DynamicScheduler::stepByLevels(double now, Actions& actions) {
  while (s_.level < s_.levels.size() && stuck_reason_.empty()) {
    auto& lv = s_.levels[s_.level];
    if (!s_.human_task && !lv.human.empty()) {
      const std::string t = lv.human.front();
      lv.human.pop_front();
      startHuman(t, now);
      actions.human_start = t;
    }
    startRobotIfIdle(now, actions);
    const bool level_done =
        !s_.human_task && !s_.robot_task && s_.levels[s_.level].human.empty() && s_.levels[s_.level].robot.empty();
    if (!level_done) break;
    ++s_.level;
    if (s_.level < s_.levels.size())
      s_.log(now, SchedulerEvent::Kind::LevelStarted, {}, Agent::Robot,
             "level " + std::to_string(s_.level + 1) + " starts");
  }
}

DynamicScheduler::Actions DynamicScheduler::step(double now) {
  Actions actions;
  if (abort_pending_) {
    actions.abort_robot = true;
    abort_pending_ = false;
  }
  if (strategy_->levelsAreBarriers())
    stepByLevels(now, actions);
  else
    stepByPrecedences(now, actions);
  return actions;
}

std::string DynamicScheduler::humanFinished(double now) {
  if (!s_.human_task) return "the human has no task in progress";
  s_.record[s_.human_record].end = now;
  s_.done.insert(*s_.human_task);
  s_.human_task.reset();
  s_.human_remaining.reset();
  return {};
}

std::string DynamicScheduler::humanMessage(HumanMessage message, const std::string& task, double now) {
  if (message == HumanMessage::Done) return humanFinished(now);
  if (!strategy_->acceptsSwaps()) return std::string("the ") + toString(variant()) + " scheduler does not swap tasks";
  bool known = false;
  for (const auto& t : s_.job.tasks) known |= t.id == task;
  if (!known) return "unknown task '" + task + "'";
  if (s_.isDone(task)) return "task '" + task + "' is already done";
  return message == HumanMessage::Reassign ? reassignToHuman(task, now) : delegateToRobot(task, now);
}

std::string DynamicScheduler::reassignToHuman(const std::string& task, double now) {
  // Alg. 3 lines 2-9: the human takes T_reas from the robot.
  if (!s_.exHuman(task)) return "the human cannot execute task '" + task + "'";
  std::size_t level = s_.level;
  if (s_.robot_task && *s_.robot_task == task) {
    interrupt(s_.robot_record, now, "aborted: reassigned to the human");
    s_.robot_task.reset();
    abort_pending_ = true;
    s_.levels[s_.level].robot.push_front(kHomeTask);
  } else {
    if (!s_.queued(task, Agent::Robot)) return "task '" + task + "' is not in the robot's schedule";
    s_.removeFromPlan(task, nullptr, &level);
  }
  s_.levels[std::max(level, s_.level)].human.push_front(task);
  s_.log(now, SchedulerEvent::Kind::Reassigned, {task}, Agent::Human,
         "reassign: the human takes " + task + " from the robot");
  return {};
}

std::string DynamicScheduler::delegateToRobot(const std::string& task, double now) {
  // Alg. 3 lines 10-13: the human delegates T_del to the robot.
  if (!s_.exRobot(task)) return "the robot cannot execute task '" + task + "'";
  std::size_t level = s_.level;
  if (s_.human_task && *s_.human_task == task) {
    interrupt(s_.human_record, now, "delegated to the robot");
    s_.human_task.reset();
  } else {
    if (!s_.queued(task, Agent::Human)) return "task '" + task + "' is not in the human's schedule";
    s_.removeFromPlan(task, nullptr, &level);
  }
  s_.levels[std::max(level, s_.level)].robot.push_front(task);
  s_.log(now, SchedulerEvent::Kind::Reassigned, {task}, Agent::Robot,
         "delegate: the robot takes " + task + " from the human");
  return {};
}

void DynamicScheduler::robotFinished(bool success, double now, const std::string& detail) {
  if (!s_.robot_task) return;
  const std::string task = *s_.robot_task;
  auto& entry = s_.record[s_.robot_record];
  entry.end = now;
  entry.success = success;
  entry.detail = detail;
  s_.robot_task.reset();
  if (success) {
    if (task == kHomeTask) s_.attempts[kHomeTask] = 0;
    if (task != kHomeTask) s_.done.insert(task);
    s_.failed_areas.clear();
    return;
  }
  if (task == kHomeTask) {
    // T_home is not a job task: after max_robot_attempts failures in a row it is dropped, or an operator who
    // stays next to the robot (waiting for the level to end) and a robot that cannot home hold each other.
    if (++s_.attempts[kHomeTask] >= s_.params.max_robot_attempts) {
      s_.attempts[kHomeTask] = 0;
      s_.log(now, SchedulerEvent::Kind::Retry, {kHomeTask}, Agent::Robot,
             "homing failed " + std::to_string(s_.params.max_robot_attempts) + " times: dropped, the robot goes on");
      return;
    }
    s_.log(now, SchedulerEvent::Kind::Retry, {kHomeTask}, Agent::Robot, "homing failed: retrying");
    s_.levels[s_.level].robot.push_front(kHomeTask);
    return;
  }
  const int attempts = ++s_.attempts[task];
  if (strategy_->robotFailed(s_, task, attempts, detail, now)) return;
  if (attempts >= s_.params.max_robot_attempts) {
    stuck_reason_ = "robot-only task '" + task + "' failed " + std::to_string(attempts) + " times (" + detail + ")";
    s_.log(now, SchedulerEvent::Kind::Stuck, {task}, Agent::Robot, stuck_reason_);
    return;
  }
  s_.levels[s_.level].robot.push_back(task);
  s_.log(now, SchedulerEvent::Kind::Retry, {task}, Agent::Robot, "robot retries " + task + " later (" + detail + ")");
}

}  // namespace rossini_cognitive
