/// rossini_execution/ExecutionNodelet: the flexible execution and safety layers (thesis chapter 3, section
/// 4.2.4) for one robot of a cell (README.md has the parameters, topics and fail-safe rules).
///
/// - Control loop: every joint state of the robot (published by the robot at its control rate) runs one
///   ExecutionController cycle and publishes the command (velocity, or the integrated position for
///   position-controlled robots, eq. 3.20) and rossini_msgs/ScalingState. A wall timer commands zero while
///   no joint state arrives.
/// - Planning: the ExecuteTask action thread plans every goal configuration of the task (cell database)
///   with a MotionSupervisor and ticks it at the horizon rate (Alg. 4-5, beta replans), handing merged
///   trajectories to the control loop. Preemption clears the trajectory: the robot brakes and holds.
#include "rossini_execution/execution_controller.h"
#include "rossini_execution/motion_supervisor.h"

#include <rossini_core/description.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/ExecuteTaskAction.h>
#include <rossini_msgs/ScalingState.h>
#include <rossini_msgs/Separation.h>
#include <rossini_msgs/params.h>
#include <rossini_msgs/topics.h>

#include <actionlib/server/simple_action_server.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace rossini_execution {

namespace {

using rossini_msgs::optionalParam;
using rossini_msgs::requiredParam;
using Result = rossini_msgs::ExecuteTaskResult;
using Server = actionlib::SimpleActionServer<rossini_msgs::ExecuteTaskAction>;


}  // namespace

class ExecutionNodelet : public nodelet::Nodelet {
 public:
  struct Params {
    std::string cell_file;          ///< required: cells/<cell>.yaml (robot, task database, static geometry)
    std::string description_dir;    ///< rossini_description directory
    std::string robot;              ///< required: robot instance name in the cell
    std::string control_interface;  ///< "velocity" | "position"; empty: the model's
    double rate = 0.0;              ///< [Hz] control rate, T_r = 1 / rate; <= 0: the model's control.rate
    std::string ssm_preset = "table4_3";
    double alpha_min = 0.2;         ///< eq. 3.21
    double input_timeout = 0.1;     ///< [s] joint states, separation and shells older than this stop the robot
    bool use_separation = true;     ///< require RS4
    bool use_shells = true;         ///< require the perception's human shells
    bool retreat_in_protective_stop = false;  ///< in the protective stop: move if no closer than holding, or hold
    double speed_limit_margin = 0.0;  ///< [m] the ISO rows stop the robot this far outside the protective distance
    HumanMotionBound human_bound;     ///< human_max_speed, human_max_acceleration: the protective stop's operator
    bool beta_enabled = true;       ///< alpha <= alpha_min replans (false: the robot waits)
    double beta_replan_period = 0.5;  ///< [s]
    double horizon_rate = 20.0;     ///< [Hz] Alg. 4 horizon checks
    int horizon = 20;               ///< N configurations
    double horizon_step = 0.05;     ///< [s]
    double planning_time = 0.5;     ///< [s] RRT-Connect time limit per (re)plan
    double clearance = 0.01;        ///< [m] link capsule padding for planning
    double human_clearance = 0.21;  ///< [m] extra padding of the human shells for planning
    double horizon_clearance = 0.21;  ///< [m] the same for the horizon check; unset: human_clearance
    double give_up_timeout = 10.0;  ///< [s] replanning failures / unplannable start / persistent stop before aborting
    double goal_tolerance = 2e-3;   ///< [rad | m]
    double tracking_gain = 20.0;    ///< [1/s]
    double speed_scale = 1.0;       ///< nominal trajectories use this fraction of the joint velocity limits
  };

