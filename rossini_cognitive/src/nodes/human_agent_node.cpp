// human_agent: a simulated operator for demos and tests. It performs the task the scheduler gives it
// (latched std_msgs/String on topics::kHumanTask) for a scripted duration (nominal t_H * slowdown, or a
// per-task override), then reports HumanCommand DONE; it sends scripted reassign/delegate messages at given
// times. With ~publish_progress it also publishes HumanState (completion, t_res = (1 - completion) t_H,
// occupied area), standing in for the perception layer's OE-DTW monitoring.
#include "rossini_cognitive/job.h"

#include <ros/ros.h>
#include <rossini_msgs/HumanCommand.h>
#include <rossini_msgs/HumanState.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/topics.h>
#include <std_msgs/String.h>

#include <map>

namespace {

namespace topics = rossini_ros::topics;

struct ScriptedMessage {
  double time = 0.0;  ///< [s] after the first task starts
  std::uint8_t command = rossini_msgs::HumanCommand::DONE;
  std::string task;
  bool sent = false;
};

struct Params {
  std::string job_file;           ///< optional: nominal times and areas of the tasks
  double default_duration = 5.0;  ///< [s] for tasks not in a job file (e.g. AND/OR jobs)
  double slowdown = 1.0;
  std::map<std::string, double> durations;  ///< [s] per-task overrides
  std::vector<ScriptedMessage> messages;
  bool publish_progress = false;
  double progress_rate = 10.0;  ///< [Hz]
};

Params readParameters(const ros::NodeHandle& pnh) {
  Params p;
  pnh.param("job", p.job_file, p.job_file);
  pnh.param("default_duration", p.default_duration, p.default_duration);
  if (!(p.default_duration > 0.0)) throw std::runtime_error("parameter ~default_duration must be > 0");
  pnh.param("slowdown", p.slowdown, p.slowdown);
  if (!(p.slowdown > 0.0)) throw std::runtime_error("parameter ~slowdown must be > 0");
  XmlRpc::XmlRpcValue v;
  if (pnh.getParam("durations", v)) {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      throw std::runtime_error("parameter ~durations must be a map task -> seconds");
    for (auto& kv : v) {
      const double d = kv.second.getType() == XmlRpc::XmlRpcValue::TypeInt ? double(int(kv.second)) : double(kv.second);
      if (!(d > 0.0)) throw std::runtime_error("parameter ~durations/" + kv.first + " must be > 0");
      p.durations[kv.first] = d;
    }
  }
  if (pnh.getParam("messages", v)) {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) throw std::runtime_error("parameter ~messages must be a list");
    for (int i = 0; i < v.size(); ++i) {
      ScriptedMessage m;
      const std::string where = "parameter ~messages[" + std::to_string(i) + "]";
      if (!v[i].hasMember("time") || !v[i].hasMember("command") || !v[i].hasMember("task"))
        throw std::runtime_error(where + " needs time, command and task");
      m.time =
          v[i]["time"].getType() == XmlRpc::XmlRpcValue::TypeInt ? double(int(v[i]["time"])) : double(v[i]["time"]);
      const std::string c = v[i]["command"];
      if (c == "reassign")
        m.command = rossini_msgs::HumanCommand::REASSIGN;
      else if (c == "delegate")
        m.command = rossini_msgs::HumanCommand::DELEGATE;
      else
        throw std::runtime_error(where + ".command must be reassign or delegate, got '" + c + "'");
      m.task = static_cast<std::string>(v[i]["task"]);
      p.messages.push_back(m);
    }
  }
  pnh.param("publish_progress", p.publish_progress, p.publish_progress);
  pnh.param("progress_rate", p.progress_rate, p.progress_rate);
  return p;
}

class HumanAgent {
 public:
  HumanAgent(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), params_(readParameters(pnh)) {
    if (!params_.job_file.empty()) job_ = rossini_cognitive::loadJob(params_.job_file);
    command_pub_ = nh_.advertise<rossini_msgs::HumanCommand>(topics::kHumanCommand, 10);
    state_pub_ = nh_.advertise<rossini_msgs::HumanState>(topics::kHumanState, 10);
    task_sub_ = nh_.subscribe(topics::kHumanTask, 10, &HumanAgent::onTask, this);
    timer_ = nh_.createTimer(ros::Duration(1.0 / params_.progress_rate), &HumanAgent::tick, this);
  }

 private:
  void onTask(const std_msgs::String& m) {
    if (m.data == task_) return;
    task_ = m.data;
    if (task_.empty()) return;  // told to stop (delegated) or the job is over
    started_ = ros::Time::now();
    if (first_start_.isZero()) first_start_ = started_;
    const auto it = params_.durations.find(task_);
    const double nominal = nominalTime(task_);
    duration_ = it != params_.durations.end() ? it->second : nominal * params_.slowdown;
    ROS_INFO("human_agent: starts task %s (%.1f s, nominal %.1f s)", task_.c_str(), duration_, nominal);
  }

  /// t_H of the job file, or the default duration for tasks it does not know.
  double nominalTime(const std::string& task) const {
    for (const auto& t : job_.tasks)
      if (t.id == task) return t.human.time;
    return params_.default_duration;
  }
  const rossini_cognitive::Task* jobTask(const std::string& task) const {
    for (const auto& t : job_.tasks)
      if (t.id == task) return &t;
    return nullptr;
  }

  void tick(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    if (now.isZero()) return;
    if (!first_start_.isZero()) {
      for (auto& m : params_.messages) {
        if (m.sent || (now - first_start_).toSec() < m.time) continue;
        m.sent = true;
        rossini_msgs::HumanCommand c;
        c.header.stamp = now;
        c.command = m.command;
        c.task_id = m.task;
        command_pub_.publish(c);
        ROS_INFO("human_agent: sends %s %s",
                 m.command == rossini_msgs::HumanCommand::REASSIGN ? "reassign" : "delegate", m.task.c_str());
      }
    }
    const double elapsed = task_.empty() ? 0.0 : (now - started_).toSec();
    if (!task_.empty() && elapsed >= duration_) {
      rossini_msgs::HumanCommand c;
      c.header.stamp = now;
      c.command = rossini_msgs::HumanCommand::DONE;
      c.task_id = task_;
      command_pub_.publish(c);
      ROS_INFO("human_agent: done with task %s", task_.c_str());
      task_.clear();
    }
    if (!params_.publish_progress) return;
    auto s = boost::make_shared<rossini_msgs::HumanState>();
    s->header.stamp = now;
    s->valid = true;
    if (!task_.empty()) {
      const rossini_cognitive::Task* t = jobTask(task_);
      if (t && !t->area.empty()) s->occupied_areas.push_back(t->area);
      rossini_msgs::TaskProgress p;
      p.task_id = task_;
      p.active = true;
      p.completion = std::min(1.0, elapsed / duration_);
      p.elapsed = elapsed;
      p.nominal_duration = nominalTime(task_);
      p.remaining_time = (1.0 - p.completion) * p.nominal_duration;  // t_res of section 2.7
      s->tasks.push_back(p);
    }
    state_pub_.publish(s);
  }

  ros::NodeHandle nh_;
  Params params_;
  rossini_cognitive::Job job_;
  std::string task_;
  ros::Time started_, first_start_;
  double duration_ = 0.0;
  ros::Publisher command_pub_, state_pub_;
  ros::Subscriber task_sub_;
  ros::Timer timer_;
};

}  // namespace

int main(int argc, char** argv) { return rossini_ros::spinNode<HumanAgent>(argc, argv, "human_agent"); }
