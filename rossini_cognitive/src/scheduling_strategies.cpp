// The three dynamic schedulers as SchedulingStrategy implementations: Baseline (sections 2.7, 4.3.1),
// Rescheduling (Alg. 2-3) and Penalty (Alg. 6, eq. 4.2).
#include "rossini_cognitive/dynamic_scheduler.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace rossini_cognitive {
namespace {

using Kind = SchedulerEvent::Kind;

/// Pops the robot's next task of the current level.
std::optional<std::string> popOwnTask(ScheduleState& s) {
  auto& own = s.levels[s.level].robot;
  if (own.empty()) return std::nullopt;
  std::string t = own.front();
  own.pop_front();
  return t;
}

/// No rescheduling: each agent runs its own tasks level by level; a failed robot task is tried again.
class BaselineStrategy : public SchedulingStrategy {
 public:
  SchedulerVariant variant() const override { return SchedulerVariant::Baseline; }
  bool acceptsSwaps() const override { return false; }
  std::optional<std::string> pickRobotTask(ScheduleState& s, double) const override { return popOwnTask(s); }
  bool robotFailed(ScheduleState& s, const std::string& task, int, const std::string& detail,
                   double now) const override {
    // The planner keeps searching: the same task again.
    s.levels[s.level].robot.push_front(task);
    s.log(now, Kind::Retry, {task}, Agent::Robot, "baseline: robot retries " + task + " (" + detail + ")");
    return true;
  }
};

/// Chapter 2: an idle robot anticipates future tasks into the human's remaining time (Alg. 2); a failed
/// robot task is delegated to the human after a homing task (Alg. 3).
class ReschedulingStrategy : public SchedulingStrategy {
 public:
  SchedulerVariant variant() const override { return SchedulerVariant::Rescheduling; }

  std::optional<std::string> pickRobotTask(ScheduleState& s, double now) const override {
    if (s.levels[s.level].robot.empty() && s.human_task) reschedule(s, now);
    return popOwnTask(s);
  }

  bool robotFailed(ScheduleState& s, const std::string& task, int, const std::string& detail,
                   double now) const override {
    // Alg. 3 lines 15-19: M_R = delegate(T_R) when the human can do it; a homing task first.
    if (!s.exHuman(task)) return false;
    s.levels[s.level].human.push_front(task);
    s.levels[s.level].robot.push_front(kHomeTask);
    s.log(now, Kind::Reassigned, {task}, Agent::Human,
          "delegate: robot failed " + task + " (" + detail + "), the human takes it");
    return true;
  }

 private:
  static void reschedule(ScheduleState& s, double now) {
    // Alg. 2: the robot is idle in the level while the human is still busy. Fill the human's remaining time in
    // the level (t_res of T_H plus the nominal times of its queued level tasks) with tasks of future levels
    // whose precedences are all done (split / fill / concat). A task in an area the human occupies (isHA) is not
    // anticipated: the execution layer keeps the robot out of that area (avoid_areas), so the task would fail and
    // go to the human by Alg. 3 (the work shift suite caught J1 growing by T6 that way once perception reported
    // the areas).
    double budget = s.humanRemaining(now);
    for (const auto& t : s.levels[s.level].human) budget += s.nominal(t, Agent::Human);
    std::vector<std::string> moved;
    for (std::size_t l = s.level + 1; l < s.levels.size(); ++l) {
      auto& q = s.levels[l].robot;
      for (auto it = q.begin(); it != q.end();) {
        const double t = s.nominal(*it, Agent::Robot);
        const std::string& area = s.job.tasks[s.job.taskIndex(*it)].area;
        const bool isHA = !area.empty() && std::count(s.occupied_areas.begin(), s.occupied_areas.end(), area);
        if (t <= budget && !isHA && s.unfinishedPredecessors(*it) == 0) {
          budget -= t;
          moved.push_back(*it);
          s.levels[s.level].robot.push_back(*it);
          it = q.erase(it);
        } else {
          ++it;
        }
      }
    }
    if (moved.empty()) return;
    std::string list;
    for (const auto& t : moved) list += (list.empty() ? "" : ", ") + t;
    s.log(now, Kind::Reassigned, moved, Agent::Robot,
          "reschedule: robot anticipates " + list + " into level " + std::to_string(s.level + 1));
  }
};

/// Chapter 4: levels are not barriers; the robot takes the task of least penalty cost gamma (eq. 4.2), and
/// a failed task marks its area (isFA) and goes back to the pool.
class PenaltyStrategy : public SchedulingStrategy {
 public:
  SchedulerVariant variant() const override { return SchedulerVariant::Penalty; }
  bool levelsAreBarriers() const override { return false; }

