#include "rossini_cognitive/dynamic_scheduler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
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

DynamicScheduler::DynamicScheduler(Job job, const Assignment& assignment, SchedulerVariant variant, Params params)
    : job_(std::move(job)), variant_(variant), params_(params) {
  if (!assignment.ok()) throw std::invalid_argument("the dynamic scheduler needs a feasible assignment: " + assignment.message);
  for (const auto& l : assignment.levels) {
    Level level;
    level.human.assign(l.human.begin(), l.human.end());
    level.robot.assign(l.robot.begin(), l.robot.end());
    levels_.push_back(level);
  }
}

const char* toString(SchedulerEvent::Kind kind) {
  switch (kind) {
    case SchedulerEvent::Kind::LevelStarted: return "level_started";
    case SchedulerEvent::Kind::Reassigned: return "reassigned";
    case SchedulerEvent::Kind::Retry: return "retry";
    case SchedulerEvent::Kind::Stuck: return "stuck";
  }
  return "?";
}

void DynamicScheduler::log(double now, SchedulerEvent::Kind kind, std::vector<std::string> tasks, Agent agent, std::string what) {
  events_.push_back({now, kind, std::move(tasks), agent, std::move(what)});
}

bool DynamicScheduler::exRobot(const std::string& task) const {
  return task == kHomeTask || job_.tasks[job_.taskIndex(task)].robot.capable;
}
bool DynamicScheduler::exHuman(const std::string& task) const {
  return task != kHomeTask && job_.tasks[job_.taskIndex(task)].human.capable;
}

double DynamicScheduler::nominal(const std::string& task, Agent a) const {
  if (task == kHomeTask) return a == Agent::Robot ? params_.homing_time : 0.0;
  return job_.tasks[job_.taskIndex(task)].agent(a).time;
}

int DynamicScheduler::unfinishedPredecessors(const std::string& task) const {
  if (task == kHomeTask) return 0;
  int n = 0;
  for (std::size_t p : job_.predecessors(job_.taskIndex(task))) n += isDone(job_.tasks[p].id) ? 0 : 1;
  return n;
}

int DynamicScheduler::unfinishedSuccessors(const std::string& task) const {
  if (task == kHomeTask) return 0;
  int n = 0;
  for (std::size_t s : job_.successors(job_.taskIndex(task))) n += isDone(job_.tasks[s].id) ? 0 : 1;
  return n;
}

double DynamicScheduler::humanRemaining(double now) const {
  if (!human_task_) return 0.0;
  if (human_remaining_) return std::max(0.0, *human_remaining_);
  return std::max(0.0, nominal(*human_task_, Agent::Human) - (now - human_started_));
}

double DynamicScheduler::humanSpeedRatio(double now) const {
  // updateG(t_real): real / nominal time of the human so far (finished tasks, plus the current one when it
  // is monitored), so that projections of the human's queued tasks use the human's actual pace.
  double real = 0.0, nominal_sum = 0.0;
  for (const auto& e : record_) {
    if (e.agent != Agent::Human || !e.success || e.end <= e.start || !isDone(e.task)) continue;
    real += e.end - e.start;
    nominal_sum += nominal(e.task, Agent::Human);
  }
  if (human_task_ && human_remaining_) {
    real += (now - human_started_) + std::max(0.0, *human_remaining_);
    nominal_sum += nominal(*human_task_, Agent::Human);
  }
  return nominal_sum > 0.0 ? real / nominal_sum : 1.0;
}

void DynamicScheduler::setHumanMonitoring(std::optional<double> remaining_time, std::vector<std::string> occupied_areas) {
  human_remaining_ = remaining_time;
  occupied_areas_ = std::move(occupied_areas);
}

bool DynamicScheduler::finished() const {
  if (human_task_ || robot_task_) return false;
  for (std::size_t l = level_; l < levels_.size(); ++l)
    if (!levels_[l].human.empty() || !levels_[l].robot.empty()) return false;
  return true;
}

