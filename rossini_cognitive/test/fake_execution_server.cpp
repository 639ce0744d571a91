// Test fixture standing in for the execution layer until it exists: an ExecuteTask action server that
// "executes" a task in its nominal robot time t_R (from the job file) times ~slowdown, in sim time, and
// fails the tasks listed in ~fail_tasks the given number of times (NO_PLAN after ~failure_time). Without
// ~job every task takes ~default_duration.
#include "rossini_cognitive/job.h"

#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>
#include <rossini_msgs/ExecuteTaskAction.h>
#include <rossini_ros/task_status.h>
#include <rossini_ros/topics.h>

#include <map>

using Server = actionlib::SimpleActionServer<rossini_msgs::ExecuteTaskAction>;

int main(int argc, char** argv) {
  ros::init(argc, argv, "fake_execution_server");
  ros::NodeHandle nh, pnh("~");
  std::string job_file;
  pnh.param("job", job_file, job_file);  // optional: robot times t_R; other tasks take ~default_duration
  rossini_cognitive::Job job;
  if (!job_file.empty()) job = rossini_cognitive::loadJob(job_file);
  double slowdown = 1.0, failure_time = 3.0, homing_time = 5.0, default_duration = 3.0;
  pnh.param("default_duration", default_duration, default_duration);
  pnh.param("slowdown", slowdown, slowdown);
  pnh.param("failure_time", failure_time, failure_time);
  pnh.param("homing_time", homing_time, homing_time);
  std::map<std::string, int> failures;
  XmlRpc::XmlRpcValue v;
  if (pnh.getParam("fail_tasks", v))
    for (auto& kv : v) failures[kv.first] = int(kv.second);

  rossini_ros::TaskStatusService status(nh);  // what a restarted scheduler asks, as of the real execution layer
  // An execute callback: actionlib runs one goal at a time in its own thread (a new goal preempts it).
  Server* server_ptr = nullptr;
  Server server(
      nh, rossini_ros::topics::kExecuteTaskAction,
      [&](const rossini_msgs::ExecuteTaskGoalConstPtr& goal) {
        status.started(*goal);
        Server* const real = server_ptr;
        struct Reporting {  // every result also goes to the task status service
          Server& server;
          rossini_ros::TaskStatusService& status;
          void setAborted(const rossini_msgs::ExecuteTaskResult& r, const std::string& why) {
            status.finished(r);
            server.setAborted(r, why);
          }
          void setPreempted(const rossini_msgs::ExecuteTaskResult& r, const std::string& why) {
            status.finished(r);
            server.setPreempted(r, why);
          }
          void setSucceeded(const rossini_msgs::ExecuteTaskResult& r) {
            status.finished(r);
            server.setSucceeded(r);
          }
          bool isPreemptRequested() { return server.isPreemptRequested(); }
        } srv{*real, status};
        rossini_msgs::ExecuteTaskResult r;
        double duration = homing_time;
        bool fail = false;
        if (goal->task_id != "home") {
          if (job_file.empty()) {
            duration = default_duration * slowdown;
          } else {
            try {
              duration = job.tasks[job.taskIndex(goal->task_id)].robot.time * slowdown;
            } catch (const std::out_of_range& e) {
              r.error = rossini_msgs::ExecuteTaskResult::UNKNOWN_TASK;
              r.reason = e.what();
              srv.setAborted(r, r.reason);
              return;
            }
          }
          if (failures[goal->task_id] > 0) {
            --failures[goal->task_id];
            fail = true;
            duration = failure_time;
          }
        }
        const ros::Time start = ros::Time::now();
        ros::Rate rate(50.0);
        while (ros::ok() && (ros::Time::now() - start).toSec() < duration) {
          if (srv.isPreemptRequested()) {
            r.error = rossini_msgs::ExecuteTaskResult::PREEMPTED;
            r.reason = "preempted";
            srv.setPreempted(r, r.reason);
            return;
          }
          rate.sleep();
        }
        r.duration = (ros::Time::now() - start).toSec();
        if (fail) {
          r.error = rossini_msgs::ExecuteTaskResult::NO_PLAN;
          r.reason = "scripted planner failure";
          srv.setAborted(r, r.reason);
        } else {
          r.error = rossini_msgs::ExecuteTaskResult::SUCCESS;
          srv.setSucceeded(r);
        }
      },
      false);
  server_ptr = &server;
  server.start();
  ros::spin();
  return 0;
}
