/// @file dynamic_scheduler.h
/// The dynamic schedulers of the cognitive layer, as event-driven state machines (no ROS):
///  - Baseline: no rescheduling; each agent runs its tasks of the current level, the robot waits for the
///    level to finish and retries a failed task (the baselines of sections 2.7 and 4.3.1).
///  - Rescheduling (chapter 2, Alg. 1-3): when the robot has finished its level while the human is still
///    busy, reschedule() fills the human's remaining time t_res with future robot tasks whose precedences are
///    done; communication() handles the human's "reassign" / "delegate" and the robot's "delegate" with a
///    homing task, checking exRobot / exHuman.
///  - Penalty (chapter 4, Alg. 6, eq. 4.2): when the robot is free or its planner failed, every task not yet
///    done (the human's too) gets
///    gamma_i = dG_i + isHA_i + isFA_i + M prec_i - m succ_i, with dG_i from a projection of the remaining
///    levels that uses the human's observed pace (updateG(t_real)); the robot takes the cheapest task whose
///    precedences are done: its own next task unless another one is cheaper by a margin, and a task it was
///    not scheduled to do only if it is "not too expensive" (gamma <= 0, i.e. it does not raise G).
/// Times are seconds on any monotonic clock (sim time in the node).
#pragma once

#include "rossini_cognitive/task_assigner.h"

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace rossini_cognitive {

/// The robot's homing mission T_home of Alg. 3 (pushed after an abort or a delegated failure).
inline const std::string kHomeTask = "home";

enum class SchedulerVariant { Baseline, Rescheduling, Penalty };
/// "baseline" | "rescheduling" | "penalty"; throws std::invalid_argument listing the names.
SchedulerVariant schedulerVariantFromString(const std::string& name);
const char* toString(SchedulerVariant v);

/// One execution of a task, for Gantt charts and KPIs.
struct ExecutedTask {
  std::string task;
  Agent agent = Agent::Human;
  std::size_t level = 0;  ///< level in which it ran (0-based)
  double start = 0.0;     ///< [s]
  double end = 0.0;       ///< [s]
  bool success = true;    ///< false: robot failure (planner) or aborted
  std::string detail;
};

/// An entry of the scheduler's log of decisions (reschedules, reassignments, refusals). Code reads `kind`,
/// `tasks` and `agent`; `what` is for people (logs, run records) and may be reworded.
struct SchedulerEvent {
  enum class Kind {
    LevelStarted,  ///< the next level of the assignment starts
    Reassigned,    ///< `tasks` moved to `agent` (reschedule, reassign, delegate, penalty)
    Retry,         ///< the robot tries `tasks` again (now or later; homing)
    Stuck,         ///< a robot-only task failed too often: the job cannot finish
    Resumed,       ///< the scheduler restarted and resumed the job from its checkpoint (`tasks`: the active ones)
  };
  double time = 0.0;
  Kind kind = Kind::LevelStarted;
  std::vector<std::string> tasks;  ///< the tasks concerned (empty for LevelStarted)
  Agent agent = Agent::Robot;      ///< Reassigned: the agent that now does them; else the robot
  std::string what;
};
const char* toString(SchedulerEvent::Kind kind);

/// Tunables of the dynamic schedulers.
struct SchedulerParams {
  double homing_time = 5.0;     ///< [s] nominal duration of T_home (for projections)
  double big_m = 1000.0;        ///< M of eq. 4.2
  double small_m = 0.01;        ///< m of eq. 4.2
  int max_robot_attempts = 3;   ///< tries of a task before the human gets it (else the job fails), or T_home is dropped
  double switch_margin = 0.05;  ///< the Penalty robot leaves its own next task only for one with gamma lower by this
};

/// What a dynamic scheduler knows: the remaining plan per level, what each agent is doing, what is done,
/// the human monitoring, and the record of executions and decisions. Shared by DynamicScheduler (the
/// event handling common to all variants) and the SchedulingStrategy (the decisions that differ).
struct ScheduleState {
  struct Level {
    std::deque<std::string> human, robot;
  };

  ScheduleState(Job job, const Assignment& assignment, SchedulerParams params);

  Job job;
  SchedulerParams params;
  std::vector<Level> levels;
  std::size_t level = 0;  ///< the current level (0-based)
  std::optional<std::string> human_task, robot_task;
  double human_started = 0.0, robot_started = 0.0;  ///< [s]
  std::size_t human_record = 0, robot_record = 0;   ///< open entries of record
  std::optional<double> human_remaining;            ///< [s] t_res from monitoring, if any
  std::vector<std::string> occupied_areas;          ///< isHA of Alg. 6
  std::set<std::string> failed_areas;               ///< isFA of Alg. 6
  std::map<std::string, int> attempts;              ///< failed attempts per robot task
  std::set<std::string> done;
  std::vector<ExecutedTask> record;
  std::vector<SchedulerEvent> events;

  bool isDone(const std::string& task) const { return done.count(task) > 0; }
  bool exRobot(const std::string& task) const;
  bool exHuman(const std::string& task) const;
  /// [s] nominal time of the task for the agent (T_home: params.homing_time for the robot).
  double nominal(const std::string& task, Agent a) const;
  int unfinishedPredecessors(const std::string& task) const;
  int unfinishedSuccessors(const std::string& task) const;
  /// [s] t_res of the human's task: monitored, else max(0, t_H - elapsed).
  double humanRemaining(double now) const;
  /// updateG(t_real): the human's real / nominal time so far.
  double humanSpeedRatio(double now) const;
  /// [s] time until both agents are done with `plan`: the list schedule of both queues with the precedences
  /// (levels not barriers, the human at its observed pace); infinite when the queues' order deadlocks.
  double projectedMakespan(const std::vector<Level>& plan, double now) const;
  /// Removes the task from the plan; tells who had it and in which level.
  bool removeFromPlan(const std::string& task, Agent* owner, std::size_t* level);
  /// True when the task waits in the agent's queues of the current or later levels.
  bool queued(const std::string& task, Agent agent) const;
  void log(double now, SchedulerEvent::Kind kind, std::vector<std::string> tasks, Agent agent, std::string what);
};

/// The decisions in which Baseline, Rescheduling and Penalty differ: whether levels are barriers, whether
/// the human may swap tasks, which task the robot takes next, and what a robot failure does.
class SchedulingStrategy {
 public:
  virtual ~SchedulingStrategy() = default;
  virtual SchedulerVariant variant() const = 0;
  /// True (Alg. 1): an agent starts the next level only when both finished the current one.
  virtual bool levelsAreBarriers() const { return true; }
  /// True when the human's reassign / delegate (Alg. 3) is accepted.
  virtual bool acceptsSwaps() const { return true; }
  /// The robot's next task, taken out of the plan (nullopt: nothing to start now). Called only when the
  /// robot is idle and its queue does not start with T_home.
  virtual std::optional<std::string> pickRobotTask(ScheduleState& s, double now) const = 0;
  /// A robot task (not T_home) failed for the `attempts`-th time. Returns true when the strategy put the
  /// task somewhere; false leaves it to the common rule (retry later, or stuck after max_robot_attempts).
  virtual bool robotFailed(ScheduleState& s, const std::string& task, int attempts, const std::string& detail,
                           double now) const = 0;
  /// gamma_i of eq. 4.2 for every task the robot could take now; empty unless the strategy uses it.
  virtual std::map<std::string, double> penaltyCosts(const ScheduleState&, double) const { return {}; }
};

std::unique_ptr<SchedulingStrategy> makeSchedulingStrategy(SchedulerVariant variant);

/// Everything a DynamicScheduler has decided or recorded during a job: ScheduleState without the job and
/// the parameters (they come from the job file and the node's parameters again) and without the monitoring
/// inputs (they are re-read). A scheduler restored from it continues exactly where the snapshot was taken.
struct SchedulerSnapshot {
  std::vector<ScheduleState::Level> levels;
  std::size_t level = 0;
  std::optional<std::string> human_task, robot_task;
  double human_started = 0.0, robot_started = 0.0;  ///< [s]
  std::size_t human_record = 0, robot_record = 0;
  std::set<std::string> failed_areas;
  std::map<std::string, int> attempts;
  std::set<std::string> done;
  std::vector<ExecutedTask> record;
  std::vector<SchedulerEvent> events;
  bool abort_pending = false;
  std::string stuck_reason;
};

class DynamicScheduler {
 public:
  using Params = SchedulerParams;

  /// What the caller must start now (at most one task per agent).
  struct Actions {
    std::optional<std::string> robot_start;
    std::optional<std::string> human_start;
    bool abort_robot = false;  ///< abort the robot's current task first (human reassigned it)
  };

  /// The human's message M_H (Alg. 3). Returns an empty string when accepted, else the reason.
  enum class HumanMessage { Done, Reassign, Delegate };

  DynamicScheduler(Job job, const Assignment& assignment, std::unique_ptr<SchedulingStrategy> strategy, Params params);
  DynamicScheduler(Job job, const Assignment& assignment, SchedulerVariant variant, Params params)
      : DynamicScheduler(std::move(job), assignment, makeSchedulingStrategy(variant), params) {}
  DynamicScheduler(Job job, const Assignment& assignment, SchedulerVariant variant)
      : DynamicScheduler(std::move(job), assignment, variant, Params{}) {}

  /// Decides what starts now. Call after every input; it advances levels as they complete.
  Actions step(double now);

  /// The human finished its current task (M_H = done / checkEndH). Returns "" or a refusal reason.
  std::string humanFinished(double now);
  /// A human message (reassign / delegate) with its task argument. Returns "" or a refusal reason.
  std::string humanMessage(HumanMessage message, const std::string& task, double now);
  /// The robot's task result (checkPlanner / monitorR). success=false is a planner failure: the Penalty
  /// variant sets isFA for the task's area; the Rescheduling variant sends M_R = delegate when exHuman.
  void robotFinished(bool success, double now, const std::string& detail = {});
  /// Human monitoring (monitorH): remaining time t_res [s] of the human's current task and the areas the
  /// human occupies (isHA). Without it, t_res = max(0, t_H - elapsed).
  void setHumanMonitoring(std::optional<double> remaining_time, std::vector<std::string> occupied_areas);

  /// The scheduler's state now, for a checkpoint.
  SchedulerSnapshot snapshot() const;
  /// Replaces the state by a snapshot of the same job. Throws std::invalid_argument naming the problem when
  /// the snapshot does not fit the job: an unknown task id, a task both done and still planned or planned
  /// twice, a level or record index out of range, an active task without its open record entry.
  void restore(const SchedulerSnapshot& snapshot);
  /// Logs a Resumed event (after restore()): the active tasks and `what` (for people).
  void noteResumed(double now, const std::string& what);

  bool finished() const;
  /// True when the robot cannot make progress (a robot-only task failed max_robot_attempts times).
  bool stuck() const { return !stuck_reason_.empty(); }
  const std::string& stuckReason() const { return stuck_reason_; }

  const std::optional<std::string>& humanTask() const { return s_.human_task; }
  const std::optional<std::string>& robotTask() const { return s_.robot_task; }
  std::size_t level() const { return s_.level; }
  std::size_t levelCount() const { return s_.levels.size(); }
  /// The current schedule: what each agent still has to do, per level (the active tasks first).
  std::vector<AssignmentLevel> remainingSchedule() const;
  const std::vector<ExecutedTask>& record() const { return s_.record; }
  const std::vector<SchedulerEvent>& events() const { return s_.events; }
  const Job& job() const { return s_.job; }
  SchedulerVariant variant() const { return strategy_->variant(); }

  /// gamma_i of eq. 4.2 for every task the robot could take now (for logs and tests); empty unless the
  /// variant is Penalty.
  std::map<std::string, double> penaltyCosts(double now) const { return strategy_->penaltyCosts(s_, now); }

 private:
  /// Closes an executing record as unsuccessful (aborted or handed over).
  void interrupt(std::size_t record, double now, const std::string& why);
  std::optional<std::string> nextRobotTask(double now);
  void startRobot(const std::string& task, double now);
  void startHuman(const std::string& task, double now);
  void startRobotIfIdle(double now, Actions& actions);
  /// Alg. 1: levels are barriers.
  void stepByLevels(double now, Actions& actions);
  /// Alg. 6: each agent takes its next task once its precedences are done.
  void stepByPrecedences(double now, Actions& actions);
  std::string reassignToHuman(const std::string& task, double now);
  std::string delegateToRobot(const std::string& task, double now);

  ScheduleState s_;
  std::unique_ptr<SchedulingStrategy> strategy_;
  bool abort_pending_ = false;
  std::string stuck_reason_;
};

}  // namespace rossini_cognitive