std::vector<AssignmentLevel> DynamicScheduler::remainingSchedule() const {
  std::vector<AssignmentLevel> out(levels_.size());
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    if (l == level_) {
      if (human_task_) out[l].human.push_back(*human_task_);
      if (robot_task_) out[l].robot.push_back(*robot_task_);
    }
    out[l].human.insert(out[l].human.end(), levels_[l].human.begin(), levels_[l].human.end());
    out[l].robot.insert(out[l].robot.end(), levels_[l].robot.begin(), levels_[l].robot.end());
  }
  return out;
}

bool DynamicScheduler::removeFromPlan(const std::string& task, Agent* owner, std::size_t* level) {
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    for (Agent a : {Agent::Human, Agent::Robot}) {
      auto& q = a == Agent::Human ? levels_[l].human : levels_[l].robot;
      auto it = std::find(q.begin(), q.end(), task);
      if (it != q.end()) {
        q.erase(it);
        if (owner) *owner = a;
        if (level) *level = l;
        return true;
      }
    }
  }
  return false;
}

bool DynamicScheduler::queued(const std::string& task, Agent agent) const {
  for (std::size_t l = level_; l < levels_.size(); ++l) {
    const auto& q = agent == Agent::Human ? levels_[l].human : levels_[l].robot;
    if (std::count(q.begin(), q.end(), task)) return true;
  }
  return false;
}

void DynamicScheduler::interrupt(std::size_t record, double now, const std::string& why) {
  record_[record].end = now;
  record_[record].success = false;
  record_[record].detail = why;
}

double DynamicScheduler::projectedMakespan(const std::vector<Level>& plan, double now) const {
  // The time until both agents are done with what is left: in Alg. 6 levels are not barriers (each agent
  // takes its next task once its precedences are done), so the longer agent's remaining work, with the
  // human's queued tasks at the human's observed pace.
  double h = humanRemaining(now), r = 0.0;
  const double pace = humanSpeedRatio(now);
  for (std::size_t l = level_; l < plan.size(); ++l) {
    for (const auto& t : plan[l].human) h += nominal(t, Agent::Human) * pace;
    for (const auto& t : plan[l].robot) r += nominal(t, Agent::Robot);
  }
  return std::max(h, r);
}

std::map<std::string, double> DynamicScheduler::penaltyCosts(double now) const {
  std::map<std::string, double> gamma;
  if (variant_ != SchedulerVariant::Penalty) return gamma;
  const double before = projectedMakespan(levels_, now);
  const double inv_tmax = 1.0 / job_.maxNominalTime();
  for (std::size_t l = level_; l < levels_.size(); ++l) {
    for (Agent owner : {Agent::Robot, Agent::Human}) {
      for (const auto& t : owner == Agent::Human ? levels_[l].human : levels_[l].robot) {
        if (t == kHomeTask || !exRobot(t)) continue;
        // dG_i: the change of G (eq. 2.3) if the robot does t now: cost w_R - w_owner plus the change of the
        // projected cycle time over t_max.
        std::vector<Level> plan = levels_;
        auto& from = owner == Agent::Human ? plan[l].human : plan[l].robot;
        from.erase(std::find(from.begin(), from.end(), t));
        plan[level_].robot.push_front(t);
        const Task& task = job_.tasks[job_.taskIndex(t)];
        const double dw = owner == Agent::Human ? task.robot.cost - task.human.cost : 0.0;
        const double dG = dw + (projectedMakespan(plan, now) - before) * inv_tmax;
        const bool isHA = !task.area.empty() && std::count(occupied_areas_.begin(), occupied_areas_.end(), task.area);
        const bool isFA = !task.area.empty() && failed_areas_.count(task.area);
        gamma[t] = dG + (isHA ? 1.0 : 0.0) + (isFA ? 1.0 : 0.0) + params_.big_m * unfinishedPredecessors(t) -
                   params_.small_m * unfinishedSuccessors(t);  // eq. 4.2
      }
    }
  }
  return gamma;
}

