// andor_scheduler_node: the resilient AND/OR scheduler of chapter 5 behind the cognitive layer's ROS
// interfaces: robot tasks go to the execution layer (ExecuteTask action; a failed result is a failed task
// and gets recovery), the human's task is published on /cognitive/human_task and confirmed with
// HumanCommand DONE, events go to /cognitive/task_events. Actors can be removed or added at run time on
// /cognitive/actor_command; the operator's expertise level is read from and saved to ~skills_file.
#include "rossini_cognitive/andor_scheduler.h"

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <rossini_msgs/ExecuteTaskAction.h>
#include <rossini_msgs/HumanCommand.h>
#include <rossini_msgs/TaskEvent.h>
#include <rossini_ros/topics.h>
#include <std_msgs/String.h>

#include <memory>
#include <sstream>

namespace rossini_cognitive {
namespace {

namespace topics = rossini_ros::topics;
using ExecuteTaskClient = actionlib::SimpleActionClient<rossini_msgs::ExecuteTaskAction>;

struct Params {
  std::string job;
  std::string operator_name = "operator";
  bool robot = true;              ///< a robot actor is present at the start
  std::string robot_name = "robot";
  std::string skills_file;        ///< empty: the operator's level is ~operator_level
  int operator_level = 1;
  int successes_per_level = 10;
  double tick_rate = 20.0;
  bool shutdown_when_done = false;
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
  if (p.operator_level < 0) throw std::runtime_error("parameter ~operator_level must be >= 0");
  if (p.successes_per_level < 1) throw std::runtime_error("parameter ~successes_per_level must be >= 1");
  if (!(p.tick_rate > 0.0)) throw std::runtime_error("parameter ~tick_rate must be > 0");
  return p;
}

class AndOrSchedulerNode {
 public:
  AndOrSchedulerNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), params_(readParameters(pnh)), skills_(params_.successes_per_level) {
    int level = params_.operator_level;
    if (!params_.skills_file.empty()) {
      skills_.load(params_.skills_file);
      level = skills_.level(params_.operator_name);
    }
    std::vector<Actor> actors{{params_.operator_name, ActorKind::Human, level}};
    if (params_.robot) actors.push_back({params_.robot_name, ActorKind::Robot, 0});
    scheduler_ = std::make_unique<AndOrScheduler>(loadAndOrJob(params_.job), actors);
    events_pub_ = nh_.advertise<rossini_msgs::TaskEvent>(topics::kTaskEvents, 50);
    human_task_pub_ = nh_.advertise<std_msgs::String>(topics::kHumanTask, 1, true);
    command_sub_ = nh_.subscribe(topics::kHumanCommand, 10, &AndOrSchedulerNode::onHumanCommand, this);
    actor_sub_ = nh_.subscribe(topics::kActorCommand, 10, &AndOrSchedulerNode::onActorCommand, this);
    // spin_thread = false: the result callbacks run in ros::spin() with the tick, never concurrently with it
    client_ = std::make_unique<ExecuteTaskClient>(nh_, topics::kExecuteTaskAction, false);
    timer_ = nh_.createTimer(ros::Duration(1.0 / params_.tick_rate), &AndOrSchedulerNode::tick, this);
    ROS_INFO("andor_scheduler: job '%s', operator %s at level %d, robot %s", scheduler_->graph().name.c_str(),
             params_.operator_name.c_str(), level, params_.robot ? "present" : "absent");
  }

 private:
  void tick(const ros::TimerEvent&) {
    if (done_ || ros::Time::now().isZero()) return;
    if (hasRobot() && !client_->isServerConnected()) {
      ROS_WARN_THROTTLE(5.0, "andor_scheduler: waiting for the execution layer's action server %s", topics::kExecuteTaskAction.c_str());
      return;
    }
    const std::size_t logged = scheduler_->log().size();
    for (const auto& a : scheduler_->step()) {
      const AndOrTask& t = scheduler_->graph().task(a.task);
      publishEvent(a.task, t.actor, rossini_msgs::TaskEvent::STARTED, "assigned to " + a.actor);
      if (t.actor == ActorKind::Robot) sendRobotTask(a.task);
      else {
        std_msgs::String m;
        m.data = a.task;
        human_task_pub_.publish(m);
        human_task_ = a.task;
      }
    }
    for (std::size_t k = logged; k < scheduler_->log().size(); ++k) ROS_INFO("andor_scheduler: %s", scheduler_->log()[k].c_str());
    if (scheduler_->finished()) finish(true);
    else if (scheduler_->stuck()) finish(false);
  }

  bool hasRobot() const { return robot_present_; }

