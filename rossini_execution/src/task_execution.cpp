#include "rossini_execution/task_execution.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rossini_execution {

const char* toString(TaskOutcome outcome) {
  switch (outcome) {
    case TaskOutcome::Running: return "running";
    case TaskOutcome::Success: return "success";
    case TaskOutcome::UnknownTask: return "unknown task";
    case TaskOutcome::NoPlan: return "no plan";
    case TaskOutcome::InvalidInput: return "invalid input";
    case TaskOutcome::Stopped: return "stopped";
    case TaskOutcome::InfeasibleHorizon: return "infeasible horizon";
    case TaskOutcome::Preempted: return "preempted";
  }
  return "?";
}

void TaskExecutionOptions::validate() const {
  if (!(give_up_timeout > 0.0)) throw std::invalid_argument("give_up_timeout must be > 0 s");
  if (!(min_progress > 0.0)) throw std::invalid_argument("min_progress must be > 0 s");
  if (!(replan_progress > 0.0)) throw std::invalid_argument("replan_progress must be > 0 s");
}

TaskExecution::TaskExecution(const rossini_core::CellDescription& cell, std::string robot, Eigen::VectorXd home,
                             MotionSupervisor& supervisor, TaskExecutionOptions options, std::function<double()> clock)
    : cell_(cell),
      robot_(std::move(robot)),
      home_(std::move(home)),
      supervisor_(supervisor),
      options_(options),
      clock_(std::move(clock)) {
  options_.validate();
  if (!clock_) throw std::invalid_argument("TaskExecution: no clock");
}

TaskExecution::~TaskExecution() {
  if (keep_out_set_) supervisor_.setKeepOutAreas({}, Eigen::VectorXd());
}

TaskStep TaskExecution::end(TaskOutcome outcome, const std::string& reason) {
  TaskStep step;
  step.outcome = outcome;
  step.reason = reason;
  step.command = TaskStep::Command::Clear;
  step.hold = "";
  step.goal_index = goal_;
  step.goal_count = goals_.size();
  step.duration = now() - start_time_;
  step.replans = replans_;
  if (keep_out_set_) supervisor_.setKeepOutAreas({}, Eigen::VectorXd());
  keep_out_set_ = false;
  phase_ = Phase::Idle;
  return step;
}

std::vector<KeepOutBox> TaskExecution::humanOnlyAreas() const {
  std::vector<KeepOutBox> boxes;
  for (const auto& a : cell_.areas)
    if (a.access == rossini_core::AreaSpec::Access::HumanOnly) boxes.push_back({a.id, a.box});
  return boxes;
}

void TaskExecution::reset(Mode mode) {
  if (phase_ != Phase::Idle) throw std::logic_error("TaskExecution: a task is still running");
  start_time_ = now();
  replans_ = 0;
  goal_ = 0;
  goals_.clear();
  mode_ = mode;
  phase_ = Phase::Planning;  // end() returns to Idle
}

TaskStep TaskExecution::start(const std::string& task_id, const std::vector<std::string>& avoid_areas,
                              const TaskInputs& in) {
  reset(Mode::Goals);
  if (task_id == "home") {
    goals_.push_back(home_);
  } else {
    try {
      const rossini_core::TaskGoalsSpec& t = cell_.task(task_id);
      if (t.robot != robot_) return end(TaskOutcome::UnknownTask, "task " + task_id + " belongs to robot " + t.robot);
      if (!t.robot_capable || t.goals.empty())
        return end(TaskOutcome::UnknownTask, "task " + task_id + " is not robot-capable in " + cell_.name);
      goals_ = t.goals;
    } catch (const std::out_of_range& e) {
      return end(TaskOutcome::UnknownTask, std::string("unknown task: ") + e.what());
    }
  }
  return begin("task " + task_id, avoid_areas, in);
}

