/// @file task_execution.h
/// One ExecuteTask goal from start to result, without ROS; ExecutionNodelet's action thread drives it and
/// applies what it returns to the ExecutionController.
///
/// - start(): the task's goal configurations from the cell database ("home": the robot's home), each checked
///   against the joint limits and the cell (MotionSupervisor::checkGoal), and the ExecuteTask avoid_areas
///   (the work areas the human occupies), which no goal may enter.
/// - startConfiguration(): the same for one configuration given by the client; startPath(): a path given by the
///   client (FollowJointTrajectory), followed without replanning.
/// - tick(), called at the horizon rate: plans the current goal from the measured configuration, retrying
///   while the human blocks it; then ticks the MotionSupervisor (Alg. 4-5, beta replans, eq. 3.21) until the
///   controller reports the goal reached, and goes on with the next goal. A goal the robot already stands at
///   (every joint within kAtGoal) is reached without a plan.
/// - An exception of the planner or the supervisor ends the task (NoPlan while planning, InfeasibleHorizon
///   while following, naming the exception) with the trajectory cleared: the robot brakes and holds; the
///   action thread is never left by an exception.
/// - Give-up rules: planning that fails for give_up_timeout (NoPlan; InvalidInput if no usable joint state
///   came), a horizon that stays infeasible (the supervisor's own timeout: InfeasibleHorizon), and no
///   progress for give_up_timeout: the trajectory time left has not fallen min_progress below its least value
///   so far. A replan may lengthen the time left (a way around the human); the replaced trajectory becomes the
///   new reference once the robot has followed replan_progress of its time without coming to rest or asking
///   for a replan (beta), which counts as progress. (A held robot's beta replans, each a new law from rest along
///   which s runs on for a moment before the robot is held again, do not.) The cause then names the outcome: a
///   persistent stop or the human staying too close (Stopped), a hold because replanning fails (InfeasibleHorizon), bad
///   input (InvalidInput).
///
/// Times are the clock given at construction [s] (sim time in the nodelet); it is read when the old nodelet
/// read it, so that a replan's planning time counts toward the timeouts.
#pragma once

#include "rossini_execution/execution_controller.h"
#include "rossini_execution/motion_supervisor.h"