  void sendRobotTask(const std::string& task) {
    rossini_msgs::ExecuteTaskGoal goal;
    goal.task_id = task;
    client_->sendGoal(goal, [this, task](const actionlib::SimpleClientGoalState& state, const rossini_msgs::ExecuteTaskResultConstPtr& r) {
      if (!scheduler_->running().count(task)) return;  // the robot was removed meanwhile
      const bool ok = state == actionlib::SimpleClientGoalState::SUCCEEDED && r && r->error == rossini_msgs::ExecuteTaskResult::SUCCESS;
      publishEvent(task, ActorKind::Robot, ok ? rossini_msgs::TaskEvent::SUCCEEDED : rossini_msgs::TaskEvent::FAILED,
                   r ? r->reason : state.toString());
      scheduler_->taskResult(task, ok ? AndOrScheduler::Result::Executed : AndOrScheduler::Result::Failed);
    });
  }

  void onHumanCommand(const rossini_msgs::HumanCommand& c) {
    if (c.command != rossini_msgs::HumanCommand::DONE) {
      publishEvent(c.task_id, ActorKind::Human, rossini_msgs::TaskEvent::REFUSED,
                   "the AND/OR scheduler chooses paths itself; only 'done' is accepted");
      return;
    }
    const std::string task = c.task_id.empty() ? human_task_ : c.task_id;
    if (task.empty() || !scheduler_->running().count(task) || scheduler_->graph().task(task).actor != ActorKind::Human) {
      publishEvent(c.task_id, ActorKind::Human, rossini_msgs::TaskEvent::REFUSED, "task '" + task + "' is not the human's current task");
      return;
    }
    scheduler_->taskResult(task, AndOrScheduler::Result::Executed);
    human_executed_.push_back(task);
    publishEvent(task, ActorKind::Human, rossini_msgs::TaskEvent::SUCCEEDED, "");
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
        if (task && name == params_.robot_name) client_->cancelGoal();
        ROS_WARN("andor_scheduler: actor %s removed%s", name.c_str(), task ? (", task " + *task + " returned").c_str() : "");
      } else if (verb == "add") {
        const ActorKind k = actorKindFromString(kind);
        scheduler_->addActor({name, k, k == ActorKind::Human ? level : 0});
        if (k == ActorKind::Robot) robot_present_ = true;
      } else {
        throw std::invalid_argument("unknown actor command '" + m.data + "' (remove NAME | add NAME human|robot [LEVEL])");
      }
    } catch (const std::exception& e) {
      ROS_ERROR("andor_scheduler: %s", e.what());
      publishEvent("", ActorKind::Human, rossini_msgs::TaskEvent::REFUSED, e.what());
    }
  }

  void finish(bool completed) {
    done_ = true;
    if (completed && !params_.skills_file.empty()) {
      bool rose = false;
      for (const auto& t : human_executed_) rose |= skills_.recordSuccess(params_.operator_name, scheduler_->graph().task(t).level);
      try {
        skills_.save(params_.skills_file);
      } catch (const std::exception& e) {
        ROS_ERROR("andor_scheduler: %s", e.what());
      }
      if (rose) ROS_INFO("andor_scheduler: %s is now at level %d", params_.operator_name.c_str(), skills_.level(params_.operator_name));
    }
    std::ostringstream executed;
    for (const auto& t : scheduler_->done()) executed << t << ",";
    publishEvent("", ActorKind::Robot, rossini_msgs::TaskEvent::JOB_FINISHED,
                 std::string(completed ? "completed" : "stuck") + " executed=" + executed.str());
    ROS_INFO("andor_scheduler: job %s", completed ? "completed" : "cannot progress (no actor can take any remaining task)");
    std_msgs::String none;
    human_task_pub_.publish(none);
    if (params_.shutdown_when_done) ros::shutdown();
  }

  void publishEvent(const std::string& task, ActorKind actor, std::uint8_t event, const std::string& detail) {
    auto e = boost::make_shared<rossini_msgs::TaskEvent>();
    e->header.stamp = ros::Time::now();
    e->job = scheduler_->graph().name;
    e->task_id = task;
    e->agent = actor == ActorKind::Human ? rossini_msgs::TaskEvent::AGENT_HUMAN : rossini_msgs::TaskEvent::AGENT_ROBOT;
    e->event = event;
    e->detail = detail;
    events_pub_.publish(e);
  }

  ros::NodeHandle nh_;
  Params params_;
  HumanSkills skills_;
  std::unique_ptr<AndOrScheduler> scheduler_;
  bool robot_present_ = params_.robot;
  bool done_ = false;
  std::string human_task_;
  std::vector<std::string> human_executed_;
  ros::Publisher events_pub_, human_task_pub_;
  ros::Subscriber command_sub_, actor_sub_;
  std::unique_ptr<ExecuteTaskClient> client_;
  ros::Timer timer_;
};

}  // namespace
}  // namespace rossini_cognitive

int main(int argc, char** argv) {
  ros::init(argc, argv, "andor_scheduler");
  ros::NodeHandle nh, pnh("~");
  try {
    rossini_cognitive::AndOrSchedulerNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("andor_scheduler: %s", e.what());
    return 1;
  }
  return 0;
}