TaskStep TaskExecution::startConfiguration(const Eigen::VectorXd& goal, const std::vector<std::string>& avoid_areas,
                                           const TaskInputs& in) {
  reset(Mode::Goals);
  goals_.push_back(goal);
  // A malformed configuration is the client's error (InvalidInput); begin() checks the limits and the cell (NoPlan).
  if (goal.size() != home_.size() || !goal.allFinite())
    return end(TaskOutcome::InvalidInput, "configuration: " + supervisor_.checkGoal(goal));
  return begin("the configuration", avoid_areas, in);
}

TaskStep TaskExecution::startPath(const std::vector<Eigen::VectorXd>& points, const std::vector<double>& times,
                                  const TaskInputs& in) {
  reset(Mode::Path);
  if (points.empty()) return end(TaskOutcome::InvalidInput, "the trajectory has no points");
  goals_.push_back(points.back());
  if (times.size() != points.size())
    return end(TaskOutcome::InvalidInput, "the trajectory has " + std::to_string(points.size()) + " points and " +
                                              std::to_string(times.size()) + " times");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string why = supervisor_.checkGoal(points[i]);  // every reason starts with "the goal "
    if (!why.empty())
      return end(why.rfind("the goal is in collision", 0) == 0 ? TaskOutcome::NoPlan : TaskOutcome::InvalidInput,
                 "point " + std::to_string(i) + " " + why.substr(why.rfind("the goal ", 0) == 0 ? 9 : 0));
    if (!std::isfinite(times[i]) || times[i] < 0.0 || (i > 0 && times[i] < times[i - 1]))
      return end(TaskOutcome::InvalidInput, "point " + std::to_string(i) + ": time_from_start " +
                                                std::to_string(times[i]) + " s is not finite, negative or decreasing");
  }
  const Eigen::VectorXd& q = in.controller.q;
  if (q.size() != home_.size() || in.controller.hold_cause == HoldCause::JointState)
    return end(TaskOutcome::InvalidInput, "no usable joint state: the path cannot start");
  std::vector<Eigen::VectorXd> waypoints{q};
  waypoints.insert(waypoints.end(), points.begin(), points.end());
  TaskStep step;
  // Done at once only when no point leads away: a path out and back (a pick that returns home) ends where it starts.
  const bool moves = std::any_of(points.begin(), points.end(), [&q](const Eigen::VectorXd& p) {
    return (q - p).lpNorm<Eigen::Infinity>() > kAtGoal;
  });
  if (!moves) return nextGoal();
  const std::vector<KeepOutBox> keep_out = humanOnlyAreas();
  if (!keep_out.empty()) {
    keep_out_set_ = true;
    for (const auto& left_out : supervisor_.setKeepOutAreas(keep_out, q))
      step.warnings.push_back("the trajectory starts in area " + left_out + ", which is human only (cell " +
                              cell_.name + "): it may pass through it");
  }
  const std::string failure = supervisor_.followPath(waypoints, times.back());
  if (!failure.empty()) return end(TaskOutcome::NoPlan, failure);
  phase_ = Phase::Following;
  best_remaining_ = std::numeric_limits<double>::infinity();
  replaced_ = false;
  progress_time_ = now();
  step.command = TaskStep::Command::Follow;
  step.trajectory = &supervisor_.trajectory();
  step.hold = "";
  step.again = true;
  step.goal_count = 1;
  return step;
}

