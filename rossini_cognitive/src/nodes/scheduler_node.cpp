// scheduler_node: the cognitive layer's ROS interface. Assigns each job of a work shift (MILP 2.3), runs
// the chosen dynamic scheduler, sends robot tasks to the execution layer (ExecuteTask action), tells the
// human what to do (latched std_msgs/String), takes HumanCommand messages and HumanState monitoring, and
// writes a run record per job (drawn by `rosrun rossini_cognitive gantt.py`). Job quality is carried from
// job to job (updateJQ). With ~state_file it checkpoints its state on every change and, respawned in the same
// launch, resumes the job: it asks the execution layer what became of the robot task in flight rather than
// sending it again, and tells the operator his task again (issue 21 item 3).
#include <algorithm>
#include "rossini_cognitive/ros_interface.h"
#include "rossini_cognitive/run_record.h"
#include "rossini_cognitive/scheduler_checkpoint.h"
#include "rossini_cognitive/scheduler_health.h"

#include <diagnostic_updater/diagnostic_updater.h>

#include <ros/ros.h>
#include <rossini_core/input_guards.h>
#include <rossini_msgs/AssignJob.h>
#include <rossini_msgs/HumanCommand.h>
#include <rossini_msgs/HumanState.h>
#include <rossini_msgs/Schedule.h>
#include <rossini_msgs/TaskEvent.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/topics.h>

#include <memory>
#include <optional>
#include <sstream>

namespace rossini_cognitive {
namespace {

namespace topics = rossini_ros::topics;
using Event = rossini_msgs::TaskEvent;

struct Params {
  std::vector<std::string> job_files;  ///< the work shift, in order
  std::string scheduler = "penalty";
  int levels = 0;
  double time_limit = 10.0;          ///< [s] MILP time limit
  double tick_rate = 20.0;           ///< [Hz] scheduling decisions
  double human_state_timeout = 1.0;  ///< [s] older HumanState is ignored (t_res falls back to nominal)
  double homing_time = 5.0;          ///< [s]
  std::string output_dir;            ///< run records go here; empty = none
  bool shutdown_when_done = false;
  int max_human_commands = 5;         ///< HumanCommands accepted per human_command_window; more are refused
  double human_command_window = 1.0;  ///< [s] of wall time (a flood is a network property, not a sim one)
  std::string state_file;             ///< the checkpoint (empty: none); resumed when it is of this launch's /run_id
};

Params readParameters(const ros::NodeHandle& pnh) {
  Params p;
  std::string job_file;
  if (pnh.getParam("jobs", p.job_files)) {
    if (p.job_files.empty()) throw std::runtime_error("parameter ~jobs is an empty list");
  } else if (pnh.getParam("job", job_file)) {
    p.job_files = {job_file};
  } else {
    throw std::runtime_error("required parameter ~job (a job file) or ~jobs (a list of job files) is missing");
  }
  pnh.param("scheduler", p.scheduler, p.scheduler);
  pnh.param("levels", p.levels, p.levels);
  pnh.param("time_limit", p.time_limit, p.time_limit);
  pnh.param("tick_rate", p.tick_rate, p.tick_rate);
  pnh.param("human_state_timeout", p.human_state_timeout, p.human_state_timeout);
  pnh.param("homing_time", p.homing_time, p.homing_time);
  pnh.param("output_dir", p.output_dir, p.output_dir);
  if (pnh.hasParam("gantt"))
    ROS_WARN("scheduler: ~gantt is not read any more; draw a run record with `rosrun rossini_cognitive gantt.py`");
  pnh.param("shutdown_when_done", p.shutdown_when_done, p.shutdown_when_done);
  pnh.param("max_human_commands", p.max_human_commands, p.max_human_commands);
  pnh.param("human_command_window", p.human_command_window, p.human_command_window);
  pnh.param("state_file", p.state_file, p.state_file);
  if (p.max_human_commands < 1 || !(p.human_command_window > 0.0))
    throw std::runtime_error(
        "parameters ~max_human_commands (>= 1) and ~human_command_window (> 0 s) are out of range");
  if (p.levels < 0) throw std::runtime_error("parameter ~levels must be >= 0");
  if (!(p.tick_rate > 0.0)) throw std::runtime_error("parameter ~tick_rate must be > 0");
  schedulerVariantFromString(p.scheduler);  // throws with the known names
  return p;
}

class SchedulerNode {
 public:
  SchedulerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
      : nh_(nh),
        params_(readParameters(pnh)),
        variant_(schedulerVariantFromString(params_.scheduler)),
        events_(nh_),
        human_task_(nh_),
        robot_(nh_, "scheduler"),
        command_limit_(params_.max_human_commands, params_.human_command_window) {
    schedule_pub_ = nh_.advertise<rossini_msgs::Schedule>(topics::kSchedule, 1, true);
    command_sub_ = nh_.subscribe(topics::kHumanCommand, 10, &SchedulerNode::onHumanCommand, this);
    state_sub_ = nh_.subscribe(topics::kHumanState, 10, &SchedulerNode::onHumanState, this);
    assign_srv_ = nh_.advertiseService(topics::kAssignJobService, &SchedulerNode::onAssignJob, this);
    for (const auto& f : params_.job_files) jobs_.push_back(loadJob(f));  // fail loudly on a bad job file
    if (!jobs_.empty()) shift_ = jobs_.front().shift;
    ros::param::param<std::string>("/run_id", run_id_, "");
    if (!params_.state_file.empty()) resumeFromStateFile();
    timer_ = nh_.createTimer(ros::Duration(1.0 / params_.tick_rate), &SchedulerNode::tick, this);
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh_, pnh, ros::this_node::getName());
    updater_->setHardwareID("none");
    updater_->add("scheduler", this, &SchedulerNode::diagnose);
    // Wall time: without /clock the diagnostics must still say so.
    diagnostics_timer_ =
        nh_.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { updater_->force_update(); });
    ROS_INFO("scheduler: %zu job(s), %s scheduler", jobs_.size(), params_.scheduler.c_str());
  }

