/// @file task_status.h
/// The execution side of topics::kTaskStatusService: an ExecuteTask action server records the goal it takes
/// and the result it ends it with; the service answers with the latest (issue 21 item 3: a scheduler that
/// restarted during a robot task asks what became of it instead of sending it again).
#pragma once

#include <ros/ros.h>
#include <rossini_msgs/ExecuteTaskAction.h>
#include <rossini_msgs/TaskStatus.h>

#include <mutex>

namespace rossini_ros {

class TaskStatusService {
 public:
  /// Advertises topics::kTaskStatusService on `nh`.
  explicit TaskStatusService(ros::NodeHandle& nh);
  /// The server took `goal` (at ros::Time::now()): the service reports it ACTIVE.
  void started(const rossini_msgs::ExecuteTaskGoal& goal);
  /// The current goal ended with `result` (any outcome): the service reports it FINISHED.
  void finished(const rossini_msgs::ExecuteTaskResult& result);
  /// What the service answers now.
  rossini_msgs::TaskStatus::Response status() const;

 private:
  bool serve(rossini_msgs::TaskStatus::Request& req, rossini_msgs::TaskStatus::Response& res);

  mutable std::mutex mutex_;  ///< the action thread writes, the service thread reads
  rossini_msgs::TaskStatus::Response status_;
  ros::ServiceServer server_;
};

}  // namespace rossini_ros
