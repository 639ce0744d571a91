// andor_scheduler_node: the resilient AND/OR scheduler of chapter 5 behind the cognitive layer's ROS
// interfaces: robot tasks go to the execution layer (ExecuteTask action; a failed result is a failed task
// and gets recovery), the human's task is published on /cognitive/human_task and confirmed with
// HumanCommand DONE, events go to /cognitive/task_events. Actors can be removed or added at run time on
// /cognitive/actor_command; the operator's expertise level is read from and saved to ~skills_file. Its health goes
// to /diagnostics once a wall second (scheduler_health.h: an error without the execution layer while a robot takes
// tasks, or when the job cannot progress).
#include "rossini_cognitive/andor_scheduler.h"
#include "rossini_cognitive/ros_interface.h"
#include "rossini_cognitive/scheduler_health.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <rossini_msgs/HumanCommand.h>
#include <rossini_msgs/TaskEvent.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/topics.h>
#include <std_msgs/String.h>

#include <memory>
#include <sstream>

namespace rossini_cognitive {
namespace {

namespace topics = rossini_ros::topics;
using Event = rossini_msgs::TaskEvent;

struct Params {
  std::string job;
  std::string operator_name = "operator";
  bool robot = true;  ///< a robot actor is present at the start
  std::string robot_name = "robot";
  std::string skills_file;  ///< empty: the operator's level is ~operator_level
  int operator_level = 1;
  int successes_per_level = 10;
  double tick_rate = 20.0;
  bool shutdown_when_done = false;
  /// The job starts only when /cognitive/task_events has this many subscribers and (if > 0) the operator's
  /// HumanCommand publisher (HMI, human_agent) is connected: a listener that must see the whole job (a run
  /// recorder, a test) is not raced by a job that ends within a second of sim time, and the operator's first
  /// "done" is not sent before its connection to this node exists (ROS 1 drops it then).
  int wait_for_event_subscribers = 0;
};

Params readParameters(const ros::NodeHandle& pnh) {
  Params p;
  if (!pnh.getParam("job", p.job)) throw std::runtime_error("required parameter ~job (an AND/OR job file) is missing");
  pnh.param("operator", p.operator_name, p.operator_name);
  pnh.param("robot", p.robot, p.robot);
  pnh.param("robot_name", p.robot_name, p.robot_name);
  pnh.param("skills_file", p.skills_file, p.skills_file);
  pnh.param("operator_level", p.operator_level, p.operator_level);
  pnh.param("successes_per_level", p.successes_per_level, p.successes_per_level);
  pnh.param("tick_rate", p.tick_rate, p.tick_rate);
  pnh.param("shutdown_when_done", p.shutdown_when_done, p.shutdown_when_done);
  pnh.param("wait_for_event_subscribers", p.wait_for_event_subscribers, p.wait_for_event_subscribers);
  if (p.operator_level < 0) throw std::runtime_error("parameter ~operator_level must be >= 0");
  if (p.successes_per_level < 1) throw std::runtime_error("parameter ~successes_per_level must be >= 1");
  if (!(p.tick_rate > 0.0)) throw std::runtime_error("parameter ~tick_rate must be > 0");
  if (p.wait_for_event_subscribers < 0) throw std::runtime_error("parameter ~wait_for_event_subscribers must be >= 0");
  return p;
}

class AndOrSchedulerNode {
 public:
  AndOrSchedulerNode(ros::NodeHandle nh, ros::NodeHandle pnh)
      : nh_(nh),
        params_(readParameters(pnh)),
        skills_(params_.successes_per_level),
        events_(nh_),
        human_task_pub_(nh_),
        robot_client_(nh_, "andor_scheduler") {
    int level = params_.operator_level;
    if (!params_.skills_file.empty()) {
      skills_.load(params_.skills_file);
      level = skills_.level(params_.operator_name);
    }
    std::vector<Actor> actors{{params_.operator_name, ActorKind::Human, level}};
    if (params_.robot) actors.push_back({params_.robot_name, ActorKind::Robot, 0});
    scheduler_ = std::make_unique<AndOrScheduler>(loadAndOrJob(params_.job), actors);
    command_sub_ = nh_.subscribe(topics::kHumanCommand, 10, &AndOrSchedulerNode::onHumanCommand, this);
    actor_sub_ = nh_.subscribe(topics::kActorCommand, 10, &AndOrSchedulerNode::onActorCommand, this);
    timer_ = nh_.createTimer(ros::Duration(1.0 / params_.tick_rate), &AndOrSchedulerNode::tick, this);
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh_, pnh, ros::this_node::getName());
    updater_->setHardwareID("none");
    updater_->add("andor_scheduler", this, &AndOrSchedulerNode::diagnose);
    // Wall time: without /clock the diagnostics must still say so.
    diagnostics_timer_ =
        nh_.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { updater_->force_update(); });
    ROS_INFO("andor_scheduler: job '%s', operator %s at level %d, robot %s", scheduler_->graph().name.c_str(),
             params_.operator_name.c_str(), level, params_.robot ? "present" : "absent");
  }

