#include "rossini_cognitive/ros_interface.h"

#include <rossini_msgs/TaskEvent.h>
#include <rossini_msgs/TaskStatus.h>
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
    : who_(std::move(who)),
      client_(std::make_unique<Client>(nh, topics::kExecuteTaskAction, false)),
      status_client_(nh.serviceClient<rossini_msgs::TaskStatus>(topics::kTaskStatusService)) {}

bool RobotTaskClient::connected() const { return client_->isServerConnected(); }

bool RobotTaskClient::ready() {
  if (!client_->isServerConnected()) {
    ROS_WARN_THROTTLE(5.0, "%s: waiting for the execution layer's action server %s", who_.c_str(),
                      ros::names::resolve(topics::kExecuteTaskAction).c_str());
    if (active_) server_lost_ = true;
    return false;
  }
  if (server_lost_) {
    server_lost_ = false;
    if (!attached_ && !started_) {
      // The goal was still pending: the server that went away never started it (a goal sent in the moment
      // between the result of an unloaded execution layer and its disconnection). Not an attempt: send it
      // to the server that is back.
      ROS_WARN("%s: robot task %s was never started by the execution layer that went away: sending it again",
               who_.c_str(), task_.c_str());
      sendGoal();
      return true;
    }
    ROS_ERROR("%s: the execution layer went away during robot task %s; counting the task as failed", who_.c_str(),
              task_.c_str());
    finish({false, 0, "the execution layer disconnected"});
  }
  if (attached_) pollAttached();
  return true;
}

void RobotTaskClient::attach(const std::string& task, const std::string& request_id, Callback done) {
  active_ = true;
  attached_ = true;
  task_ = task;
  request_id_ = request_id;
  done_ = std::move(done);
  ++generation_;
  last_poll_ = ros::WallTime();
  ROS_INFO("%s: robot task %s (request %s) was running before the restart: asking the execution layer", who_.c_str(),
           task.c_str(), request_id.c_str());
}

void RobotTaskClient::pollAttached() {
  const ros::WallTime now = ros::WallTime::now();
  if (!last_poll_.isZero() && (now - last_poll_).toSec() < 0.2) return;
  last_poll_ = now;
  rossini_msgs::TaskStatus status;
  if (!status_client_.call(status)) {
    if (ros::service::exists(topics::kTaskStatusService, false)) return;  // a call that failed: ask again
    finish({false, 0,
            "the execution layer has no " + status_client_.getService() + " service: robot task " + task_ +
                " sent before the restart is counted as failed"});
    return;
  }
  using Response = rossini_msgs::TaskStatus::Response;
  if (status.response.state == Response::NONE || status.response.request_id != request_id_) {
    finish({false, 0,
            "robot task " + task_ + " (request " + request_id_ +
                ") is not the execution layer's latest goal (lost across the restart): counted as failed"});
    return;
  }
  if (status.response.state == Response::ACTIVE) return;
  Result r;
  r.success = status.response.error == rossini_msgs::ExecuteTaskResult::SUCCESS;
  r.error = status.response.error;
  r.reason = status.response.reason;
  ROS_INFO("%s: robot task %s (request %s) ended while this node was down: %s", who_.c_str(), task_.c_str(),
           request_id_.c_str(), r.success ? "succeeded" : r.reason.c_str());
  finish(r);
}

bool RobotTaskClient::send(const std::string& task, const std::vector<std::string>& avoid_areas, Callback done,
                           const std::string& request_id) {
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
  goal_ = rossini_msgs::ExecuteTaskGoal();
  goal_.task_id = task;
  goal_.avoid_areas = avoid_areas;
  goal_.request_id = request_id;
  active_ = true;
  task_ = task;
  done_ = std::move(done);
  sendGoal();
  return true;
}

void RobotTaskClient::sendGoal() {
  started_ = false;
  const std::uint64_t generation = ++generation_;
  client_->sendGoal(
      goal_,
      [this, generation](const actionlib::SimpleClientGoalState& state,
                         const rossini_msgs::ExecuteTaskResultConstPtr& r) {
        if (generation != generation_ || !active_) return;  // a cancelled or superseded goal's late result
        Result result;
        result.success = state == actionlib::SimpleClientGoalState::SUCCEEDED && r &&
                         r->error == rossini_msgs::ExecuteTaskResult::SUCCESS;
        result.error = r ? r->error : 0;
        result.reason = r ? r->reason : state.toString();
        finish(result);
      },
      [this, generation]() {
        if (generation == generation_) started_ = true;
      });
}

void RobotTaskClient::cancel() {
  if (!active_) return;
  ++generation_;
  active_ = false;
  server_lost_ = false;
  if (attached_)
    client_->cancelAllGoals();
  else
    client_->cancelGoal();
  attached_ = false;
}

void RobotTaskClient::finish(const Result& result) {
  active_ = false;
  attached_ = false;
  ++generation_;
  Callback done = std::move(done_);
  done_ = nullptr;
  if (done) done(task_, result);
}

}  // namespace rossini_cognitive
