#include "rossini_ros/task_status.h"

#include "rossini_ros/topics.h"

namespace rossini_ros {

TaskStatusService::TaskStatusService(ros::NodeHandle& nh)
    : server_(nh.advertiseService(topics::kTaskStatusService, &TaskStatusService::serve, this)) {
  status_.state = rossini_msgs::TaskStatus::Response::NONE;
}

void TaskStatusService::started(const rossini_msgs::ExecuteTaskGoal& goal) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = rossini_msgs::TaskStatus::Response();
  status_.state = rossini_msgs::TaskStatus::Response::ACTIVE;
  status_.task_id = goal.task_id;
  status_.request_id = goal.request_id;
  status_.accepted = ros::Time::now();
}

void TaskStatusService::finished(const rossini_msgs::ExecuteTaskResult& result) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_.state = rossini_msgs::TaskStatus::Response::FINISHED;
  status_.error = result.error;
  status_.reason = result.reason;
  status_.duration = result.duration;
}

rossini_msgs::TaskStatus::Response TaskStatusService::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

bool TaskStatusService::serve(rossini_msgs::TaskStatus::Request&, rossini_msgs::TaskStatus::Response& res) {
  res = status();
  return true;
}

}  // namespace rossini_ros