  void onInit() override {
    ros::NodeHandle& nh = getMTNodeHandle();
    ros::NodeHandle& pnh = getMTPrivateNodeHandle();
    try {
      params_ = readParameters(pnh);
      cell_ = rossini_core::loadCell(params_.cell_file, params_.description_dir);
      const rossini_core::RobotInstance& instance = cell_.robot(params_.robot);
      model_ = rossini_core::loadRobotModel(params_.description_dir, instance.model);
      if (params_.control_interface.empty()) params_.control_interface = model_.control_interface;
      if (params_.control_interface != "velocity" && params_.control_interface != "position")
        throw std::runtime_error("parameter " + pnh.resolveName("control_interface") + " must be velocity or position, not '" +
                                 params_.control_interface + "'");
      if (model_.kind != rossini_core::RobotKind::Arm)
        throw std::runtime_error("robot " + params_.robot + " (" + instance.model + ") has a mobile base; this nodelet drives arms");
      const rossini_core::KinematicChain chain = model_.chain();
      home_ = instance.home;
      const double rate = params_.rate > 0.0 ? params_.rate : model_.control_rate;

      ExecutionControllerOptions co;
      co.limits.qd_max = chain.velocityLimits();
      co.limits.qd_min = -co.limits.qd_max;
      co.limits.qdd_max = model_.accelerationLimits();
      co.limits.qdd_min = -co.limits.qdd_max;
      co.limits.T_r = 1.0 / rate;
      co.limits.alpha_min = params_.alpha_min;
      co.ssm = rossini_core::ssmPreset(params_.ssm_preset);
      co.input_timeout = params_.input_timeout;
      co.use_separation = params_.use_separation;
      co.use_shells = params_.use_shells;
      co.retreat_in_protective_stop = params_.retreat_in_protective_stop;
      co.speed_limit_margin = params_.speed_limit_margin;
      co.human_bound = params_.human_bound;
      co.goal_tolerance = params_.goal_tolerance;
      co.tracking_gain = params_.tracking_gain;
      controller_ = std::make_unique<ExecutionController>(chain, instance.base_pose.isometry(), co);

      MotionSupervisorOptions so;
      so.planner.time_limit = params_.planning_time;
      so.dynamic.horizon = params_.horizon;
      so.dynamic.horizon_step = params_.horizon_step;
      so.dynamic.qd_max = co.limits.qd_max * params_.speed_scale;
      so.dynamic.qdd_max = co.limits.qdd_max;
      so.clearance = params_.clearance;
      so.human_clearance = params_.human_clearance;
      so.horizon_clearance = params_.horizon_clearance;
      so.give_up_timeout = params_.give_up_timeout;
      so.beta_replan_period = params_.beta_replan_period;
      so.beta_enabled = params_.beta_enabled;
      supervisor_ = std::make_unique<MotionSupervisor>(chain, instance.base_pose.isometry(), cell_.static_geometry, so);
      joint_names_ = chain.jointNames();
    } catch (const std::exception& e) {
      NODELET_FATAL("execution: %s", e.what());
      throw;
    }

    const std::string command_topic = params_.control_interface == "velocity" ? rossini_msgs::topics::velocityCommand(params_.robot)
                                                                             : rossini_msgs::topics::positionCommand(params_.robot);
    command_pub_ = nh.advertise<std_msgs::Float64MultiArray>(command_topic, 1);
    scaling_pub_ = nh.advertise<rossini_msgs::ScalingState>(rossini_msgs::topics::kScalingState, 50);
    joint_sub_ = nh.subscribe(rossini_msgs::topics::kJointStates, 1, &ExecutionNodelet::onJointState, this, ros::TransportHints().tcpNoDelay());
    shells_sub_ = nh.subscribe(rossini_msgs::topics::kHumanShells, 1, &ExecutionNodelet::onShells, this, ros::TransportHints().tcpNoDelay());
    separation_sub_ = nh.subscribe(rossini_msgs::topics::kSeparation, 1, &ExecutionNodelet::onSeparation, this,
                                   ros::TransportHints().tcpNoDelay());
    watchdog_ = nh.createWallTimer(ros::WallDuration(params_.input_timeout), &ExecutionNodelet::onWatchdog, this);
    server_ = std::make_unique<Server>(nh, rossini_msgs::topics::kExecuteTaskAction,
                                       [this](const rossini_msgs::ExecuteTaskGoalConstPtr& goal) { execute(goal); }, false);
    server_->start();
    NODELET_INFO("execution %s: %s (%zu joints), %s commands on %s at %.0f Hz, SSM %s, alpha_min %.2f, beta %s, RS4 %s, shells %s",
                 params_.robot.c_str(), model_.model.c_str(), joint_names_.size(), params_.control_interface.c_str(), command_topic.c_str(),
                 1.0 / controller_->options().limits.T_r, params_.ssm_preset.c_str(), params_.alpha_min,
                 params_.beta_enabled ? "on" : "off", params_.use_separation ? "required" : "off", params_.use_shells ? "required" : "off");
  }