 private:
  double now() const { return (ros::Time::now() - t0_).toSec(); }

  bool startJob() {
    Job job = jobs_[job_index_];
    job.shift = shift_;
    TaskAssigner::Options o;
    o.levels = static_cast<std::size_t>(params_.levels);
    o.time_limit = params_.time_limit;
    assignment_ = TaskAssigner().assign(job, o);
    if (!assignment_.ok()) {
      ROS_ERROR("scheduler: job '%s' cannot be assigned (%s): %s", job.name.c_str(), toString(assignment_.status),
                assignment_.message.c_str());
      stopped_ = "job '" + job.name + "' cannot be assigned (" + toString(assignment_.status) + ")";
      return false;
    }
    scheduler_ = std::make_unique<DynamicScheduler>(job, assignment_, variant_, schedulerParams());
    t0_ = ros::Time::now();
    ROS_INFO("scheduler: job '%s' assigned in %.1f ms, nominal cycle time %.1f s, objective %.3f", job.name.c_str(),
             assignment_.solve_ms, assignment_.cycle_time, assignment_.objective);
    if (!assignment_.message.empty()) ROS_INFO("scheduler: assignment: %s", assignment_.message.c_str());
    publishSchedule();
    return true;
  }

  /// Reads ~state_file: a checkpoint of this launch (same /run_id) is resumed; one of another launch is
  /// ignored (and overwritten). A checkpoint that is malformed or does not fit the jobs stops the node.
  void resumeFromStateFile() {
    const std::optional<SchedulerCheckpoint> c = readCheckpoint(params_.state_file);
    if (!c) return;
    if (c->run_id != run_id_ || run_id_.empty()) {
      ROS_INFO("scheduler: %s is of another launch (run_id '%s', this one '%s'): starting the shift",
               params_.state_file.c_str(), c->run_id.c_str(), run_id_.c_str());
      return;
    }
    std::vector<std::string> names;
    for (const auto& j : jobs_) names.push_back(j.name);
    if (c->scheduler != params_.scheduler || c->jobs != names)
      throw std::runtime_error(params_.state_file + ": the checkpoint is of a " + c->scheduler + " scheduler on " +
                               std::to_string(c->jobs.size()) + " job(s), this node runs " + params_.scheduler +
                               " on " + std::to_string(names.size()) + ": refusing to resume a different shift");
    job_index_ = c->job_index;
    done_ = c->shift_over;
    if (!c->shift.empty()) shift_ = c->shift;
    requests_sent_ = c->requests_sent;
    if (c->schedule) {
      if (job_index_ >= jobs_.size())
        throw std::runtime_error(params_.state_file + ": a running job after the end of the shift");
      Job job = jobs_[job_index_];
      job.shift = shift_;
      assignment_ = *c->assignment;
      scheduler_ = std::make_unique<DynamicScheduler>(job, assignment_, variant_, schedulerParams());
      try {
        scheduler_->restore(*c->schedule);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(params_.state_file + ": " + e.what());
      }
      t0_ = ros::Time(c->job_start);
      robot_request_ = c->robot_request;
      resume_pending_ = true;
    }
    ROS_WARN("scheduler: resuming from %s: job %zu of %zu%s", params_.state_file.c_str(), job_index_ + 1, jobs_.size(),
             done_         ? " (the shift is over)"
             : c->schedule ? " in progress"
                           : ", not started");
  }