#include <rossini_core/description.h>

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace rossini_execution {

/// Why the supervisor replanned (rossini_msgs/ExecuteTaskFeedback REPLAN_*).
enum class ReplanKind { None, Horizon, Beta };

/// Result of a task; each maps to one rossini_msgs/ExecuteTaskResult error code.
enum class TaskOutcome { Running, Success, UnknownTask, NoPlan, InvalidInput, Stopped, InfeasibleHorizon, Preempted };
const char* toString(TaskOutcome outcome);

struct TaskExecutionOptions {
  double give_up_timeout = 10.0;           ///< [s] see the file comment; > 0
  double min_progress = kMinTaskProgress;  ///< [s] of trajectory time left that counts as progress; > 0
  /// [s] of a replaced trajectory's time followed without rest or beta that makes it the reference; > 0
  double replan_progress = 1.0;
  /// Throws std::invalid_argument naming the field that is out of range.
  void validate() const;
};

/// The controller's latest cycle, read by the caller under the lock it shares with the control loop.
struct ControllerSnapshot {
  /// the last finite measured configuration, or empty when there is none (no cycle yet, or the latest joint
  /// state was unusable)
  Eigen::VectorXd q;
  double s = 0.0;      ///< [s] trajectory time
  double alpha = 0.0;  ///< latest scaling
  bool beta = false;   ///< latest replan request (3.21)
  bool finished = false;
  bool protective_stop = false;
  std::string hold_reason;
  std::string binding;
  HoldCause hold_cause = HoldCause::None;
};

struct TaskInputs {
  ControllerSnapshot controller;
  /// the human capsules in `world` when the latest shells are valid, else nullopt (the planner keeps the last)
  std::optional<std::vector<rossini_core::Capsule>> human;
  bool preempt_requested = false;
};

/// What the caller does after a start() or tick(): apply `command` (and `hold`) to the controller under its
/// lock, publish feedback or the result, then wait a horizon period (or not, if `again`) and tick again.
struct TaskStep {
  enum class Command {
    None,
    Follow,   ///< controller.follow(*trajectory), hold(""), and the snapshot's `finished` is reset
    Replace,  ///< controller.replace(*trajectory) (a replan keeps the trajectory time)
    Clear,    ///< controller.clear(), hold(""): the robot brakes and holds
  };
  TaskOutcome outcome = TaskOutcome::Running;
  std::string reason;  ///< why the task ended, for outcomes other than Running and Success
  Command command = Command::None;
  const JointTrajectory* trajectory = nullptr;  ///< Follow / Replace: valid until the next call
  std::optional<std::string> hold;              ///< set: controller.hold(*hold) ("" releases)
  ReplanKind replan = ReplanKind::None;         ///< the supervisor replanned in this tick, and why
  std::string replanned;                        ///< the reason of `replan`, for the log
  std::vector<std::string> warnings;            ///< for the log
  bool again = false;                           ///< tick again at once (the old loop did not wait here)
  bool feedback = false;                        ///< following a goal: the fields below are the action's feedback
  std::size_t goal_index = 0, goal_count = 0;
  double progress = 0.0;  ///< s / trajectory end time
  double alpha = 0.0;
  double duration = 0.0;  ///< [s] since start()
  int replans = 0;
};

class TaskExecution {
 public:
  /// `supervisor` is used by this object only while a task runs; `clock` returns the time [s].
  TaskExecution(const rossini_core::CellDescription& cell, std::string robot, Eigen::VectorXd home,
                MotionSupervisor& supervisor, TaskExecutionOptions options, std::function<double()> clock);
  ~TaskExecution();

  /// Starts a task (a previous one must have ended); the step ends it at once if the task is refused.
  TaskStep start(const std::string& task_id, const std::vector<std::string>& avoid_areas, const TaskInputs& in);
  /// Starts a motion to one goal configuration (ExecuteTask's `configuration`): planned and followed as a task
  /// of one goal is, with the same checks and keep-out areas.
  TaskStep startConfiguration(const Eigen::VectorXd& goal, const std::vector<std::string>& avoid_areas,
                              const TaskInputs& in);
  /// Starts following a given path (FollowJointTrajectory): from the measured configuration through `points`
  /// (the robot's joint order) at `times` [s from the start, non-decreasing, as many as points], with no
  /// replanning: the scaling (3.16), the protective stop and the give-up rule on progress apply as to a task.
  /// Refused (InvalidInput, naming the point) if a point is out of the joint limits, not finite or of the wrong
  /// size, or the times are not; NoPlan if the path collides with the cell or enters a human-only area (see
  /// MotionSupervisor::followPath). The time law is TOPP-RA's at the joint limits, stretched uniformly to last
  /// until the last point's time if that is later: the trajectory takes as long as it says, unless that is faster
  /// than the limits allow; the times of the other points are not kept (the scaling changes them anyway).
  TaskStep startPath(const std::vector<Eigen::VectorXd>& points, const std::vector<double>& times,
                     const TaskInputs& in);
  /// One iteration while the task runs (see the file comment).
  TaskStep tick(const TaskInputs& in);
  static constexpr double kAtGoal = 1e-6;  ///< [rad | m] a goal this close in every joint needs no plan
  bool running() const { return phase_ != Phase::Idle; }
  const std::vector<Eigen::VectorXd>& goals() const { return goals_; }

 private:
  enum class Phase { Idle, Planning, Following };
  /// Goals: planned (Alg. 4-5); Path: a given path, followed without replanning (startPath).
  enum class Mode { Goals, Path };
  /// start() and startConfiguration() once goals_ is set: the goal checks, the keep-out areas; `what` names the
  /// task in messages.
  TaskStep begin(const std::string& what, const std::vector<std::string>& avoid_areas, const TaskInputs& in);
  /// The cell's human_only areas, which every motion keeps out of.
  std::vector<KeepOutBox> humanOnlyAreas() const;
  /// Common to every start: throws if a task runs; resets the counters.
  void reset(Mode mode);
  TaskStep end(TaskOutcome outcome, const std::string& reason);
  TaskStep plan(const TaskInputs& in);
  TaskStep follow(const TaskInputs& in);
  TaskStep nextGoal();  ///< the current goal is reached: on to the next, or success after the last
  double now() const { return clock_(); }

  const rossini_core::CellDescription& cell_;
  std::string robot_;
  Eigen::VectorXd home_;
  MotionSupervisor& supervisor_;
  TaskExecutionOptions options_;
  std::function<double()> clock_;

  Phase phase_ = Phase::Idle;
  Mode mode_ = Mode::Goals;
  std::vector<Eigen::VectorXd> goals_;
  std::size_t goal_ = 0;
  double start_time_ = 0.0;
  double plan_start_ = 0.0;
  std::string plan_failure_;
  double best_remaining_ = std::numeric_limits<double>::infinity();  ///< [s] of trajectory time left
  bool replaced_ = false;        ///< a replan replaced the trajectory, which is not the reference of progress yet
  double moving_since_s_ = 0.0;  ///< [s] trajectory time when the robot last was at rest or asked for beta
  double progress_time_ = 0.0;
  int replans_ = 0;
  bool keep_out_set_ = false;
};

}  // namespace rossini_execution