TaskStep TaskExecution::begin(const std::string& what, const std::vector<std::string>& avoid_areas,
                              const TaskInputs& in) {
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    const std::string why = supervisor_.checkGoal(goals_[i]);
    if (!why.empty()) return end(TaskOutcome::NoPlan, "goal " + std::to_string(i) + " of " + what + ": " + why);
  }
  // The planner keeps every link out of the cell's human_only areas (always) and out of avoid_areas, the areas the
  // human occupies (for this task only).
  const auto why_kept_out = [&](const std::string& id) {
    const auto area = std::find_if(cell_.areas.begin(), cell_.areas.end(), [&](const auto& a) { return a.id == id; });
    return area != cell_.areas.end() && area->access == rossini_core::AreaSpec::Access::HumanOnly
               ? std::string(", which is human only (cell ") + cell_.name + ")"
               : std::string(", which the human occupies (avoid_areas)");
  };
  std::vector<KeepOutBox> keep_out = humanOnlyAreas();
  for (const auto& id : avoid_areas) {
    const auto area = std::find_if(cell_.areas.begin(), cell_.areas.end(), [&](const auto& a) { return a.id == id; });
    if (area == cell_.areas.end())
      return end(TaskOutcome::InvalidInput,
                 "avoid_areas names area '" + id + "', which cell " + cell_.name + " does not have");
    if (area->access != rossini_core::AreaSpec::Access::HumanOnly) keep_out.push_back({area->id, area->box});
  }
  TaskStep step;
  if (!keep_out.empty()) {
    keep_out_set_ = true;
    for (const auto& left_out : supervisor_.setKeepOutAreas(keep_out, in.controller.q))
      step.warnings.push_back(what + ": the robot is already in area " + left_out + why_kept_out(left_out) +
                              ": planning may pass through it");
    for (std::size_t i = 0; i < goals_.size(); ++i) {
      const auto inside = supervisor_.keepOutViolations(goals_[i]);
      if (!inside.empty())
        return end(TaskOutcome::NoPlan, "goal " + std::to_string(i) + " of " + what + " is in area " + inside.front() +
                                            why_kept_out(inside.front()));
    }
  }
  plan_start_ = now();
  plan_failure_ = "no joint state received";
  step.goal_count = goals_.size();
  step.again = true;
  return step;
}

TaskStep TaskExecution::tick(const TaskInputs& in) {
  if (phase_ == Phase::Idle) throw std::logic_error("TaskExecution::tick: no task is running");
  const bool planning = phase_ == Phase::Planning;
  try {
    return planning ? plan(in) : follow(in);
  } catch (const std::exception& e) {
    return end(planning ? TaskOutcome::NoPlan : TaskOutcome::InfeasibleHorizon,
               "goal " + std::to_string(goal_) + ": the planner failed: " + e.what());
  }
}

TaskStep TaskExecution::nextGoal() {
  if (++goal_ == goals_.size()) {
    TaskStep done = end(TaskOutcome::Success, "");
    done.goal_index = goals_.size() - 1;
    return done;
  }
  phase_ = Phase::Planning;
  plan_start_ = now();
  plan_failure_ = "no joint state received";
  TaskStep step;
  step.again = true;
  step.goal_index = goal_;
  step.goal_count = goals_.size();
  return step;
}

TaskStep TaskExecution::plan(const TaskInputs& in) {
  // Plan from the current configuration; the human may block the start or the goal for a while.
  if (in.preempt_requested) return end(TaskOutcome::Preempted, "preempted while planning");
  const bool have_q = in.controller.q.size() > 0 && in.controller.hold_cause != HoldCause::JointState;
  if (have_q && in.controller.q.size() == goals_[goal_].size() &&
      (in.controller.q - goals_[goal_]).lpNorm<Eigen::Infinity>() <= kAtGoal)
    return nextGoal();
  if (have_q) {
    supervisor_.setHumanCapsules(in.human ? *in.human : std::vector<rossini_core::Capsule>{});
    plan_failure_ = supervisor_.plan(in.controller.q, goals_[goal_]);
    if (plan_failure_.empty()) {
      phase_ = Phase::Following;
      best_remaining_ = std::numeric_limits<double>::infinity();
      replaced_ = false;
      progress_time_ = now();
      TaskStep step;
      step.command = TaskStep::Command::Follow;
      step.trajectory = &supervisor_.trajectory();
      step.hold = "";
      step.again = true;
      step.goal_index = goal_;
      step.goal_count = goals_.size();
      return step;
    }
  }
  if (now() - plan_start_ > options_.give_up_timeout)
    return end(have_q ? TaskOutcome::NoPlan : TaskOutcome::InvalidInput,
               "goal " + std::to_string(goal_) + ": " + plan_failure_);
  TaskStep step;
  step.goal_index = goal_;
  step.goal_count = goals_.size();
  return step;
}