 private:
  static Params readParameters(const ros::NodeHandle& pnh) {
    Params p;
    p.cell_file = requiredParam<std::string>(pnh, "cell_file");
    p.robot = requiredParam<std::string>(pnh, "robot");
    p.description_dir = rossini_msgs::packagePathParam(pnh, "description_dir", "rossini_description");
    p.control_interface = optionalParam(pnh, "control_interface", p.control_interface);
    p.rate = optionalParam(pnh, "rate", p.rate);
    p.ssm_preset = optionalParam(pnh, "ssm_preset", p.ssm_preset);
    p.alpha_min = optionalParam(pnh, "alpha_min", p.alpha_min);
    p.input_timeout = optionalParam(pnh, "input_timeout", p.input_timeout);
    p.use_separation = optionalParam(pnh, "use_separation", p.use_separation);
    p.use_shells = optionalParam(pnh, "use_shells", p.use_shells);
    p.retreat_in_protective_stop = optionalParam(pnh, "retreat_in_protective_stop", p.retreat_in_protective_stop);
    p.speed_limit_margin = optionalParam(pnh, "speed_limit_margin", p.speed_limit_margin);
    p.human_bound.max_speed = optionalParam(pnh, "human_max_speed", p.human_bound.max_speed);
    p.human_bound.max_acceleration = optionalParam(pnh, "human_max_acceleration", p.human_bound.max_acceleration);
    p.beta_enabled = optionalParam(pnh, "beta_enabled", p.beta_enabled);
    p.beta_replan_period = optionalParam(pnh, "beta_replan_period", p.beta_replan_period);
    p.horizon_rate = optionalParam(pnh, "horizon_rate", p.horizon_rate);
    p.horizon = optionalParam(pnh, "horizon", p.horizon);
    p.horizon_step = optionalParam(pnh, "horizon_step", p.horizon_step);
    p.planning_time = optionalParam(pnh, "planning_time", p.planning_time);
    p.clearance = optionalParam(pnh, "clearance", p.clearance);
    p.human_clearance = optionalParam(pnh, "human_clearance", p.human_clearance);
    p.horizon_clearance = optionalParam(pnh, "horizon_clearance", p.human_clearance);
    p.give_up_timeout = optionalParam(pnh, "give_up_timeout", p.give_up_timeout);
    p.goal_tolerance = optionalParam(pnh, "goal_tolerance", p.goal_tolerance);
    p.tracking_gain = optionalParam(pnh, "tracking_gain", p.tracking_gain);
    p.speed_scale = optionalParam(pnh, "speed_scale", p.speed_scale);
    auto positive = [&](double v, const char* name) {
      if (!(v > 0.0)) throw std::runtime_error("parameter " + pnh.resolveName(name) + " must be > 0");
    };
    positive(p.input_timeout, "input_timeout");
    positive(p.horizon_rate, "horizon_rate");
    positive(p.horizon_step, "horizon_step");
    positive(p.planning_time, "planning_time");
    positive(p.give_up_timeout, "give_up_timeout");
    positive(p.goal_tolerance, "goal_tolerance");
    try {
      p.human_bound.validate();
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("parameters " + pnh.resolveName("human_max_speed") + ", " + pnh.resolveName("human_max_acceleration") +
                               ": " + e.what());
    }
    if (!(p.alpha_min >= 0.0 && p.alpha_min < 1.0)) throw std::runtime_error("parameter " + pnh.resolveName("alpha_min") + " must be in [0, 1)");
    if (!(p.speed_scale > 0.0 && p.speed_scale <= 1.0)) throw std::runtime_error("parameter " + pnh.resolveName("speed_scale") + " must be in (0, 1]");
    if (p.horizon < 1) throw std::runtime_error("parameter " + pnh.resolveName("horizon") + " must be >= 1");
    if (!(p.speed_limit_margin >= 0.0 && p.speed_limit_margin < 0.1))
      throw std::runtime_error("parameter " + pnh.resolveName("speed_limit_margin") + " must be in [0, 0.1) m");
    return p;
  }

