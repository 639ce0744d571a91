#include "rossini_cognitive/ros_interface.h"

#include <rossini_msgs/TaskEvent.h>
#include <rossini_ros/topics.h>
#include <std_msgs/String.h>

namespace rossini_cognitive {

namespace topics = rossini_ros::topics;

TaskEventPublisher::TaskEventPublisher(ros::NodeHandle& nh)
    : pub_(nh.advertise<rossini_msgs::TaskEvent>(topics::kTaskEvents, 50)) {}

void TaskEventPublisher::publish(const std::string& job, const std::string& task, bool human, std::uint8_t event,
                                 std::uint8_t error, const std::string& detail) const {
  auto e = boost::make_shared<rossini_msgs::TaskEvent>();
  e->header.stamp = ros::Time::now();
  e->job = job;
  e->task_id = task;
  e->agent = human ? rossini_msgs::TaskEvent::AGENT_HUMAN : rossini_msgs::TaskEvent::AGENT_ROBOT;
  e->event = event;
  e->error = error;
  e->detail = detail;
  pub_.publish(e);
}

HumanTaskPublisher::HumanTaskPublisher(ros::NodeHandle& nh)
    : pub_(nh.advertise<std_msgs::String>(topics::kHumanTask, 1, true)) {}

void HumanTaskPublisher::publish(const std::string& task) const {
  auto m = boost::make_shared<std_msgs::String>();
  m->data = task;
  pub_.publish(m);
}

RobotTaskClient::RobotTaskClient(ros::NodeHandle& nh, std::string who)
    : who_(std::move(who)), client_(std::make_unique<Client>(nh, topics::kExecuteTaskAction, false)) {}

bool RobotTaskClient::ready() {
  if (!client_->isServerConnected()) {
    ROS_WARN_THROTTLE(5.0, "%s: waiting for the execution layer's action server %s", who_.c_str(),
                      topics::kExecuteTaskAction.c_str());
    if (active_) server_lost_ = true;
    return false;
  }
  if (server_lost_) {
    server_lost_ = false;
    ROS_ERROR("%s: the execution layer went away during robot task %s; counting the task as failed", who_.c_str(),
              task_.c_str());
    finish({false, 0, "the execution layer disconnected"});
  }
  return true;
}

bool RobotTaskClient::send(const std::string& task, const std::vector<std::string>& avoid_areas, Callback done) {
  if (active_) {
    ROS_ERROR("%s: robot task %s refused: task %s is still running (one robot task at a time)", who_.c_str(),
              task.c_str(), task_.c_str());
    return false;
  }
  if (!client_->isServerConnected()) {
    ROS_ERROR("%s: robot task %s refused: the execution layer's action server is not connected", who_.c_str(),
              task.c_str());
    return false;
  }
  rossini_msgs::ExecuteTaskGoal goal;
  goal.task_id = task;
  goal.avoid_areas = avoid_areas;
  active_ = true;
  task_ = task;
  done_ = std::move(done);
  const std::uint64_t generation = ++generation_;
  client_->sendGoal(goal, [this, generation](const actionlib::SimpleClientGoalState& state,
                                             const rossini_msgs::ExecuteTaskResultConstPtr& r) {
    if (generation != generation_ || !active_) return;  // a cancelled or superseded goal's late result
    Result result;
    result.success = state == actionlib::SimpleClientGoalState::SUCCEEDED && r &&
                     r->error == rossini_msgs::ExecuteTaskResult::SUCCESS;
    result.error = r ? r->error : 0;
    result.reason = r ? r->reason : state.toString();
    finish(result);
  });
  return true;
}

void RobotTaskClient::cancel() {
  if (!active_) return;
  ++generation_;
  active_ = false;
  server_lost_ = false;
  client_->cancelGoal();
}

void RobotTaskClient::finish(const Result& result) {
  active_ = false;
  ++generation_;
  Callback done = std::move(done_);
  done_ = nullptr;
  if (done) done(task_, result);
}

}  // namespace rossini_cognitive