TaskStep TaskExecution::follow(const TaskInputs& in) {
  if (in.preempt_requested) return end(TaskOutcome::Preempted, "preempted: the robot brakes to a stop");
  const ControllerSnapshot& c = in.controller;
  if (c.finished) return nextGoal();
  TaskStep step;
  const std::string goal =
      mode_ == Mode::Path ? std::string("the trajectory: ") : "goal " + std::to_string(goal_) + ": ";
  if (mode_ == Mode::Goals) {  // a given path is not replanned (startPath)
    if (in.human) supervisor_.setHumanCapsules(*in.human);
    const bool at_rest = c.alpha <= kAtRestAlpha && c.q.size() > 0;
    const MotionSupervisor::Tick t = supervisor_.tick(now(), c.s, c.beta, at_rest ? &c.q : nullptr);
    if (t.replanned) {
      step.command = TaskStep::Command::Replace;
      step.trajectory = &supervisor_.trajectory();
      step.replan = t.horizon ? ReplanKind::Horizon : ReplanKind::Beta;
      step.replanned = t.reason;
      ++replans_;
      replaced_ = true;
      moving_since_s_ = c.s;
    }
    step.hold = t.failing ? "replanning failed: " + t.reason : "";
    if (t.gave_up) return end(TaskOutcome::InfeasibleHorizon, goal + t.reason);
  }
  const double end_time = supervisor_.trajectory().endTime();  // of the replaced trajectory after a replan
  // Progress: the trajectory time left falls min_progress below its least value so far. (Counting s alone,
  // a held robot's beta replans, each a new law from rest along which s runs on while the robot barely moves
  // before it is held again, looked like progress, and the task never gave up.) A replan that lengthened the
  // time left (a way around the human) becomes the reference once the robot has followed replan_progress of it
  // without rest or beta: with the old reference only, chapter 3's robot going round the operator at alpha 0.43
  // was given up after 10 s (fresh-clone CI at 8a9bdeb, test/predictable.test).
  if (c.alpha <= kAtRestAlpha || c.beta) moving_since_s_ = c.s;
  if (end_time - c.s <= best_remaining_ - options_.min_progress ||
      (replaced_ && c.s - moving_since_s_ >= options_.replan_progress)) {
    best_remaining_ = end_time - c.s;
    progress_time_ = now();
    replaced_ = false;
  } else if (c.hold_cause == HoldCause::External) {
    progress_time_ = now();  // a pause someone asked for is not a robot that cannot go on
  } else if (now() - progress_time_ > options_.give_up_timeout) {
    const std::string why = !c.hold_reason.empty() ? c.hold_reason
                            : c.protective_stop    ? "the human stays within the protective separation distance"
                                                   : "alpha is held at " + std::to_string(c.alpha) + " by " + c.binding;
    TaskOutcome outcome = TaskOutcome::Stopped;
    if (c.hold_cause == HoldCause::Held)
      outcome = TaskOutcome::InfeasibleHorizon;
    else if (c.hold_cause == HoldCause::JointState || c.hold_cause == HoldCause::Separation ||
             c.hold_cause == HoldCause::Shells)
      outcome = TaskOutcome::InvalidInput;
    return end(outcome, goal + "no progress for " + std::to_string(options_.give_up_timeout) + " s: " + why);
  }
  step.feedback = true;
  step.goal_index = goal_;
  step.goal_count = goals_.size();
  step.progress = end_time > 0.0 ? c.s / end_time : 0.0;
  step.alpha = c.alpha;
  step.replans = replans_;
  return step;
}

}  // namespace rossini_execution
