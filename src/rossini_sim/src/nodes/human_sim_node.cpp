/// human_sim: ROS wrapper of rossini_sim::HumanSimulator. Plays a human script on ROS (sim) time and
/// publishes the tracked skeleton (rossini_msgs/HumanSkeleton on topics::kHumanSkeleton, with Gaussian
/// noise and latency: stamp = measurement time, delivered `latency` later) and the ground-truth capsules
/// (rossini_msgs/CapsuleArray on topics::kGroundTruthHuman). Robot link positions for approach / touch
/// come from TF (world -> <robot>/<link>).
/// With ~follow_tasks the script only opens the run: each task the scheduler gives the human
/// (std_msgs/String on topics::kHumanTask) replaces the rest of it by "walk to the task's human_location
/// (cell task database), then work at its area until the next task"; "" means stand where you are. The work is the
/// task's own wrist path (TaskMotion, varied per execution by ~motion_variation and ~motion_pauses), timed to end when
/// the operator's plan says the task ends (topics::kGroundTruthHumanState, human_agent's true remaining time); until
/// that plan arrives the wrists move sideways periodically.
/// The script's `interrupts` (follow_tasks only) fire on the scheduler's TaskEvents: when the robot first starts
/// the named task, the human plays the interrupt's segments, then resumes his current task (if the scheduler has not
/// reported it done: then he stays where the interrupt leaves him).
#include "rossini_sim/human_script.h"
#include "rossini_sim/human_simulator.h"
#include "rossini_sim/injected_faults.h"
#include "rossini_sim/ros_params.h"

#include <rossini_core/description.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/HumanSkeleton.h>
#include <rossini_msgs/HumanState.h>
#include <rossini_msgs/SimFault.h>
#include <rossini_msgs/TaskEvent.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/topics.h>

#include <ros/ros.h>
#include <rossini_ros/node_main.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <boost/make_shared.hpp>

#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace rossini_sim {

class HumanSimNode {
 public:
  struct Params {
    std::string cell_file;            ///< required: cells/<cell>.yaml (areas, robot links, frame)
    std::string description_dir;      ///< rossini_description directory
    std::string human_model;          ///< human/human.yaml (default: in description_dir)
    std::string script;               ///< required: the human script
    double rate = 240.0;              ///< [Hz] simulation and tracking rate
    double noise_stddev = 0.005;      ///< [m] Gaussian noise on each tracked joint coordinate
    double latency = 0.02;            ///< [s] delay between measurement and delivery of the skeleton
    int noise_seed = 1;               ///< seed of the tracking noise
    std::optional<int> seed;          ///< overrides the script's seed
    std::optional<double> variation;  ///< overrides the script's variation
    bool follow_tasks = false;        ///< walk to and work at the scheduler's current human task
    double walk_speed = 1.0;          ///< [m/s] follow_tasks: walking speed
    double motion_amplitude = 0.12;   ///< [m] follow_tasks: reach of the task motions' keyframes
    double motion_variation = 0.25;   ///< [-] in [0, 1): per-execution speed and amplitude variation
    int motion_pauses = 2;            ///< follow_tasks: at most this many stops per task execution
  };