 private:
  void tick(const ros::TimerEvent&) {
    if (done_ || ros::Time::now().isZero()) return;
    if (hasRobot() && !robot_client_.ready()) return;
    if (!started_) {
      if (events_.subscribers() < static_cast<std::uint32_t>(params_.wait_for_event_subscribers)) {
        ROS_INFO_THROTTLE(5.0, "andor_scheduler: waiting for %d subscriber(s) of %s before the job starts",
                          params_.wait_for_event_subscribers, ros::names::resolve(topics::kTaskEvents).c_str());
        return;
      }
      if (params_.wait_for_event_subscribers > 0 && command_sub_.getNumPublishers() == 0) {
        ROS_INFO_THROTTLE(5.0, "andor_scheduler: waiting for the operator's publisher on %s before the job starts",
                          command_sub_.getTopic().c_str());
        return;
      }
      started_ = true;
      t0_ = ros::Time::now();
    }
    const std::size_t logged = scheduler_->log().size();
    for (const auto& a : scheduler_->step()) {
      const AndOrTask& t = scheduler_->graph().task(a.task);
      publishEvent(a.task, t.actor, Event::STARTED, "assigned to " + a.actor);
      if (t.actor == ActorKind::Robot) {
        sendRobotTask(a.task);
      } else {
        human_task_pub_.publish(a.task);
        human_task_ = a.task;
      }
    }
    for (std::size_t k = logged; k < scheduler_->log().size(); ++k)
      ROS_INFO("andor_scheduler: %s", scheduler_->log()[k].c_str());
    if (scheduler_->finished())
      finish(true);
    else if (scheduler_->stuck())
      finish(false);
  }