void DynamicScheduler::reschedule(double now) {
  // Alg. 2: the robot is idle in the level while the human is still busy. Fill the human's remaining time in
  // the level (t_res of T_H plus the nominal times of its queued level tasks) with tasks of future levels
  // whose precedences are all done (split / fill / concat).
  double budget = humanRemaining(now);
  for (const auto& t : levels_[level_].human) budget += nominal(t, Agent::Human);
  std::vector<std::string> moved;
  for (std::size_t l = level_ + 1; l < levels_.size(); ++l) {
    auto& q = levels_[l].robot;
    for (auto it = q.begin(); it != q.end();) {
      const double t = nominal(*it, Agent::Robot);
      if (t <= budget && unfinishedPredecessors(*it) == 0) {
        budget -= t;
        moved.push_back(*it);
        levels_[level_].robot.push_back(*it);
        it = q.erase(it);
      } else {
        ++it;
      }
    }
  }
  if (!moved.empty()) {
    std::string list;
    for (const auto& t : moved) list += (list.empty() ? "" : ", ") + t;
    log(now, SchedulerEvent::Kind::Reassigned, moved, Agent::Robot, "reschedule: robot anticipates " + list + " into level " + std::to_string(level_ + 1));
  }
}

std::optional<std::string> DynamicScheduler::pickRobotTask(double now) {
  auto& own = levels_[level_].robot;
  if (!own.empty() && own.front() == kHomeTask) {
    own.pop_front();
    return kHomeTask;
  }
  switch (variant_) {
    case SchedulerVariant::Baseline:
      break;
    case SchedulerVariant::Rescheduling:
      if (own.empty() && human_task_) reschedule(now);
      break;
    case SchedulerVariant::Penalty: {
      const auto gamma = penaltyCosts(now);
      // assign(): the cheapest task whose precedences are done; ties go to the current plan order.
      std::vector<std::string> order;
      std::optional<std::string> scheduled;  // the robot's first queued task whose precedences are done
      for (std::size_t l = level_; l < levels_.size(); ++l)
        for (const auto& t : levels_[l].robot) {
          order.push_back(t);
          if (!scheduled && unfinishedPredecessors(t) == 0) scheduled = t;
        }
      for (std::size_t l = level_; l < levels_.size(); ++l)
        for (const auto& t : levels_[l].human) order.push_back(t);
      std::optional<std::string> best;
      double best_g = std::numeric_limits<double>::infinity();
      if (scheduled) {
        // The robot's own next task is the reference; another task must beat it by a margin so that the
        // schedule does not churn over negligible differences.
        best = scheduled;
        best_g = (gamma.count(*best) ? gamma.at(*best) : 0.0) - params_.switch_margin;
      } else if (human_task_) {
        best_g = 1e-9;  // acceptance threshold for tasks the robot was not scheduled to do now
      }  // with the human idle too, any task that can start is better than a standstill
      for (const auto& t : order) {
        auto g = gamma.find(t);
        if (g == gamma.end() || unfinishedPredecessors(t) > 0) continue;
        if (g->second < best_g - 1e-12 || (!best && g->second <= best_g)) {
          if (scheduled && t == *scheduled) continue;
          best_g = g->second;
          best = t;
        }
      }
      if (!best) return std::nullopt;
      Agent owner = Agent::Robot;
      std::size_t from = 0;
      removeFromPlan(*best, &owner, &from);
      if (owner == Agent::Human || from != level_) {
        std::ostringstream what;
        what << "penalty: robot takes " << *best << " (gamma " << best_g << ") from the "
             << (owner == Agent::Human ? "human" : "robot") << "'s level " << from + 1;
        log(now, SchedulerEvent::Kind::Reassigned, {*best}, Agent::Robot, what.str());
      }
      return best;
    }
  }
  if (own.empty()) return std::nullopt;
  const std::string t = own.front();
  own.pop_front();
  return t;
}