  HumanSimNode(ros::NodeHandle nh, const ros::NodeHandle& pnh)
      : params_(readParameters(pnh)),
        tf_listener_(tf_buffer_),
        noise_engine_(static_cast<std::uint32_t>(params_.noise_seed)) {
    const rossini_core::CellDescription cell = rossini_core::loadCell(params_.cell_file, params_.description_dir);
    frame_ = cell.frame;
    const HumanScriptContext context = HumanScriptContext::fromCell(cell, params_.description_dir);
    HumanScript script = HumanScript::load(params_.script, context);
    if (params_.seed) script.seed = static_cast<std::uint32_t>(*params_.seed);
    if (params_.variation) script.variation = *params_.variation;
    const std::size_t segments = script.segments.size();
    if (!script.interrupts.empty() && !params_.follow_tasks)
      throw std::runtime_error("human script " + params_.script +
                               " has interrupts, which fire on the scheduler's task events: set " +
                               pnh.resolveName("follow_tasks") + " true");
    for (const auto& in : script.interrupts) {
      bool known = false;
      for (const auto& t : cell.tasks) known = known || t.task == in.when_robot_starts;
      if (!known)
        throw std::runtime_error("human script " + params_.script + ": interrupt when_robot_starts '" +
                                 in.when_robot_starts + "' is not a task of cell " + params_.cell_file);
    }
    interrupts_ = script.interrupts;
    sim_.emplace(rossini_core::loadHumanModel(params_.human_model), script.varied(), context.areas);
    if (params_.follow_tasks) {
      cell_ = cell;
      task_sub_ = nh.subscribe(rossini_ros::topics::kHumanTask, 10, &HumanSimNode::onHumanTask, this);
      plan_sub_ = nh.subscribe(rossini_ros::topics::kGroundTruthHumanState, 10, &HumanSimNode::onPlan, this);
      motion_seed_ = script.seed;
      if (!interrupts_.empty())
        event_sub_ = nh.subscribe(rossini_ros::topics::kTaskEvents, 50, &HumanSimNode::onTaskEvent, this);
    }
    skeleton_pub_ = nh.advertise<rossini_msgs::HumanSkeleton>(rossini_ros::topics::kHumanSkeleton, 10);
    truth_pub_ = nh.advertise<rossini_msgs::CapsuleArray>(rossini_ros::topics::kGroundTruthHuman, 10);
    fault_sub_ = nh.subscribe(rossini_ros::topics::kSimFaults, 10, &HumanSimNode::onFault, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / params_.rate), &HumanSimNode::onTimer, this);
    ROS_INFO("human_sim: script %s (%zu segments, seed %u, variation %.2f) at %.0f Hz, noise %.4f m, latency %.3f s",
             params_.script.c_str(), segments, script.seed, script.variation, params_.rate, params_.noise_stddev,
             params_.latency);
  }

 private:
  struct Measurement {
    ros::Time stamp;
    std::vector<rossini_core::Vec3> positions, velocities;
  };

  static Params readParameters(const ros::NodeHandle& pnh) {
    Params p;
    p.cell_file = requiredParam<std::string>(pnh, "cell_file");
    p.script = requiredParam<std::string>(pnh, "script");
    p.description_dir = descriptionDirParam(pnh);
    p.human_model = optionalParam<std::string>(pnh, "human_model", p.description_dir + "/human/human.yaml");
    p.rate = optionalParam(pnh, "rate", p.rate);
    p.noise_stddev = optionalParam(pnh, "noise_stddev", p.noise_stddev);
    p.latency = optionalParam(pnh, "latency", p.latency);
    p.noise_seed = optionalParam(pnh, "noise_seed", p.noise_seed);
    if (pnh.hasParam("seed")) p.seed = requiredParam<int>(pnh, "seed");
    if (pnh.hasParam("variation")) p.variation = requiredParam<double>(pnh, "variation");
    p.follow_tasks = optionalParam(pnh, "follow_tasks", p.follow_tasks);
    p.walk_speed = optionalParam(pnh, "walk_speed", p.walk_speed);
    p.motion_amplitude = optionalParam(pnh, "motion_amplitude", p.motion_amplitude);
    p.motion_variation = optionalParam(pnh, "motion_variation", p.motion_variation);
    p.motion_pauses = optionalParam(pnh, "motion_pauses", p.motion_pauses);
    if (!(p.motion_amplitude >= 0.0 && p.motion_amplitude <= 0.3))
      throw std::runtime_error("parameter " + pnh.resolveName("motion_amplitude") + " must be in [0, 0.3] m");
    if (!(p.motion_variation >= 0.0 && p.motion_variation < 1.0))
      throw std::runtime_error("parameter " + pnh.resolveName("motion_variation") + " must be in [0, 1)");
    if (p.motion_pauses < 0 || p.motion_pauses > 5)
      throw std::runtime_error("parameter " + pnh.resolveName("motion_pauses") + " must be in [0, 5]");
    if (!(p.walk_speed > 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("walk_speed") + " must be > 0 m/s");
    if (!(p.rate > 0.0)) throw std::runtime_error("parameter " + pnh.resolveName("rate") + " must be > 0 Hz");
    if (!(p.noise_stddev >= 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("noise_stddev") + " must be >= 0 m");
    if (!(p.latency >= 0.0)) throw std::runtime_error("parameter " + pnh.resolveName("latency") + " must be >= 0 s");
    if (p.seed && *p.seed < 0) throw std::runtime_error("parameter " + pnh.resolveName("seed") + " must be >= 0");
    if (p.variation && !(*p.variation >= 0.0 && *p.variation < 1.0))
      throw std::runtime_error("parameter " + pnh.resolveName("variation") + " must be in [0, 1)");
    return p;
  }

  std::optional<rossini_core::Vec3> linkPosition(const std::string& link) const {
    try {
      const auto t = tf_buffer_.lookupTransform(frame_, link, ros::Time(0));
      return rossini_core::Vec3(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z);
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(2.0, "human_sim: waiting for TF %s -> %s: %s", frame_.c_str(), link.c_str(), e.what());
      return std::nullopt;
    }
  }

  /// What the human does for a task: walk to its human_location and work at its area; "" = stand. Empty if the
  /// task is not in the cell's task database.
  std::optional<std::vector<HumanSegment>> taskSegments(const std::string& id) const {
    if (id.empty()) {
      HumanSegment stand;
      stand.type = HumanSegment::Type::Stand;
      stand.duration = 1e9;
      return std::vector<HumanSegment>{stand};
    }
    const rossini_core::TaskGoalsSpec* task = nullptr;
    for (const auto& t : cell_->tasks)
      if (t.task == id) task = &t;
    if (!task) return std::nullopt;
    HumanSegment walk;
    walk.type = HumanSegment::Type::WalkTo;
    walk.point = rossini_core::Vec3(task->human_location.x(), task->human_location.y(), 0.0);
    walk.speed = params_.walk_speed;
    HumanSegment work;
    work.type = HumanSegment::Type::WorkAt;
    work.area = task->area;
    work.duration = 1e9;
    if (plan_ && plan_->task == id) {
      work.motion.task = id;
      work.motion.amplitude = params_.motion_amplitude;
      work.motion.variation = plan_->variation;
      work.motion.end_time = plan_->end_time;
    } else {
      work.motion.amplitude = 0.05;
      work.motion.period = 2.0;
    }
    return std::vector<HumanSegment>{walk, work};
  }

  /// The operator's plan for his current task: play its task motion so that it ends when he means to finish.
  void onPlan(const rossini_msgs::HumanState::ConstPtr& msg) {
    if (task_.empty() || (plan_ && plan_->task == task_)) return;
    for (const auto& t : msg->tasks) {
      if (!t.active || t.task_id != task_) continue;
      Plan plan;
      plan.task = task_;
      plan.end_time = sim_->time() + std::max(0.0, t.remaining_time);
      plan.variation.speed = params_.motion_variation;
      plan.variation.amplitude = params_.motion_variation;
      plan.variation.pauses = params_.motion_pauses;
      plan.variation.seed = motion_seed_ * 1000u + static_cast<std::uint32_t>(++executions_);
      plan_ = plan;
      follow();
      ROS_INFO("human_sim: task '%s' ends in %.1f s by the operator's plan (motion seed %u)", task_.c_str(),
               t.remaining_time, plan.variation.seed);
      return;
    }
  }

  void onHumanTask(const std_msgs::String::ConstPtr& msg) {
    std::optional<std::vector<HumanSegment>> segments = taskSegments(msg->data);
    if (!segments) {
      ROS_ERROR("human_sim: task '%s' on %s is not in the cell's task database; the human keeps doing what it does",
                msg->data.c_str(), task_sub_.getTopic().c_str());
      return;
    }
    task_ = msg->data;
    plan_.reset();
    follow();
    ROS_INFO("human_sim: following human task '%s'", msg->data.c_str());
  }

  /// Replaces the simulator's segments by the current task's; an interrupt being played is played to its end first.
  void follow() {
    std::vector<HumanSegment> rest;
    if (sim_->segmentIndex() < interrupt_segments_.size())
      rest = std::vector<HumanSegment>(interrupt_segments_.begin() + static_cast<long>(sim_->segmentIndex()),
                                       interrupt_segments_.end());
    interrupt_segments_ = rest;
    const auto segments = taskSegments(task_);
    if (segments) rest.insert(rest.end(), segments->begin(), segments->end());
    sim_->replaceSegments(rest);
  }

  void onTaskEvent(const rossini_msgs::TaskEvent::ConstPtr& e) {
    // His task is over: an interrupt played later must not send him back to it (he stays where it leaves him).
    if (e->agent == rossini_msgs::TaskEvent::AGENT_HUMAN && e->task_id == task_ &&
        (e->event == rossini_msgs::TaskEvent::SUCCEEDED || e->event == rossini_msgs::TaskEvent::FAILED)) {
      task_.clear();
      plan_.reset();
      return;
    }
    if (e->event != rossini_msgs::TaskEvent::STARTED || e->agent != rossini_msgs::TaskEvent::AGENT_ROBOT) return;
    for (auto it = interrupts_.begin(); it != interrupts_.end(); ++it) {
      if (it->when_robot_starts != e->task_id) continue;
      interrupt_segments_ = it->segments;
      std::vector<HumanSegment> segments = interrupt_segments_;
      const auto resume = taskSegments(task_);
      if (resume) segments.insert(segments.end(), resume->begin(), resume->end());
      sim_->replaceSegments(segments);
      ROS_INFO("human_sim: the robot started task %s: interrupting task '%s' for %zu scripted segment(s)",
               e->task_id.c_str(), task_.c_str(), interrupt_segments_.size());
      interrupts_.erase(it);
      return;
    }
  }

  void onTimer(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    if (last_step_.isZero()) {
      last_step_ = now;
      previous_ = sim_->jointPositions();
    }
    const double dt = 1.0 / params_.rate;
    const auto due = static_cast<long>(std::floor((now - last_step_).toSec() / dt + 1e-6));
    if (due <= 0) return;
    const long steps = std::min(due, static_cast<long>(std::ceil(params_.rate)));
    const auto lookup = [this](const std::string& link) { return linkPosition(link); };
    // One tracker measurement per simulated step, stamped with its own measurement time.
    for (long i = 0; i < steps; ++i) {
      const std::size_t segment = sim_->segmentIndex();
      sim_->step(dt, lookup);
      if (sim_->segmentIndex() != segment) {
        // Progress for people and for the command scripts timed against the human script (rossini_bringup/launch/cbf/).
        const double t = (last_step_ + ros::Duration((i + 1) * dt)).toSec();
        if (sim_->finished())
          ROS_INFO("human_sim: t %.3f s: the script has ended", t);
        else
          ROS_INFO("human_sim: t %.3f s: segment %zu (%s) starts", t, sim_->segmentIndex(),
                   rossini_sim::segmentTypeName(sim_->script().segments[sim_->segmentIndex()].type).c_str());
      }
      Measurement m;
      m.stamp = last_step_ + ros::Duration((i + 1) * dt);
      m.positions = sim_->jointPositions();
      m.velocities.reserve(m.positions.size());
      for (std::size_t j = 0; j < m.positions.size(); ++j) m.velocities.push_back((m.positions[j] - previous_[j]) / dt);
      previous_ = m.positions;
      pending_.push_back(std::move(m));
    }
    last_step_ = due > steps ? now : last_step_ + ros::Duration(steps * dt);
    publishGroundTruth(pending_.back(), now);
    while (!pending_.empty() && (now - pending_.front().stamp).toSec() >= params_.latency - 1e-9) {
      publishSkeleton(pending_.front());
      pending_.pop_front();
    }
  }

  void publishGroundTruth(const Measurement& m, const ros::Time& stamp) {
    const rossini_core::HumanModel& model = sim_->model();
    auto msg = boost::make_shared<rossini_msgs::CapsuleArray>();
    msg->header.stamp = stamp;
    msg->header.frame_id = frame_;
    msg->valid = true;
    for (const auto& spec : model.capsules) {
      const std::size_t a = model.jointIndex(spec.a), b = model.jointIndex(spec.b);
      const rossini_core::Vec3& v =
          m.velocities[a].norm() >= m.velocities[b].norm() ? m.velocities[a] : m.velocities[b];
      msg->capsules.push_back(rossini_ros::toMsg({m.positions[a], m.positions[b], spec.radius}, v, spec.name,
                                                 rossini_msgs::Capsule::OWNER_HUMAN));
    }
    truth_pub_.publish(msg);
  }

  /// A fault of the tracker (target "human"): FREEZE repeats the last skeleton with new stamps, NAN_VALUES sends
  /// NaN joint positions, UNKNOWN_FRAME labels the skeletons with a frame other than the tracker's. The operator
  /// himself (the ground truth, the cameras' view of him) is not affected.
  void onFault(const rossini_msgs::SimFault::ConstPtr& f) {
    using rossini_msgs::SimFault;
    if (f->target != kFaultTarget) return;
    static const std::map<std::uint8_t, std::string> kPlayed = {{SimFault::FREEZE, "frozen"},
                                                                {SimFault::NAN_VALUES, "with NaN positions"},
                                                                {SimFault::UNKNOWN_FRAME, "in an unknown frame"}};
    const auto played = kPlayed.find(f->kind);
    if (played == kPlayed.end()) {
      ROS_WARN("human_sim: fault kind %d is not one the tracker plays (FREEZE, NAN_VALUES, UNKNOWN_FRAME)", f->kind);
      return;
    }
    faults_.inject(f->kind, f->header.stamp.isZero() ? ros::Time::now().toSec() : f->header.stamp.toSec(), f->duration);
    ROS_WARN("human_sim: injected fault: skeleton %s for %.2f s", played->second.c_str(), f->duration);
  }

  void publishSkeleton(const Measurement& m) {
    const double now = ros::Time::now().toSec();
    if (faults_.active(rossini_msgs::SimFault::FREEZE, now) && last_skeleton_) {
      auto frozen = boost::make_shared<rossini_msgs::HumanSkeleton>(*last_skeleton_);
      frozen->header.stamp = m.stamp;
      skeleton_pub_.publish(frozen);
      return;
    }
    auto msg = boost::make_shared<rossini_msgs::HumanSkeleton>();
    msg->header.stamp = m.stamp;
    msg->header.frame_id = frame_;
    if (faults_.active(rossini_msgs::SimFault::UNKNOWN_FRAME, now)) msg->header.frame_id = frame_ + "_uncalibrated";
    msg->names = sim_->model().joints;
    std::normal_distribution<double> noise(0.0, params_.noise_stddev);
    for (std::size_t j = 0; j < m.positions.size(); ++j) {
      geometry_msgs::Point p;
      p.x = m.positions[j].x() + (params_.noise_stddev > 0.0 ? noise(noise_engine_) : 0.0);
      p.y = m.positions[j].y() + (params_.noise_stddev > 0.0 ? noise(noise_engine_) : 0.0);
      p.z = m.positions[j].z() + (params_.noise_stddev > 0.0 ? noise(noise_engine_) : 0.0);
      msg->positions.push_back(p);
      geometry_msgs::Vector3 v;
      v.x = m.velocities[j].x(), v.y = m.velocities[j].y(), v.z = m.velocities[j].z();
      msg->velocities.push_back(v);
    }
    if (faults_.active(rossini_msgs::SimFault::NAN_VALUES, now))
      for (auto& p : msg->positions) p.x = p.y = p.z = std::nan("");
    else if (!faults_.active(rossini_msgs::SimFault::UNKNOWN_FRAME, now))
      last_skeleton_ = msg;
    skeleton_pub_.publish(msg);
  }

  Params params_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::mt19937 noise_engine_;
  std::string frame_;
  std::optional<HumanSimulator> sim_;
  ros::Publisher skeleton_pub_, truth_pub_;
  ros::Timer timer_;
  ros::Subscriber task_sub_, event_sub_, plan_sub_, fault_sub_;
  static constexpr const char* kFaultTarget = "human";  ///< SimFault.target of the tracker
  InjectedFaults faults_;
  rossini_msgs::HumanSkeleton::ConstPtr last_skeleton_;  ///< what a frozen tracker repeats
  struct Plan {
    std::string task;
    double end_time = 0.0;  ///< [s] simulator time
    TaskMotionVariation variation;
  };
  std::optional<Plan> plan_;  ///< follow_tasks: the operator's plan for task_, once human_agent has told it
  std::uint32_t motion_seed_ = 0;
  int executions_ = 0;
  std::optional<rossini_core::CellDescription> cell_;
  std::string task_;                              ///< follow_tasks: the human's current task ("" none)
  std::vector<HumanInterrupt> interrupts_;        ///< not fired yet
  std::vector<HumanSegment> interrupt_segments_;  ///< the interrupt being played: the simulator's first segments
  ros::Time last_step_;
  std::vector<rossini_core::Vec3> previous_;
  std::deque<Measurement> pending_;
};

}  // namespace rossini_sim

int main(int argc, char** argv) { return rossini_ros::spinNode<rossini_sim::HumanSimNode>(argc, argv, "human_sim"); }