  std::map<std::string, double> penaltyCosts(const ScheduleState& s, double now) const override {
    std::map<std::string, double> gamma;
    const double before = s.projectedMakespan(s.levels, now);
    const double inv_tmax = 1.0 / s.job.maxNominalTime();
    for (std::size_t l = s.level; l < s.levels.size(); ++l) {
      for (Agent owner : {Agent::Robot, Agent::Human}) {
        for (const auto& t : owner == Agent::Human ? s.levels[l].human : s.levels[l].robot) {
          if (t == kHomeTask || !s.exRobot(t)) continue;
          // dG_i: the change of G (eq. 2.3) if the robot does t now: cost w_R - w_owner plus the change of the
          // projected cycle time over t_max.
          std::vector<ScheduleState::Level> plan = s.levels;
          auto& from = owner == Agent::Human ? plan[l].human : plan[l].robot;
          from.erase(std::find(from.begin(), from.end(), t));
          plan[s.level].robot.push_front(t);
          const Task& task = s.job.tasks[s.job.taskIndex(t)];
          const double dw = owner == Agent::Human ? task.robot.cost - task.human.cost : 0.0;
          const double after = s.projectedMakespan(plan, now);
          const double dG = dw + (after == before ? 0.0 : after - before) * inv_tmax;  // inf == inf: no change
          const bool isHA =
              !task.area.empty() && std::count(s.occupied_areas.begin(), s.occupied_areas.end(), task.area);
          const bool isFA = !task.area.empty() && s.failed_areas.count(task.area);
          gamma[t] = dG + (isHA ? 1.0 : 0.0) + (isFA ? 1.0 : 0.0) + s.params.big_m * s.unfinishedPredecessors(t) -
                     s.params.small_m * s.unfinishedSuccessors(t);  // eq. 4.2
        }
      }
    }
    return gamma;
  }

  std::optional<std::string> pickRobotTask(ScheduleState& s, double now) const override {
    const auto gamma = penaltyCosts(s, now);
    // assign(): the cheapest task whose precedences are done; ties go to the current plan order.
    std::vector<std::string> order;
    std::optional<std::string> scheduled;  // the robot's first queued task whose precedences are done
    for (std::size_t l = s.level; l < s.levels.size(); ++l)
      for (const auto& t : s.levels[l].robot) {
        order.push_back(t);
        if (!scheduled && s.unfinishedPredecessors(t) == 0) scheduled = t;
      }
    for (std::size_t l = s.level; l < s.levels.size(); ++l)
      for (const auto& t : s.levels[l].human) order.push_back(t);
    std::optional<std::string> best;
    double best_g = std::numeric_limits<double>::infinity();
    if (scheduled) {
      // The robot's own next task is the reference; another task must beat it by a margin so that the
      // schedule does not churn over negligible differences.
      best = scheduled;
      best_g = (gamma.count(*best) ? gamma.at(*best) : 0.0) - s.params.switch_margin;
    } else if (s.human_task) {
      best_g = 1e-9;  // acceptance threshold for tasks the robot was not scheduled to do now
    }  // with the human idle too, any task that can start is better than a standstill
    for (const auto& t : order) {
      auto g = gamma.find(t);
      if (g == gamma.end() || s.unfinishedPredecessors(t) > 0) continue;
      if (g->second < best_g - 1e-12 || (!best && g->second <= best_g)) {
        if (scheduled && t == *scheduled) continue;
        best_g = g->second;
        best = t;
      }
    }
    if (!best) return std::nullopt;
    Agent owner = Agent::Robot;
    std::size_t from = 0;
    s.removeFromPlan(*best, &owner, &from);
    if (owner == Agent::Human || from != s.level) {
      std::ostringstream what;
      what << "penalty: robot takes " << *best << " (gamma " << best_g << ") from the "
           << (owner == Agent::Human ? "human" : "robot") << "'s level " << from + 1;
      s.log(now, Kind::Reassigned, {*best}, Agent::Robot, what.str());
    }
    return best;
  }

  bool robotFailed(ScheduleState& s, const std::string& task, int attempts, const std::string& detail,
                   double now) const override {
    // Alg. 6 line 10: isFA for every task in the failed task's area; the task goes back to the pool.
    const std::string& area = s.job.tasks[s.job.taskIndex(task)].area;
    if (!area.empty()) s.failed_areas.insert(area);
    if (attempts >= s.params.max_robot_attempts && s.exHuman(task)) {
      s.levels[s.level].human.push_front(task);
      s.log(now, Kind::Reassigned, {task}, Agent::Human,
            "penalty: robot failed " + task + " " + std::to_string(attempts) + " times, the human takes it");
      return true;
    }
    s.levels[s.level].robot.push_back(task);
    s.log(now, Kind::Retry, {task}, Agent::Robot,
          "penalty: robot failed " + task + " (" + detail + "), area " + area + " marked failed (isFA)");
    return true;
  }
};

}  // namespace

std::unique_ptr<SchedulingStrategy> makeSchedulingStrategy(SchedulerVariant variant) {
  switch (variant) {
    case SchedulerVariant::Baseline: return std::make_unique<BaselineStrategy>();
    case SchedulerVariant::Rescheduling: return std::make_unique<ReschedulingStrategy>();
    case SchedulerVariant::Penalty: return std::make_unique<PenaltyStrategy>();
  }
  throw std::invalid_argument("unknown scheduler variant");
}

}  // namespace rossini_cognitive