  // ---------------------------------------------------------------- inputs

  void onShells(const rossini_msgs::CapsuleArray::ConstPtr& msg) {
    HumanShells s;
    s.stamp = msg->header.stamp.toSec();
    s.valid = msg->valid;
    s.reason = msg->reason;
    if (msg->header.frame_id != cell_.frame) {
      s.valid = false;
      s.reason = "shells in frame '" + msg->header.frame_id + "', expected '" + cell_.frame + "'";
    }
    for (const auto& c : msg->capsules) {
      if (c.owner != rossini_msgs::Capsule::OWNER_HUMAN) continue;
      s.capsules.push_back({{c.a.x, c.a.y, c.a.z}, {c.b.x, c.b.y, c.b.z}, c.radius});
      s.velocities.emplace_back(c.velocity.x, c.velocity.y, c.velocity.z);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    shells_ = std::move(s);
  }

  void onSeparation(const rossini_msgs::Separation::ConstPtr& msg) {
    SeparationInput s;
    s.stamp = msg->header.stamp.toSec();
    s.valid = msg->valid;
    s.stop = msg->stop;
    s.delta_s = msg->delta_s;
    s.reason = msg->reason;
    std::lock_guard<std::mutex> lock(mutex_);
    separation_ = s;
  }

  /// Joint positions and velocities of this robot's chain from a JointState, or nullopt when the message
  /// belongs to another robot (a chain joint is missing).
  std::optional<std::pair<Eigen::VectorXd, Eigen::VectorXd>> extract(const sensor_msgs::JointState& msg) const {
    const auto n = static_cast<Eigen::Index>(joint_names_.size());
    Eigen::VectorXd q(n), qd(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto it = std::find(msg.name.begin(), msg.name.end(), joint_names_[static_cast<std::size_t>(j)]);
      if (it == msg.name.end()) return std::nullopt;
      const auto k = static_cast<std::size_t>(it - msg.name.begin());
      q[j] = k < msg.position.size() ? msg.position[k] : std::nan("");
      qd[j] = k < msg.velocity.size() ? msg.velocity[k] : std::nan("");
    }
    return std::make_pair(q, qd);
  }

  // ---------------------------------------------------------------- control loop

  void onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
    const auto joints = extract(*msg);
    if (!joints) return;
    std::lock_guard<std::mutex> lock(mutex_);
    ControlInputs in;
    in.time = msg->header.stamp.toSec();
    in.q = joints->first;
    in.q_dot = joints->second;
    in.shells = shells_;
    in.separation = separation_;
    last_joint_wall_ = ros::WallTime::now();
    const ControlOutput out = controller_->step(in);
    last_output_ = out;
    last_protective_stop_ = out.protective_stop;
    have_output_ = true;
    if (out.hold_cause != HoldCause::None && out.hold_cause != HoldCause::Idle)
      NODELET_WARN_THROTTLE(1.0, "execution %s: holding: %s", params_.robot.c_str(), out.hold_reason.c_str());
    if (in.q.allFinite()) last_q_ = in.q;
    publishCommand(out.q_dot_cmd, in.q);
    publishScaling(msg->header.stamp, out, in);
  }

  void publishCommand(const Eigen::VectorXd& q_dot_cmd, const Eigen::VectorXd& q) {
    auto cmd = boost::make_shared<std_msgs::Float64MultiArray>();
    if (params_.control_interface == "velocity") {
      cmd->data.assign(q_dot_cmd.data(), q_dot_cmd.data() + q_dot_cmd.size());
    } else {
      if (!q.allFinite()) return;  // no position to hold: the robot's watchdog stops it
      const Eigen::VectorXd target = q + q_dot_cmd * controller_->options().limits.T_r;  // eq. 3.20
      cmd->data.assign(target.data(), target.data() + target.size());
    }
    command_pub_.publish(cmd);
  }