void DynamicScheduler::startRobot(const std::string& task, double now) {
  robot_task_ = task;
  robot_started_ = now;
  robot_record_ = record_.size();
  record_.push_back({task, Agent::Robot, level_, now, now, true, {}});
}

void DynamicScheduler::startHuman(const std::string& task, double now) {
  human_task_ = task;
  human_started_ = now;
  human_remaining_.reset();
  human_record_ = record_.size();
  record_.push_back({task, Agent::Human, level_, now, now, true, {}});
}

DynamicScheduler::Actions DynamicScheduler::step(double now) {
  Actions actions;
  if (abort_pending_) {
    actions.abort_robot = true;
    abort_pending_ = false;
  }
  if (variant_ == SchedulerVariant::Penalty) {
    // Levels are not barriers: the human takes its next task in schedule order once its precedences are
    // done (never out of order: reordering the human's tasks confuses the operator, section 2.3).
    if (!human_task_) {
      for (std::size_t l = level_; l < levels_.size(); ++l) {
        if (levels_[l].human.empty()) continue;
        const std::string t = levels_[l].human.front();
        if (unfinishedPredecessors(t) == 0) {
          levels_[l].human.pop_front();
          startHuman(t, now);
          actions.human_start = t;
        }
        break;
      }
    }
    if (!robot_task_ && stuck_reason_.empty()) {
      if (auto t = pickRobotTask(now)) {
        startRobot(*t, now);
        actions.robot_start = *t;
      }
    }
    while (level_ + 1 < levels_.size() && levels_[level_].human.empty() && levels_[level_].robot.empty()) {
      ++level_;
      log(now, SchedulerEvent::Kind::LevelStarted, {}, Agent::Robot, "level " + std::to_string(level_ + 1) + " starts");
    }
    return actions;
  }
  while (level_ < levels_.size() && stuck_reason_.empty()) {
    if (!human_task_ && !levels_[level_].human.empty()) {
      const std::string t = levels_[level_].human.front();
      levels_[level_].human.pop_front();
      startHuman(t, now);
      actions.human_start = t;
    }
    if (!robot_task_) {
      if (auto t = pickRobotTask(now)) {
        startRobot(*t, now);
        actions.robot_start = *t;
      }
    }
    const bool level_done = !human_task_ && !robot_task_ && levels_[level_].human.empty() && levels_[level_].robot.empty();
    if (!level_done) break;
    ++level_;
    if (level_ < levels_.size()) log(now, SchedulerEvent::Kind::LevelStarted, {}, Agent::Robot, "level " + std::to_string(level_ + 1) + " starts");
  }
  return actions;
}

std::string DynamicScheduler::humanFinished(double now) {
  if (!human_task_) return "the human has no task in progress";
  record_[human_record_].end = now;
  done_.insert(*human_task_);
  human_task_.reset();
  human_remaining_.reset();
  return {};
}