  DynamicScheduler::Params schedulerParams() const {
    DynamicScheduler::Params sp;
    sp.homing_time = params_.homing_time;
    return sp;
  }

  /// The first tick after resuming: take over the robot task in flight, tell the operator his task again.
  void finishResume() {
    resume_pending_ = false;
    std::string what = "resumed after a restart";
    if (const auto& task = scheduler_->robotTask()) {
      const std::string t = *task;
      robot_.attach(t, robot_request_,
                    [this](const std::string& t, const RobotTaskClient::Result& r) { robotTaskEnded(t, r); });
      what += "; robot task " + t + " (request " + robot_request_ + ") asked of the execution layer";
    }
    if (const auto& task = scheduler_->humanTask()) {
      human_task_.publish(*task);
      what += "; the human's task " + *task + " told again";
    } else {
      human_task_.clear();
    }
    scheduler_->noteResumed(now(), what);
    ROS_WARN("scheduler: %s", what.c_str());
    publishEvent(scheduler_->robotTask() ? *scheduler_->robotTask() : "", Agent::Robot, Event::RESUMED, 0, what);
    publishSchedule();
  }

  /// Writes ~state_file when the state changed since the last write (atomically; a failure is logged, the
  /// job goes on: the checkpoint serves a restart, it does not gate the robot).
  void persist() {
    if (params_.state_file.empty()) return;
    SchedulerCheckpoint c;
    c.run_id = run_id_;
    c.scheduler = params_.scheduler;
    for (const auto& j : jobs_) c.jobs.push_back(j.name);
    c.job_index = job_index_;
    c.shift_over = done_;
    c.shift = shift_;
    c.requests_sent = requests_sent_;
    if (scheduler_) {
      c.job_start = t0_.toSec();
      c.assignment = assignment_;
      c.schedule = scheduler_->snapshot();
      c.robot_request = scheduler_->robotTask() ? robot_request_ : std::string();
    }
    const std::string text = toYaml(c);
    if (text == written_) return;
    try {
      writeFileAtomically(params_.state_file, text);
      written_ = text;
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(5.0, "scheduler: cannot checkpoint: %s", e.what());
    }
  }