  void publishScaling(const ros::Time& stamp, const ControlOutput& out, const ControlInputs& in) {
    auto s = boost::make_shared<rossini_msgs::ScalingState>();
    s->header.stamp = stamp;
    s->header.frame_id = cell_.frame;
    s->alpha = out.scaling.alpha;
    s->delta_s = out.delta_s;
    s->beta = out.scaling.beta;
    s->s = out.s;
    s->s_dot = out.s_dot;
    s->hold_reason = out.hold_reason;
    s->protective_stop = out.protective_stop;
    s->binding = out.scaling.binding;
    s->command.assign(out.q_dot_cmd.data(), out.q_dot_cmd.data() + out.q_dot_cmd.size());
    if (in.shells) s->shells_stamp = ros::Time(in.shells->stamp);
    if (in.separation) s->separation_stamp = ros::Time(in.separation->stamp);
    for (std::size_t i = 0; i < out.points.size(); ++i) {
      s->control_points.push_back(out.points[i].name);
      s->distances.push_back(out.points[i].distance);
      s->velocities_toward_human.push_back(i < out.scaling.velocity_toward_human.size() ? out.scaling.velocity_toward_human[i] : 0.0);
      s->velocity_limits.push_back(out.points[i].v_max);
    }
    scaling_pub_.publish(s);
  }

