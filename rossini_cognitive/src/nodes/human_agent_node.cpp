// human_agent: a simulated operator for demos and tests. It performs the task the scheduler gives it
// (latched std_msgs/String on topics::kHumanTask) for a scripted duration (nominal t_H * slowdown, or a
// per-task override), then reports HumanCommand DONE; it sends scripted reassign/delegate messages at given
// times, after given tasks of its own or when the robot starts a given task. It always publishes its true remaining
// time on topics::kGroundTruthHumanState (human_sim times the operator's wrist motion by it; the reports compare
// perception's estimate with it). With ~publish_progress it also publishes the model's HumanState (completion,
// t_res = (1 - completion) t_H, occupied area) on topics::kHumanState, standing in for perception's OE-DTW monitor.
#include "rossini_cognitive/job.h"

#include <ros/ros.h>
#include <rossini_msgs/HumanCommand.h>
#include <rossini_msgs/HumanState.h>
#include <rossini_msgs/TaskEvent.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/topics.h>
#include <std_msgs/String.h>

#include <map>

namespace {

namespace topics = rossini_ros::topics;

/// A reassign / delegate the operator sends, on one trigger: `time` [s] after the first task starts,
/// `after_task` (right after reporting that task done) or `when_robot_starts` (a TaskEvent STARTED of the robot).
struct ScriptedMessage {
  enum class Trigger { Time, AfterTask, RobotStarts };
  Trigger trigger = Trigger::Time;
  double time = 0.0;
  std::string on_task;  ///< AfterTask, RobotStarts: the task that triggers it
  std::uint8_t command = rossini_msgs::HumanCommand::DONE;
  std::string task;
  bool sent = false;
};

ScriptedMessage readMessage(XmlRpc::XmlRpcValue& v, const std::string& where) {
  ScriptedMessage m;
  const int triggers = v.hasMember("time") + v.hasMember("after_task") + v.hasMember("when_robot_starts");
  if (triggers != 1 || !v.hasMember("command") || !v.hasMember("task"))
    throw std::runtime_error(where + " needs command, task and one of time, after_task, when_robot_starts");
  if (v.hasMember("time")) {
    m.time = v["time"].getType() == XmlRpc::XmlRpcValue::TypeInt ? double(int(v["time"])) : double(v["time"]);
  } else {
    m.trigger = v.hasMember("after_task") ? ScriptedMessage::Trigger::AfterTask : ScriptedMessage::Trigger::RobotStarts;
    XmlRpc::XmlRpcValue& t = v[v.hasMember("after_task") ? "after_task" : "when_robot_starts"];
    m.on_task = t.getType() == XmlRpc::XmlRpcValue::TypeInt ? std::to_string(int(t)) : static_cast<std::string>(t);
  }
  const std::string c = v["command"];
  if (c == "reassign")
    m.command = rossini_msgs::HumanCommand::REASSIGN;
  else if (c == "delegate")
    m.command = rossini_msgs::HumanCommand::DELEGATE;
  else
    throw std::runtime_error(where + ".command must be reassign or delegate, got '" + c + "'");
  XmlRpc::XmlRpcValue& task = v["task"];
  m.task = task.getType() == XmlRpc::XmlRpcValue::TypeInt ? std::to_string(int(task)) : static_cast<std::string>(task);
  return m;
}

struct Params {
  std::vector<std::string> job_files;  ///< optional (~job or ~jobs): nominal times and areas of the tasks
  double default_duration = 5.0;       ///< [s] for tasks not in a job file (e.g. AND/OR jobs)
  double slowdown = 1.0;
  std::map<std::string, double> durations;  ///< [s] per-task overrides
  std::vector<ScriptedMessage> messages;
  bool publish_progress = false;
  double progress_rate = 10.0;  ///< [Hz]
};

Params readParameters(const ros::NodeHandle& pnh) {
  Params p;
  std::string job;
  if (pnh.getParam("job", job)) p.job_files = {job};
  if (pnh.hasParam("jobs") && !pnh.getParam("jobs", p.job_files))
    throw std::runtime_error("parameter ~jobs must be a list of job files");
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
    for (int i = 0; i < v.size(); ++i)
      p.messages.push_back(readMessage(v[i], "parameter ~messages[" + std::to_string(i) + "]"));
  }
  pnh.param("publish_progress", p.publish_progress, p.publish_progress);
  pnh.param("progress_rate", p.progress_rate, p.progress_rate);
  return p;
}

class HumanAgent {
 public:
  HumanAgent(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), params_(readParameters(pnh)) {
    for (const auto& f : params_.job_files)  // a work shift: a task id means the same task in every job
      for (const auto& t : rossini_cognitive::loadJob(f).tasks)
        if (!jobTask(t.id)) tasks_.push_back(t);
    command_pub_ = nh_.advertise<rossini_msgs::HumanCommand>(topics::kHumanCommand, 10);
    if (params_.publish_progress) state_pub_ = nh_.advertise<rossini_msgs::HumanState>(topics::kHumanState, 10);
    truth_pub_ = nh_.advertise<rossini_msgs::HumanState>(topics::kGroundTruthHumanState, 10);
    task_sub_ = nh_.subscribe(topics::kHumanTask, 10, &HumanAgent::onTask, this);
    events_sub_ = nh_.subscribe(topics::kTaskEvents, 50, &HumanAgent::onTaskEvent, this);
    timer_ = nh_.createTimer(ros::Duration(1.0 / params_.progress_rate), &HumanAgent::tick, this);
  }