  void tick(const ros::TimerEvent&) {
    if (done_) return;
    if (!robot_.ready()) return;  // never start (or continue) a job without the execution layer
    if (scheduler_ && resume_pending_) {
      if (ros::Time::now().isZero()) return;  // waiting for /clock
      finishResume();
    }
    if (!scheduler_) {
      if (ros::Time::now().isZero()) return;  // waiting for /clock
      if (!startJob()) {
        done_ = true;
        return;
      }
    }
    const double t = now();
    passHumanMonitoring();
    const std::size_t events_before = scheduler_->events().size();
    const auto actions = scheduler_->step(t);
    for (std::size_t k = events_before; k < scheduler_->events().size(); ++k) {
      const auto& e = scheduler_->events()[k];
      ROS_INFO("scheduler: %s", e.what.c_str());
      if (e.kind == rossini_cognitive::SchedulerEvent::Kind::Reassigned)
        publishEvent(e.tasks.size() == 1 ? e.tasks.front() : "", e.agent, Event::REASSIGNED, 0, e.what);
    }
    if (actions.abort_robot && robot_.active()) {
      ROS_WARN("scheduler: aborting the robot's task (reassigned to the human)");
      robot_.cancel();
    }
    if (actions.robot_start) sendRobotTask(*actions.robot_start);
    if (actions.human_start) {
      human_task_.publish(*actions.human_start);
      publishEvent(*actions.human_start, Agent::Human, Event::STARTED, 0, "");
    }
    if (actions.robot_start || actions.human_start) publishSchedule();
    if (scheduler_->stuck()) {
      ROS_ERROR("scheduler: job cannot progress: %s", scheduler_->stuckReason().c_str());
      stopped_ = "job '" + scheduler_->job().name + "' cannot progress: " + scheduler_->stuckReason();
      finishJob(false);
    } else if (scheduler_->finished()) {
      finishJob(true);
    }
    persist();
  }

  /// monitorH: t_res of the human's current task and the areas it occupies, from a fresh, valid HumanState.
  void passHumanMonitoring() {
    std::optional<double> remaining;
    std::vector<std::string> areas;
    if (last_state_ && (ros::Time::now() - last_state_->header.stamp).toSec() <= params_.human_state_timeout &&
        last_state_->valid) {
      areas = last_state_->occupied_areas;
      for (const auto& p : last_state_->tasks)
        if (p.active && scheduler_->humanTask() && p.task_id == *scheduler_->humanTask()) remaining = p.remaining_time;
    }
    scheduler_->setHumanMonitoring(remaining, areas);
  }

  /// avoid_areas of a robot task: the occupied areas that some task of the job names. A job without areas
  /// (Datalogic, Table 4.5: operator and robot fill one box together) keeps the robot out of none; the ISO/TS
  /// 15066 rows keep them apart.
  std::vector<std::string> areasToAvoid() const {
    std::vector<std::string> areas;
    if (!last_state_) return areas;
    const Job& job = jobs_[job_index_];
    for (const auto& a : last_state_->occupied_areas)
      if (std::any_of(job.tasks.begin(), job.tasks.end(), [&](const auto& t) { return t.area == a; }))
        areas.push_back(a);
    return areas;
  }

  void robotTaskEnded(const std::string& t, const RobotTaskClient::Result& r) {
    publishEvent(t, Agent::Robot, r.success ? Event::SUCCEEDED : Event::FAILED, r.error, r.reason);
    if (!r.success) ROS_WARN("scheduler: robot task %s failed: %s", t.c_str(), r.reason.c_str());
    if (scheduler_) scheduler_->robotFinished(r.success, now(), r.reason);
    persist();
  }

  void sendRobotTask(const std::string& task) {
    const std::vector<std::string> areas = areasToAvoid();
    robot_request_ = run_id_ + "/" + std::to_string(++requests_sent_);
    persist();  // the request id is on disk before the goal leaves: a restart finds it in the execution layer
    const bool sent = robot_.send(
        task, areas, [this](const std::string& t, const RobotTaskClient::Result& r) { robotTaskEnded(t, r); },
        robot_request_);
    if (!sent) {
      scheduler_->robotFinished(false, now(), "the robot task could not be sent to the execution layer");
      return;
    }
    publishEvent(task, Agent::Robot, Event::STARTED, 0, "");
  }