  /// No joint state for longer than input_timeout (wall time: a stopped /clock must not hide it).
  void onWatchdog(const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (last_joint_wall_.isZero() || (ros::WallTime::now() - last_joint_wall_).toSec() < params_.input_timeout) return;
    if (controller_->hasTrajectory())
      NODELET_ERROR_THROTTLE(1.0, "execution %s: no joint state on %s for %.2f s: commanding zero velocity", params_.robot.c_str(),
                             rossini_msgs::topics::kJointStates.c_str(), (ros::WallTime::now() - last_joint_wall_).toSec());
    if (params_.control_interface == "velocity")
      publishCommand(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joint_names_.size())), last_q_);
  }

  // ---------------------------------------------------------------- ExecuteTask

  /// Waits one horizon period of sim time, polling the clock every millisecond of wall time, and returns
  /// after at most one wall second even if this process's clock does not advance (ros::Rate on sim time
  /// was seen to block the action thread for good), so that preemption and the checks keep running.
  void sleepTick() const {
    const double period = 1.0 / params_.horizon_rate;
    const ros::Time start = ros::Time::now();
    const ros::WallTime cap = ros::WallTime::now() + ros::WallDuration(std::max(1.0, period));
    while (ros::ok() && (ros::Time::now() - start).toSec() < period && ros::WallTime::now() < cap) {
      if (ros::Time::now() < start) return;  // the clock jumped back (a new simulation)
      ros::WallDuration(0.001).sleep();
    }
  }

  void abort(uint8_t error, const std::string& reason, const ros::Time& start) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      controller_->clear();
      controller_->hold("");
    }
    Result r;
    r.error = error;
    r.reason = reason;
    r.duration = (ros::Time::now() - start).toSec();
    r.replans = static_cast<uint32_t>(replans_);
    NODELET_WARN("execution %s: task aborted: %s", params_.robot.c_str(), reason.c_str());
    if (error == Result::PREEMPTED)
      server_->setPreempted(r, reason);
    else
      server_->setAborted(r, reason);
  }

  void execute(const rossini_msgs::ExecuteTaskGoalConstPtr& goal) {
    const ros::Time start = ros::Time::now();
    replans_ = 0;
    std::vector<Eigen::VectorXd> goals;
    if (goal->task_id == "home") {
      goals.push_back(home_);
    } else {
      try {
        const rossini_core::TaskGoalsSpec& t = cell_.task(goal->task_id);
        if (t.robot != params_.robot) return abort(Result::UNKNOWN_TASK, "task " + goal->task_id + " belongs to robot " + t.robot, start);
        if (!t.robot_capable || t.goals.empty())
          return abort(Result::UNKNOWN_TASK, "task " + goal->task_id + " is not robot-capable in " + cell_.name, start);
        goals = t.goals;
      } catch (const std::out_of_range& e) {
        return abort(Result::UNKNOWN_TASK, std::string("unknown task: ") + e.what(), start);
      }
    }
    for (std::size_t i = 0; i < goals.size(); ++i) {
      const std::string why = supervisor_->checkGoal(goals[i]);
      if (!why.empty()) return abort(Result::NO_PLAN, "goal " + std::to_string(i) + " of task " + goal->task_id + ": " + why, start);
    }
    // avoid_areas: the planner keeps every link out of the areas the human occupies, for this goal only.
    std::vector<KeepOutBox> keep_out;
    for (const auto& id : goal->avoid_areas) {
      const auto area = std::find_if(cell_.areas.begin(), cell_.areas.end(), [&](const auto& a) { return a.id == id; });
      if (area == cell_.areas.end())
        return abort(Result::INVALID_INPUT, "avoid_areas names area '" + id + "', which cell " + cell_.name + " does not have", start);
      keep_out.push_back({area->id, area->box});
    }
    struct KeepOutReset {
      MotionSupervisor& supervisor;
      ~KeepOutReset() { supervisor.setKeepOutAreas({}, Eigen::VectorXd()); }
    } keep_out_reset{*supervisor_};
    if (!keep_out.empty()) {
      Eigen::VectorXd q;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (have_output_) q = last_q_;
      }
      for (const auto& left_out : supervisor_->setKeepOutAreas(keep_out, q))
        NODELET_WARN("execution %s: task %s: the robot is already in area %s, which the human occupies: planning may pass through it",
                     params_.robot.c_str(), goal->task_id.c_str(), left_out.c_str());
      for (std::size_t i = 0; i < goals.size(); ++i) {
        const auto inside = supervisor_->keepOutViolations(goals[i]);
        if (!inside.empty())
          return abort(Result::NO_PLAN, "goal " + std::to_string(i) + " of task " + goal->task_id + " is in area " + inside.front() +
                                            ", which the human occupies (avoid_areas)", start);
      }
    }
    NODELET_INFO("execution %s: task %s, %zu goal configuration(s)", params_.robot.c_str(), goal->task_id.c_str(), goals.size());
    for (std::size_t i = 0; i < goals.size(); ++i) {
      // Plan from the current configuration; the human may block the start or the goal for a while.
      const ros::Time plan_start = ros::Time::now();
      std::string why = "no joint state received";
      while (ros::ok()) {
        if (server_->isPreemptRequested()) return abort(Result::PREEMPTED, "preempted while planning", start);
        std::optional<Eigen::VectorXd> q;
        std::vector<rossini_core::Capsule> human;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (have_output_ && last_output_.hold_cause != HoldCause::JointState) q = last_q_;
          if (shells_ && shells_->valid) human = shells_->capsules;
        }
        if (q) {
          supervisor_->setHumanCapsules(human);
          why = supervisor_->plan(*q, goals[i]);
          if (why.empty()) break;
        }
        if ((ros::Time::now() - plan_start).toSec() > params_.give_up_timeout)
          return abort(q ? Result::NO_PLAN : Result::INVALID_INPUT, "goal " + std::to_string(i) + ": " + why, start);
        sleepTick();
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        controller_->follow(supervisor_->trajectory());
        controller_->hold("");
        last_output_.finished = false;
      }
      double best_remaining = std::numeric_limits<double>::infinity();  // [s] of trajectory time left
      ros::Time progress_time = ros::Time::now();
      while (ros::ok()) {
        if (server_->isPreemptRequested()) return abort(Result::PREEMPTED, "preempted: the robot brakes to a stop", start);
        double s = 0.0, end = 0.0, alpha = 0.0;
        bool beta = false, finished = false, protective = false;
        std::string hold, binding;
        HoldCause cause = HoldCause::None;
        std::vector<rossini_core::Capsule> human;
        bool shells_ok = false;
        Eigen::VectorXd q_measured;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          s = controller_->s();
          beta = controller_->lastBeta();
          finished = last_output_.finished;
          alpha = last_output_.scaling.alpha;
          hold = last_output_.hold_reason;
          cause = last_output_.hold_cause;
          protective = last_protective_stop_;
          q_measured = last_q_;
          binding = last_output_.scaling.binding;
          end = supervisor_->trajectory().endTime();
          if (shells_ && shells_->valid) {
            human = shells_->capsules;
            shells_ok = true;
          }
        }
        if (finished) break;
        if (shells_ok) supervisor_->setHumanCapsules(human);
        const MotionSupervisor::Tick t =
            supervisor_->tick(ros::Time::now().toSec(), s, beta, alpha <= kAtRestAlpha ? &q_measured : nullptr);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (t.replanned) {
            controller_->replace(supervisor_->trajectory());
            ++replans_;
            NODELET_INFO("execution %s: replanned (%s)", params_.robot.c_str(), t.reason.c_str());
          }
          controller_->hold(t.failing ? "replanning failed: " + t.reason : "");
        }
        if (t.gave_up) return abort(Result::INFEASIBLE_HORIZON, "goal " + std::to_string(i) + ": " + t.reason, start);
        // No progress along the trajectory for give_up_timeout aborts the task with the cause: a stop or
        // bad input that persists, a horizon that stays infeasible, or a human who stays too close.
        // Progress: the trajectory time left falls kMinTaskProgress below its least value so far. (Counting s
        // alone, a held robot's beta replans, each a new law from rest along which s runs on while the robot
        // barely moves before it is held again, looked like progress, and the task never gave up.)
        if (end - s <= best_remaining - kMinTaskProgress) {
          best_remaining = end - s;
          progress_time = ros::Time::now();
        } else if ((ros::Time::now() - progress_time).toSec() > params_.give_up_timeout) {
          std::string why = !hold.empty()  ? hold
                            : protective   ? "the human stays within the protective separation distance"
                                           : "alpha is held at " + std::to_string(alpha) + " by " + binding;
          uint8_t code = Result::STOPPED;
          if (cause == HoldCause::Held) code = Result::INFEASIBLE_HORIZON;
          else if (cause == HoldCause::JointState || cause == HoldCause::Separation || cause == HoldCause::Shells)
            code = Result::INVALID_INPUT;
          return abort(code, "goal " + std::to_string(i) + ": no progress for " + std::to_string(params_.give_up_timeout) + " s: " + why, start);
        }
        rossini_msgs::ExecuteTaskFeedback f;
        f.goal_index = static_cast<uint32_t>(i);
        f.goal_count = static_cast<uint32_t>(goals.size());
        f.progress = end > 0.0 ? s / end : 0.0;
        f.alpha = alpha;
        server_->publishFeedback(f);
        sleepTick();
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      controller_->clear();
    }
    Result r;
    r.error = Result::SUCCESS;
    r.duration = (ros::Time::now() - start).toSec();
    r.replans = static_cast<uint32_t>(replans_);
    NODELET_INFO("execution %s: task %s done in %.2f s (%d replans)", params_.robot.c_str(), goal->task_id.c_str(), r.duration, replans_);
    server_->setSucceeded(r);
  }

  Params params_;
  rossini_core::CellDescription cell_;
  rossini_core::RobotModel model_;
  Eigen::VectorXd home_;
  std::vector<std::string> joint_names_;
  std::unique_ptr<ExecutionController> controller_;
  std::unique_ptr<MotionSupervisor> supervisor_;  ///< used by the action thread only
  std::unique_ptr<Server> server_;
  ros::Publisher command_pub_, scaling_pub_;
  ros::Subscriber joint_sub_, shells_sub_, separation_sub_;
  ros::WallTimer watchdog_;

  std::mutex mutex_;  ///< guards everything below and controller_
  std::optional<HumanShells> shells_;
  std::optional<SeparationInput> separation_;
  ControlOutput last_output_;
  bool have_output_ = false;
  bool last_protective_stop_ = false;
  Eigen::VectorXd last_q_;
  ros::WallTime last_joint_wall_;
  int replans_ = 0;
};

}  // namespace rossini_execution

PLUGINLIB_EXPORT_CLASS(rossini_execution::ExecutionNodelet, nodelet::Nodelet)