std::string DynamicScheduler::humanMessage(HumanMessage message, const std::string& task, double now) {
  if (message == HumanMessage::Done) return humanFinished(now);
  if (variant_ == SchedulerVariant::Baseline) return "the baseline scheduler does not swap tasks";
  bool known = task == kHomeTask;
  for (const auto& t : job_.tasks) known |= t.id == task;
  if (!known || task == kHomeTask) return "unknown task '" + task + "'";
  if (isDone(task)) return "task '" + task + "' is already done";

  if (message == HumanMessage::Reassign) {
    // Alg. 3 lines 2-9: the human takes T_reas from the robot.
    if (!exHuman(task)) return "the human cannot execute task '" + task + "'";
    std::size_t level = level_;
    if (robot_task_ && *robot_task_ == task) {
      interrupt(robot_record_, now, "aborted: reassigned to the human");
      robot_task_.reset();
      abort_pending_ = true;
      levels_[level_].robot.push_front(kHomeTask);
    } else {
      if (!queued(task, Agent::Robot)) return "task '" + task + "' is not in the robot's schedule";
      removeFromPlan(task, nullptr, &level);
    }
    levels_[std::max(level, level_)].human.push_front(task);
    log(now, SchedulerEvent::Kind::Reassigned, {task}, Agent::Human, "reassign: the human takes " + task + " from the robot");
    return {};
  }
  // Alg. 3 lines 10-13: the human delegates T_del to the robot.
  if (!exRobot(task)) return "the robot cannot execute task '" + task + "'";
  std::size_t level = level_;
  if (human_task_ && *human_task_ == task) {
    interrupt(human_record_, now, "delegated to the robot");
    human_task_.reset();
  } else {
    if (!queued(task, Agent::Human)) return "task '" + task + "' is not in the human's schedule";
    removeFromPlan(task, nullptr, &level);
  }
  levels_[std::max(level, level_)].robot.push_front(task);
  log(now, SchedulerEvent::Kind::Reassigned, {task}, Agent::Robot, "delegate: the robot takes " + task + " from the human");
  return {};
}

void DynamicScheduler::robotFinished(bool success, double now, const std::string& detail) {
  if (!robot_task_) return;
  const std::string task = *robot_task_;
  record_[robot_record_].end = now;
  record_[robot_record_].success = success;
  record_[robot_record_].detail = detail;
  robot_task_.reset();
  if (success) {
    if (task != kHomeTask) done_.insert(task);
    failed_areas_.clear();
    return;
  }
  if (task == kHomeTask) {
    log(now, SchedulerEvent::Kind::Retry, {kHomeTask}, Agent::Robot, "homing failed: retrying");
    levels_[level_].robot.push_front(kHomeTask);
    return;
  }
  const int attempts = ++attempts_[task];
  const std::string& area = job_.tasks[job_.taskIndex(task)].area;
  switch (variant_) {
    case SchedulerVariant::Baseline:
      // The planner keeps searching: the same task again.
      levels_[level_].robot.push_front(task);
      log(now, SchedulerEvent::Kind::Retry, {task}, Agent::Robot, "baseline: robot retries " + task + " (" + detail + ")");
      return;
    case SchedulerVariant::Rescheduling:
      // Alg. 3 lines 15-19: M_R = delegate(T_R) when the human can do it; a homing task first.
      if (exHuman(task)) {
        levels_[level_].human.push_front(task);
        levels_[level_].robot.push_front(kHomeTask);
        log(now, SchedulerEvent::Kind::Reassigned, {task}, Agent::Human, "delegate: robot failed " + task + " (" + detail + "), the human takes it");
        return;
      }
      break;
    case SchedulerVariant::Penalty:
      // Alg. 6 line 10: isFA for every task in the failed task's area; the task goes back to the pool.
      if (!area.empty()) failed_areas_.insert(area);
      if (attempts >= params_.max_robot_attempts && exHuman(task)) {
        levels_[level_].human.push_front(task);
        log(now, SchedulerEvent::Kind::Reassigned, {task}, Agent::Human, "penalty: robot failed " + task + " " + std::to_string(attempts) + " times, the human takes it");
        return;
      }
      levels_[level_].robot.push_back(task);
      log(now, SchedulerEvent::Kind::Retry, {task}, Agent::Robot, "penalty: robot failed " + task + " (" + detail + "), area " + area + " marked failed (isFA)");
      return;
  }
  if (attempts >= params_.max_robot_attempts) {
    stuck_reason_ = "robot-only task '" + task + "' failed " + std::to_string(attempts) + " times (" + detail + ")";
    log(now, SchedulerEvent::Kind::Stuck, {task}, Agent::Robot, stuck_reason_);
    return;
  }
  levels_[level_].robot.push_back(task);
  log(now, SchedulerEvent::Kind::Retry, {task}, Agent::Robot, "robot retries " + task + " later (" + detail + ")");
}

}  // namespace rossini_cognitive