  void onHumanCommand(const rossini_msgs::HumanCommand& cmd) {
    if (!command_limit_.allow(ros::WallTime::now().toSec())) {
      ROS_WARN_THROTTLE(1.0, "scheduler: more than %d human commands in %.1f s: refused", params_.max_human_commands,
                        params_.human_command_window);
      publishEvent(cmd.task_id, Agent::Human, Event::REFUSED, 0,
                   "rate limit: more than " + std::to_string(params_.max_human_commands) + " commands in " +
                       std::to_string(params_.human_command_window) + " s");
      return;
    }
    if (!scheduler_ || done_) {
      publishEvent(cmd.task_id, Agent::Human, Event::REFUSED, 0, "no job is running");
      return;
    }
    std::string refusal;
    const std::optional<std::string> current = scheduler_->humanTask();
    switch (cmd.command) {
      case rossini_msgs::HumanCommand::DONE:
        if (!cmd.task_id.empty() && (!current || *current != cmd.task_id))
          refusal =
              "task '" + cmd.task_id + "' is not the human's current task" + (current ? " ('" + *current + "')" : "");
        else
          refusal = scheduler_->humanFinished(now());
        if (refusal.empty()) publishEvent(*current, Agent::Human, Event::SUCCEEDED, 0, "");
        break;
      case rossini_msgs::HumanCommand::REASSIGN:
        refusal = scheduler_->humanMessage(DynamicScheduler::HumanMessage::Reassign, cmd.task_id, now());
        if (refusal.empty())
          publishEvent(cmd.task_id, Agent::Human, Event::REASSIGNED, 0, "reassign: the human takes it");
        break;
      case rossini_msgs::HumanCommand::DELEGATE:
        refusal = scheduler_->humanMessage(DynamicScheduler::HumanMessage::Delegate, cmd.task_id, now());
        if (refusal.empty()) {
          publishEvent(cmd.task_id, Agent::Robot, Event::REASSIGNED, 0, "delegate: the robot takes it");
          if (current && *current == cmd.task_id) human_task_.clear();  // the human stops its delegated task
        }
        break;
      default: refusal = "unknown command " + std::to_string(cmd.command);
    }
    if (!refusal.empty()) {
      ROS_WARN("scheduler: human command refused: %s", refusal.c_str());
      publishEvent(cmd.task_id, Agent::Human, Event::REFUSED, 0, refusal);
    }
    publishSchedule();
    persist();
  }

  void onHumanState(const rossini_msgs::HumanState::ConstPtr& s) { last_state_ = s; }