 private:
  void onTask(const std_msgs::String& m) {
    if (m.data.empty()) reported_.clear();  // between jobs: the next job may give him the same task id again
    if (m.data == task_) return;
    if (!m.data.empty() && m.data == reported_) {
      // The scheduler tells the task he reported done: it restarted and missed his DONE. He says it again
      // (at an HMI he would press "done" again) rather than doing the task twice.
      ROS_WARN("human_agent: told task %s again, which he finished: reports it done again", m.data.c_str());
      reportDone(m.data, ros::Time::now());
      return;
    }
    reported_.clear();
    task_ = m.data;
    if (task_.empty()) return;  // told to stop (delegated) or the job is over
    started_ = ros::Time::now();
    if (first_start_.isZero()) first_start_ = started_;
    const auto it = params_.durations.find(task_);
    const double nominal = nominalTime(task_);
    duration_ = it != params_.durations.end() ? it->second : nominal * params_.slowdown;
    ROS_INFO("human_agent: starts task %s (%.1f s, nominal %.1f s)", task_.c_str(), duration_, nominal);
  }

  void onTaskEvent(const rossini_msgs::TaskEvent& e) {
    if (e.event == rossini_msgs::TaskEvent::STARTED && e.agent == rossini_msgs::TaskEvent::AGENT_ROBOT)
      send(ScriptedMessage::Trigger::RobotStarts, e.task_id, e.header.stamp);
  }

  /// Sends the scripted messages of this trigger (and task) that are due.
  void send(ScriptedMessage::Trigger trigger, const std::string& task, const ros::Time& now) {
    for (auto& m : params_.messages) {
      if (m.sent || m.trigger != trigger) continue;
      if (trigger == ScriptedMessage::Trigger::Time ? (now - first_start_).toSec() < m.time : m.on_task != task)
        continue;
      m.sent = true;
      rossini_msgs::HumanCommand c;
      c.header.stamp = now;
      c.command = m.command;
      c.task_id = m.task;
      command_pub_.publish(c);
      ROS_INFO("human_agent: sends %s %s", m.command == rossini_msgs::HumanCommand::REASSIGN ? "reassign" : "delegate",
               m.task.c_str());
    }
  }

  void reportDone(const std::string& task, const ros::Time& now) {
    rossini_msgs::HumanCommand c;
    c.header.stamp = now;
    c.command = rossini_msgs::HumanCommand::DONE;
    c.task_id = task;
    command_pub_.publish(c);
  }

  /// t_H of the job files, or the default duration for tasks they do not know.
  double nominalTime(const std::string& task) const {
    const rossini_cognitive::Task* t = jobTask(task);
    return t ? t->human.time : params_.default_duration;
  }
  const rossini_cognitive::Task* jobTask(const std::string& task) const {
    for (const auto& t : tasks_)
      if (t.id == task) return &t;
    return nullptr;
  }

  void tick(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    if (now.isZero()) return;
    if (!first_start_.isZero()) send(ScriptedMessage::Trigger::Time, "", now);
    const double elapsed = task_.empty() ? 0.0 : (now - started_).toSec();
    if (!task_.empty() && elapsed >= duration_) {
      ROS_INFO("human_agent: done with task %s", task_.c_str());
      const std::string done = task_;
      reportDone(done, now);
      reported_ = done;
      task_.clear();
      send(ScriptedMessage::Trigger::AfterTask, done, now);
    }
    publishStates(now, elapsed);
  }

  /// The operator's own account of his task on topics::kGroundTruthHumanState (the true remaining time, for the
  /// simulator and the evaluation) and, with ~publish_progress, the model's HumanState for the scheduler
  /// (t_res = (1 - completion) t_H of section 2.7, completion = elapsed / real duration): the stand-in for
  /// perception's OE-DTW monitor.
  void publishStates(const ros::Time& now, double elapsed) {
    auto truth = boost::make_shared<rossini_msgs::HumanState>();
    truth->header.stamp = now;
    truth->valid = true;
    if (!task_.empty()) {
      const rossini_cognitive::Task* t = jobTask(task_);
      if (t && !t->area.empty()) truth->occupied_areas.push_back(t->area);
      rossini_msgs::TaskProgress p;
      p.task_id = task_;
      p.active = true;
      p.completion = std::min(1.0, elapsed / duration_);
      p.elapsed = elapsed;
      p.nominal_duration = nominalTime(task_);
      p.remaining_time = std::max(0.0, duration_ - elapsed);
      truth->tasks.push_back(p);
    }
    truth_pub_.publish(truth);
    if (!params_.publish_progress) return;
    auto model = boost::make_shared<rossini_msgs::HumanState>(*truth);
    for (auto& p : model->tasks) p.remaining_time = (1.0 - p.completion) * p.nominal_duration;
    state_pub_.publish(model);
  }

  ros::NodeHandle nh_;
  Params params_;
  std::vector<rossini_cognitive::Task> tasks_;
  std::string task_;
  std::string reported_;  ///< the task he last reported done, until he is told another
  ros::Time started_, first_start_;
  double duration_ = 0.0;
  ros::Publisher command_pub_, state_pub_, truth_pub_;
  ros::Subscriber task_sub_, events_sub_;
  ros::Timer timer_;
};

}  // namespace

int main(int argc, char** argv) { return rossini_ros::spinNode<HumanAgent>(argc, argv, "human_agent"); }
