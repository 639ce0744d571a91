/// @file ros_interface.h
/// The ROS side shared by the cognitive layer's scheduler nodes (scheduler_node, andor_scheduler_node):
/// task events, the human's current task, and robot tasks sent to the execution layer with the guards a
/// scheduler needs. Topic and action names come from rossini_ros/topics.h.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <rossini_msgs/ExecuteTaskAction.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rossini_cognitive {

/// /cognitive/task_events (rossini_msgs/TaskEvent), stamped with ros::Time::now().
class TaskEventPublisher {
 public:
  explicit TaskEventPublisher(ros::NodeHandle& nh);
  /// `event` and `error` are TaskEvent / ExecuteTaskResult codes; `human` selects AGENT_HUMAN.
  void publish(const std::string& job, const std::string& task, bool human, std::uint8_t event, std::uint8_t error = 0,
               const std::string& detail = {}) const;
  /// Current subscribers of /cognitive/task_events (a job can wait for its listeners before it starts).
  std::uint32_t subscribers() const { return pub_.getNumSubscribers(); }

 private:
  ros::Publisher pub_;
};

/// /cognitive/human_task (latched std_msgs/String): the task the human must do now; "" for none.
class HumanTaskPublisher {
 public:
  explicit HumanTaskPublisher(ros::NodeHandle& nh);
  void publish(const std::string& task) const;
  void clear() const { publish(""); }

 private:
  ros::Publisher pub_;
};

/// The execution layer's ExecuteTask action, one robot task at a time, with three guards:
///  - ready() is false until the action server is connected (a goal sent before discovery is lost);
///  - a server that disconnects during a goal it had started ends that goal as failed (reported by ready(),
///    once); a goal it had not started yet (still pending) is sent again to the server that comes back;
///  - the result of a cancelled (or superseded) goal is dropped: only the current goal reports.
/// After a restart, attach() takes over a goal an earlier process sent: its outcome comes from the execution
/// layer's task status service (topics::kTaskStatusService), asked from ready().
/// Results arrive through ros::spin (no spin thread), never concurrently with the node's timers.
class RobotTaskClient {
 public:
  struct Result {
    bool success = false;
    std::uint8_t error = 0;  ///< ExecuteTaskResult code (0 when the server sent none)
    std::string reason;
  };
  using Callback = std::function<void(const std::string& task, const Result& result)>;

  /// `who` prefixes the log lines (the node's name).
  RobotTaskClient(ros::NodeHandle& nh, std::string who);

  /// True when the action server is connected. A goal whose server went away is reported failed here.
  bool ready();
  /// Whether the action server is connected, and nothing else (for the diagnostics).
  bool connected() const;
  /// Sends the task; `done` is called once with its result. Refused (returns false, logs) while a goal is
  /// active or the server is not connected. `request_id` goes with the goal (the task status service
  /// reports it).
  bool send(const std::string& task, const std::vector<std::string>& avoid_areas, Callback done,
            const std::string& request_id = {});
  /// Takes over robot task `task` that an earlier process of this node sent as `request_id`. From then on
  /// ready() asks the task status service (at most every 0.2 s of wall time): while that goal is ACTIVE
  /// nothing happens; FINISHED calls `done` with its result; a different or no latest goal (it was lost, or
  /// the execution layer restarted), or no such service, calls `done` with a failure saying so.
  void attach(const std::string& task, const std::string& request_id, Callback done);
  /// Cancels the current goal (the execution layer brings the robot to a safe stop); it will not report. An
  /// attached goal is cancelled through actionlib's cancel-all (this client never had its handle).
  void cancel();
  bool active() const { return active_; }
  /// The server accepted the current goal (actionlib reported it ACTIVE).
  bool started() const { return active_ && started_; }
  const std::string& task() const { return task_; }

 private:
  void finish(const Result& result);
  /// Sends goal_ as a new generation; its active callback sets started_.
  void sendGoal();
  /// An attached goal: asks the task status service and finishes the goal when it has ended.
  void pollAttached();

  using Client = actionlib::SimpleActionClient<rossini_msgs::ExecuteTaskAction>;
  std::string who_;
  std::unique_ptr<Client> client_;
  bool active_ = false;
  bool server_lost_ = false;
  bool started_ = false;                ///< the server accepted the current goal (actionlib ACTIVE was seen)
  rossini_msgs::ExecuteTaskGoal goal_;  ///< the current goal as sent (sent again if its server never started it)
  std::uint64_t generation_ = 0;        ///< of the current goal; results of older goals are dropped
  std::string task_;
  Callback done_;
  bool attached_ = false;  ///< the current goal was sent by an earlier process (attach())
  std::string request_id_;
  ros::ServiceClient status_client_;
  ros::WallTime last_poll_;
};

}  // namespace rossini_cognitive