  /// /diagnostics (schedulerHealth): error without the execution layer or when the shift stopped early, warning
  /// while the operator's HumanState is missing, stale or invalid.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    SchedulerStatusInputs s;
    s.scheduler = params_.scheduler;
    s.jobs = jobs_.size();
    s.job_index = std::min(job_index_, jobs_.empty() ? 0 : jobs_.size() - 1);
    s.shift_over = done_;
    s.stopped = stopped_;
    s.execution_connected = robot_.connected();
    s.waiting_for_clock = ros::Time::now().isZero();
    if (scheduler_) {
      s.job = scheduler_->job().name;
      s.robot_task = scheduler_->robotTask();
      s.human_task = scheduler_->humanTask();
      s.job_time = now();
    }
    if (last_state_) {
      s.human_state_age = (ros::Time::now() - last_state_->header.stamp).toSec();
      s.human_state_valid = last_state_->valid;
    }
    s.human_state_timeout = params_.human_state_timeout;
    const SchedulerHealth h = schedulerHealth(s);
    stat.summary(static_cast<std::uint8_t>(h.level), h.message);
    for (const auto& [key, value] : h.values) stat.add(key, value);
  }

  bool onAssignJob(rossini_msgs::AssignJob::Request& req, rossini_msgs::AssignJob::Response& res) {
    try {
      const Job job = loadJob(req.job_file);
      TaskAssigner::Options o;
      o.levels = req.levels;
      if (req.time_limit > 0.0) o.time_limit = req.time_limit;
      const Assignment a = TaskAssigner().assign(job, o);
      res.success = a.ok();
      res.status = toString(a.status);
      res.message = a.message;
      res.schedule = toMsg(job.name, a.levels, a.objective, a.cycle_time);
      for (std::size_t m = 0; m < job.metrics.size() && m < a.job_quality.size(); ++m) {
        res.metric_names.push_back(job.metrics[m].name);
        res.metric_values.push_back(a.job_quality[m]);
      }
      res.solve_time = a.solve_ms / 1000.0;
    } catch (const std::exception& e) {
      res.success = false;
      res.status = "error";
      res.message = e.what();
    }
    return true;
  }

  rossini_msgs::Schedule toMsg(const std::string& job, const std::vector<AssignmentLevel>& levels, double objective,
                               double cycle_time) const {
    rossini_msgs::Schedule s;
    s.header.stamp = ros::Time::now();
    s.job = job;
    s.objective = objective;
    s.cycle_time = cycle_time;
    for (const auto& l : levels) {
      rossini_msgs::ScheduleLevel m;
      m.human_tasks = l.human;
      m.robot_tasks = l.robot;
      m.cycle_time = l.cycle_time;
      s.levels.push_back(m);
    }
    return s;
  }

  void publishSchedule() {
    auto msg = boost::make_shared<rossini_msgs::Schedule>(
        toMsg(scheduler_->job().name, scheduler_->remainingSchedule(), assignment_.objective, assignment_.cycle_time));
    schedule_pub_.publish(msg);
  }

  void publishEvent(const std::string& task, Agent agent, std::uint8_t event, std::uint8_t error,
                    const std::string& detail) {
    events_.publish(scheduler_ ? scheduler_->job().name : "", task, agent == Agent::Human, event, error, detail);
  }

  void finishJob(bool completed) {
    const Job& job = scheduler_->job();
    const RunKpis k = computeKpis(assignment_, scheduler_->record());
    std::vector<ExecutedHumanTask> human;
    for (const auto& e : scheduler_->record())
      if (e.agent == Agent::Human && e.success) human.push_back({e.task, e.end - e.start});
    Job with_shift = job;
    shift_ = updateShiftState(with_shift, human, k.makespan);  // updateJQ (Alg. 1 line 25)
    std::vector<double> quality;
    for (const auto& s : shift_) quality.push_back(s.K0);
    std::string record_path;
    if (!params_.output_dir.empty()) {
      record_path = params_.output_dir + "/" + job.name + "_" + params_.scheduler + ".yaml";
      try {
        writeRunRecord(record_path, job, assignment_, params_.scheduler, scheduler_->record(), scheduler_->events(),
                       quality);
      } catch (const std::exception& e) {
        ROS_ERROR("scheduler: %s", e.what());
        record_path.clear();
      }
    }
    std::ostringstream detail;
    detail << (completed ? "completed" : "aborted") << " makespan=" << k.makespan << " record=" << record_path;
    publishEvent("", Agent::Robot, Event::JOB_FINISHED, 0, detail.str());
    ROS_INFO("scheduler: job '%s' %s: makespan %.1f s (nominal %.1f s), idle human %.1f s robot %.1f s",
             job.name.c_str(), completed ? "done" : "aborted", k.makespan, assignment_.cycle_time, k.human_idle,
             k.robot_idle);
    scheduler_.reset();
    human_task_.clear();
    if (!completed || ++job_index_ >= jobs_.size()) done_ = true;
    persist();
    if (done_ && params_.shutdown_when_done) ros::shutdown();
  }

  ros::NodeHandle nh_;
  Params params_;
  SchedulerVariant variant_;
  std::vector<Job> jobs_;
  std::vector<MetricState> shift_;
  std::size_t job_index_ = 0;
  Assignment assignment_;
  std::unique_ptr<DynamicScheduler> scheduler_;
  ros::Time t0_;
  bool done_ = false;
  std::string run_id_;         ///< the launch's /run_id (checkpoints of other launches are not resumed)
  std::string robot_request_;  ///< request id of the robot task in flight
  std::uint64_t requests_sent_ = 0;
  bool resume_pending_ = false;  ///< resumed from the state file; finishResume() at the first tick
  std::string written_;          ///< the checkpoint text last written
  rossini_msgs::HumanState::ConstPtr last_state_;
  TaskEventPublisher events_;
  HumanTaskPublisher human_task_;
  RobotTaskClient robot_;
  ros::Publisher schedule_pub_;
  ros::Subscriber command_sub_, state_sub_;
  rossini_core::RateLimiter command_limit_;
  ros::ServiceServer assign_srv_;
  ros::Timer timer_;
  std::string stopped_;  ///< why the shift stopped early ("" when it did not)
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::WallTimer diagnostics_timer_;
};

}  // namespace
}  // namespace rossini_cognitive

int main(int argc, char** argv) {
  return rossini_ros::spinNode<rossini_cognitive::SchedulerNode>(argc, argv, "scheduler");
}