  bool hasRobot() const { return robot_present_; }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    SchedulerStatusInputs s;
    s.scheduler = "and_or";
    s.jobs = 1;
    s.shift_over = done_;
    s.stopped = stopped_;
    s.execution_connected = robot_client_.connected();
    s.robot_present = hasRobot();
    s.reads_human_state = false;
    s.waiting_for_clock = ros::Time::now().isZero();
    if (started_) {
      s.job = scheduler_->graph().name;
      s.job_time = (ros::Time::now() - t0_).toSec();
      for (const auto& [task, actor] : scheduler_->running())
        if (actor == params_.robot_name) s.robot_task = task;
      if (!human_task_.empty()) s.human_task = human_task_;
    }
    const SchedulerHealth h = schedulerHealth(s);
    stat.summary(static_cast<std::uint8_t>(h.level), h.message);
    for (const auto& [key, value] : h.values) stat.add(key, value);
  }

  void sendRobotTask(const std::string& task) {
    const auto done = [this](const std::string& t, const RobotTaskClient::Result& r) {
      if (!scheduler_->running().count(t)) return;  // the robot was removed meanwhile
      publishEvent(t, ActorKind::Robot, r.success ? Event::SUCCEEDED : Event::FAILED, r.reason, r.error);
      scheduler_->taskResult(t, r.success ? AndOrScheduler::Result::Executed : AndOrScheduler::Result::Failed);
    };
    if (!robot_client_.send(task, {}, done))
      done(task, {false, 0, "the robot task could not be sent to the execution layer"});
  }

  void onHumanCommand(const rossini_msgs::HumanCommand& c) {
    if (c.command != rossini_msgs::HumanCommand::DONE) {
      publishEvent(c.task_id, ActorKind::Human, Event::REFUSED,
                   "the AND/OR scheduler chooses paths itself; only 'done' is accepted");
      return;
    }
    const std::string task = c.task_id.empty() ? human_task_ : c.task_id;
    if (task.empty() || !scheduler_->running().count(task) ||
        scheduler_->graph().task(task).actor != ActorKind::Human) {
      publishEvent(c.task_id, ActorKind::Human, Event::REFUSED, "task '" + task + "' is not the human's current task");
      return;
    }
    scheduler_->taskResult(task, AndOrScheduler::Result::Executed);
    human_executed_.push_back(task);
    publishEvent(task, ActorKind::Human, Event::SUCCEEDED, "");
    if (task == human_task_) human_task_.clear();
  }

  void onActorCommand(const std_msgs::String& m) {
    std::istringstream in(m.data);
    std::string verb, name, kind;
    int level = scheduler_ ? params_.operator_level : 1;
    in >> verb >> name >> kind >> level;
    try {
      if (verb == "remove") {
        const auto task = scheduler_->removeActor(name);
        if (name == params_.robot_name) robot_present_ = false;
        if (task && name == params_.robot_name) robot_client_.cancel();
        ROS_WARN("andor_scheduler: actor %s removed%s", name.c_str(),
                 task ? (", task " + *task + " returned").c_str() : "");
      } else if (verb == "add") {
        const ActorKind k = actorKindFromString(kind);
        if (k == ActorKind::Robot && robot_present_)
          throw std::invalid_argument("actor command '" + m.data +
                                      "' refused: the execution layer drives one robot, and " + params_.robot_name +
                                      " is present");
        scheduler_->addActor({name, k, k == ActorKind::Human ? level : 0});
        if (k == ActorKind::Robot) robot_present_ = true;
      } else {
        throw std::invalid_argument("unknown actor command '" + m.data +
                                    "' (remove NAME | add NAME human|robot [LEVEL])");
      }
    } catch (const std::exception& e) {
      ROS_ERROR("andor_scheduler: %s", e.what());
      publishEvent("", ActorKind::Human, Event::REFUSED, e.what());
    }
  }

  void finish(bool completed) {
    done_ = true;
    if (!completed)
      stopped_ = "job '" + scheduler_->graph().name + "' cannot progress (no actor can take any remaining task)";
    if (completed && !params_.skills_file.empty()) {
      bool rose = false;
      for (const auto& t : human_executed_)
        rose |= skills_.recordSuccess(params_.operator_name, scheduler_->graph().task(t).level);
      try {
        skills_.save(params_.skills_file);
      } catch (const std::exception& e) {
        ROS_ERROR("andor_scheduler: %s", e.what());
      }
      if (rose)
        ROS_INFO("andor_scheduler: %s is now at level %d", params_.operator_name.c_str(),
                 skills_.level(params_.operator_name));
    }
    std::ostringstream executed;
    for (const auto& t : scheduler_->done()) executed << t << ",";
    publishEvent("", ActorKind::Robot, Event::JOB_FINISHED,
                 std::string(completed ? "completed" : "stuck") + " executed=" + executed.str());
    ROS_INFO("andor_scheduler: job %s",
             completed ? "completed" : "cannot progress (no actor can take any remaining task)");
    human_task_pub_.clear();
    if (params_.shutdown_when_done) ros::shutdown();
  }

  void publishEvent(const std::string& task, ActorKind actor, std::uint8_t event, const std::string& detail,
                    std::uint8_t error = 0) {
    events_.publish(scheduler_->graph().name, task, actor == ActorKind::Human, event, error, detail);
  }

  ros::NodeHandle nh_;
  Params params_;
  HumanSkills skills_;
  std::unique_ptr<AndOrScheduler> scheduler_;
  bool robot_present_ = params_.robot;
  bool started_ = false;
  bool done_ = false;
  std::string stopped_;  ///< why the job ended unfinished ("" otherwise), for the diagnostics
  ros::Time t0_;         ///< when the job started
  std::string human_task_;
  std::vector<std::string> human_executed_;
  TaskEventPublisher events_;
  HumanTaskPublisher human_task_pub_;
  RobotTaskClient robot_client_;
  ros::Subscriber command_sub_, actor_sub_;
  ros::Timer timer_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::WallTimer diagnostics_timer_;
};

}  // namespace
}  // namespace rossini_cognitive

int main(int argc, char** argv) {
  return rossini_ros::spinNode<rossini_cognitive::AndOrSchedulerNode>(argc, argv, "andor_scheduler");
}
