/// rossini_execution/ExecutionNodelet: the flexible execution and safety layers (thesis chapter 3, section
/// 4.2.4) for one robot of a cell (README.md has the parameters, topics and fail-safe rules).
///
/// - Control loop: every joint state of the robot (published by the robot at its control rate) runs one
///   ExecutionController cycle and publishes the command (velocity, or the integrated position for
///   position-controlled robots, eq. 3.20) and rossini_msgs/ScalingState. A wall timer commands zero while
///   no joint state arrives.
/// - Planning: the ExecuteTask action thread plans every goal configuration of the task (cell database, or the
///   goal's configuration) with a MotionSupervisor and ticks it at the horizon rate (Alg. 4-5, beta replans),
///   handing merged trajectories to the control loop. Preemption clears the trajectory: the robot brakes and holds.
/// - FollowJointTrajectory (rossini_control_msgs, control_msgs' fields and MD5 sums): a trajectory from MoveIt or a
///   user's script, its path followed under the same scaling and stops, without replanning (TaskExecution::
///   startPath). One goal at a time across both actions: a goal that arrives while the other action runs one is
///   refused, naming it.
/// - dynamic_reconfigure (cfg/ExecutionTuning.cfg): alpha_min, the beta replans and the horizon rate, the tuning
///   values that are not safety limits, change at run time; /diagnostics reports the values in use.
#include "rossini_execution/execution_controller.h"
#include "rossini_execution/execution_health.h"
#include "rossini_execution/motion_supervisor.h"
#include "rossini_execution/task_execution.h"

#include <rossini_control_msgs/FollowJointTrajectoryAction.h>
#include <rossini_core/description.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/ExecuteTaskAction.h>
#include <rossini_msgs/ScalingState.h>
#include <rossini_msgs/Separation.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/joint_state.h>
#include <rossini_ros/params.h>
#include <rossini_ros/robot_bases.h>
#include <rossini_ros/robot_model.h>
#include <rossini_ros/task_status.h>
#include <rossini_ros/topics.h>

#include <actionlib/server/simple_action_server.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rossini_execution/ExecutionTuningConfig.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/Int64.h>
#include <std_srvs/Trigger.h>
#include <pluginlib/class_list_macros.hpp>

#include <boost/make_shared.hpp>
#include <boost/thread/recursive_mutex.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rossini_execution {

namespace {

using rossini_ros::optionalParam;
using rossini_ros::requiredParam;
using Result = rossini_msgs::ExecuteTaskResult;
using Server = actionlib::SimpleActionServer<rossini_msgs::ExecuteTaskAction>;
using TrajectoryServer = actionlib::SimpleActionServer<rossini_control_msgs::FollowJointTrajectoryAction>;
using TrajectoryResult = rossini_control_msgs::FollowJointTrajectoryResult;
using TuningServer = dynamic_reconfigure::Server<ExecutionTuningConfig>;

}  // namespace

class ExecutionNodelet : public nodelet::Nodelet {
 public:
  /// The nodelet's own parameters; the layer's are read straight into the core's option structs (README.md
  /// lists them all, config/execution.yaml sets them).
  struct Params {
    std::string cell_file;          ///< required: cells/<cell>.yaml (robot, task database, static geometry)
    std::string description_dir;    ///< rossini_description directory
    std::string robot;              ///< required: robot instance name in the cell
    std::string control_interface;  ///< "velocity" | "position"; empty: the model's
    std::string command_topic;      ///< empty: rossini_ros::topics::velocityCommand / positionCommand of the robot
    /// false: commands only while a goal runs and until the robot is at rest after it (a ros_control group
    /// controller keeps its last command, a zero velocity or the held position)
    bool command_when_idle = true;
    /// ids of the cell's static geometry to leave out (Table 6.1 without section 6.1.4's obstacles)
    std::vector<std::string> ignore_static_geometry;
    double rate = 0.0;                      ///< [Hz] control rate, T_r = 1 / rate; <= 0: the model's control.rate
    double horizon_rate = 20.0;             ///< [Hz] Alg. 4 horizon checks
    double speed_scale = 1.0;               ///< nominal trajectories use this fraction of the joint velocity limits
    ExecutionControllerOptions controller;  ///< limits and ssm are filled from the robot model and the cell
    MotionSupervisorOptions supervisor;     ///< joint limits are filled from the robot model
    TaskExecutionOptions task;
  };

  /// Unloaded (its loader died, or the manager shuts down): the running task brakes and ends now, while the
  /// control loop still runs and before the members the action thread uses are destroyed (the server's destructor
  /// would wait for the task to end by itself, e.g. after give_up_timeout, with those members already gone).
  ~ExecutionNodelet() override {
    unloading_ = true;
    tuning_server_.reset();
    if (server_) server_->shutdown();
    if (trajectory_server_) trajectory_server_->shutdown();
    // The callbacks use the members declared after the subscriptions, which are destroyed first.
    watchdog_.stop();
    diagnostics_timer_.stop();
    for (ros::Subscriber* sub : {&joint_sub_, &shells_sub_, &separation_sub_}) sub->shutdown();
    hold_srv_.shutdown();
    unhold_srv_.shutdown();
  }

  void onInit() override {
    try {
      configure(getMTPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("execution: %s", e.what());
      throw;
    }
    connect(getMTNodeHandle());
  }

 private:
  /// Reads the parameters, loads the cell and the robot model, fills the option structs and builds the cores;
  /// throws naming the bad parameter or file.
  void configure(const ros::NodeHandle& pnh) {
    params_ = readParameters(pnh);
    cell_ = rossini_core::withoutStaticGeometry(rossini_core::loadCell(params_.cell_file, params_.description_dir),
                                                params_.ignore_static_geometry);
    for (const auto& line : rossini_ros::applyRobotBasesFromTf(cell_, pnh, params_.description_dir))
      NODELET_INFO("execution %s: %s", params_.robot.c_str(), line.c_str());
    if (!params_.ignore_static_geometry.empty())
      NODELET_WARN("execution %s: plans ignore %zu of the cell's static geometry (parameter ignore_static_geometry)",
                   params_.robot.c_str(), params_.ignore_static_geometry.size());
    const rossini_core::RobotInstance& instance = cell_.robot(params_.robot);
    std::string said;
    model_ = rossini_ros::robotModelFor(pnh, params_.description_dir, instance.model, true, &said);
    NODELET_INFO("execution %s: %s", params_.robot.c_str(), said.c_str());
    if (params_.control_interface.empty()) params_.control_interface = model_.control_interface;
    if (params_.control_interface != "velocity" && params_.control_interface != "position")
      throw std::runtime_error("parameter " + pnh.resolveName("control_interface") +
                               " must be velocity or position, not '" + params_.control_interface + "'");
    // Chapter 3 is a joint-space method: it drives an arm, or an arm on an omnidirectional base, which is a single
    // integrator on every joint as well (section 6.1's model (6.1); Table 6.1 compares the two on the MPO-500). A
    // differential drive cannot follow a joint-space path sideways.
    if (model_.kind == rossini_core::RobotKind::DiffDrive)
      throw std::runtime_error("robot " + params_.robot + " (" + instance.model +
                               ") has a differential-drive base; this nodelet drives arms and omnidirectional bases");
    const rossini_core::KinematicChain chain = model_.chain();
    const double rate = params_.rate > 0.0 ? params_.rate : model_.control_rate;

    ExecutionControllerOptions& co = params_.controller;
    const rossini_core::BoxLimits box = rossini_core::boxLimits(model_, chain);
    co.limits.qd_max = box.velocity;
    co.limits.qd_min = -co.limits.qd_max;
    co.limits.qdd_max = box.acceleration;
    co.limits.qdd_min = -co.limits.qdd_max;
    co.limits.T_r = 1.0 / rate;
    // A base that holds each command for its own period reacts no sooner than that (robots/<model>.yaml).
    co.ssm = rossini_core::ssmForBase(cell_.requireSafety("the execution layer"), model_);
    if (co.ssm.reaction_time < co.limits.T_r)
      NODELET_WARN(
          "execution %s: the ISO rows' reaction time T_r = %.3f s (%s, safety.reaction_time) is shorter than the "
          "command period %.3f s; set it to the robot's real reaction time",
          params_.robot.c_str(), co.ssm.reaction_time, cell_.file.c_str(), co.limits.T_r);
    MotionSupervisorOptions& so = params_.supervisor;
    so.dynamic.qd_max = co.limits.qd_max * params_.speed_scale;
    so.dynamic.qdd_max = co.limits.qdd_max;
    try {
      co.validate(chain.dof());
      so.validate();
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("parameter " + pnh.getNamespace() + "/" + e.what());
    }
    controller_ = std::make_unique<ExecutionController>(chain, instance.base_pose.isometry(), co);
    supervisor_ = std::make_unique<MotionSupervisor>(chain, instance.base_pose.isometry(), cell_.static_geometry, so);
    task_ = std::make_unique<TaskExecution>(cell_, params_.robot, instance.home, *supervisor_, params_.task,
                                            [] { return ros::Time::now().toSec(); });
    joint_names_ = chain.jointNames();
  }

  /// Advertises and subscribes every interface (README.md) and starts the action servers.
  void connect(ros::NodeHandle& nh) {
    const std::string command_topic = !params_.command_topic.empty() ? params_.command_topic
                                      : params_.control_interface == "velocity"
                                          ? rossini_ros::topics::velocityCommand(params_.robot)
                                          : rossini_ros::topics::positionCommand(params_.robot);
    command_pub_ = nh.advertise<std_msgs::Float64MultiArray>(command_topic, 1);
    scaling_pub_ = nh.advertise<rossini_msgs::ScalingState>(rossini_ros::topics::kScalingState, 50);
    speed_scaling_pub_ = nh.advertise<std_msgs::Float64>(rossini_ros::topics::kSpeedScaling, 10);
    speed_override_pub_ = nh.advertise<std_msgs::Int64>(rossini_ros::topics::kSpeedOverride, 10);
    hold_srv_ = nh.advertiseService(rossini_ros::topics::kHoldService, &ExecutionNodelet::onHold, this);
    unhold_srv_ = nh.advertiseService(rossini_ros::topics::kUnholdService, &ExecutionNodelet::onUnhold, this);
    joint_sub_ = nh.subscribe(rossini_ros::topics::kJointStates, 1, &ExecutionNodelet::onJointState, this,
                              ros::TransportHints().tcpNoDelay());
    shells_sub_ = nh.subscribe(rossini_ros::topics::kHumanShells, 1, &ExecutionNodelet::onShells, this,
                               ros::TransportHints().tcpNoDelay());
    separation_sub_ = nh.subscribe(rossini_ros::topics::kSeparation, 1, &ExecutionNodelet::onSeparation, this,
                                   ros::TransportHints().tcpNoDelay());
    // Checked four times per input_timeout: silent joint states get a zero command within 1.25 input_timeout.
    watchdog_ = nh.createWallTimer(ros::WallDuration(params_.controller.input_timeout / 4.0),
                                   &ExecutionNodelet::onWatchdog, this);
    health_.emplace(params_.controller.input_timeout);
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, getMTPrivateNodeHandle(), getName());
    updater_->setHardwareID(params_.robot);
    updater_->add("execution " + params_.robot, this, &ExecutionNodelet::diagnose);
    // Wall time: a stopped /clock must not silence the diagnostics that say the joint states stopped.
    diagnostics_timer_ =
        nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { updater_->force_update(); });
    task_status_ = std::make_unique<rossini_ros::TaskStatusService>(nh);
    server_ = std::make_unique<Server>(
        nh, rossini_ros::topics::kExecuteTaskAction,
        [this](const rossini_msgs::ExecuteTaskGoalConstPtr& goal) { execute(goal); }, false);
    server_->start();
    startTuning();
    trajectory_server_ = std::make_unique<TrajectoryServer>(
        nh, rossini_ros::topics::kFollowJointTrajectoryAction,
        [this](const rossini_control_msgs::FollowJointTrajectoryGoalConstPtr& goal) { followTrajectory(goal); }, false);
    trajectory_server_->start();
    const rossini_core::SsmParameters& ssm = controller_->options().ssm;
    NODELET_INFO(
        "execution %s: %s (%zu joints), %s commands on %s at %.0f Hz, SSM of the cell (a_max %.2f m/s^2, T_r %.3f s, "
        "C + Z_d + Z_r %.3f m), alpha_min %.2f, beta %s, RS4 %s, shells %s",
        params_.robot.c_str(), model_.model.c_str(), joint_names_.size(), params_.control_interface.c_str(),
        command_pub_.getTopic().c_str(), 1.0 / controller_->options().limits.T_r, ssm.max_deceleration,
        ssm.reaction_time, ssm.constantTerms(), params_.controller.limits.alpha_min,
        params_.supervisor.beta_enabled ? "on" : "off", params_.controller.use_separation ? "required" : "off",
        params_.controller.use_shells ? "required" : "off");
  }

  /// The defaults that differ from the core's are the nodelet's own (goal_tolerance 2 mm, planning_time
  /// 0.5 s, give_up_timeout 10 s); horizon_clearance defaults to human_clearance.
  static Params readParameters(const ros::NodeHandle& pnh) {
    Params p;
    p.cell_file = requiredParam<std::string>(pnh, "cell_file");
    p.robot = requiredParam<std::string>(pnh, "robot");
    p.description_dir = rossini_ros::packagePathParam(pnh, "description_dir", "rossini_description");
    p.control_interface = optionalParam(pnh, "control_interface", p.control_interface);
    p.command_topic = optionalParam(pnh, "command_topic", p.command_topic);
    p.command_when_idle = optionalParam(pnh, "command_when_idle", p.command_when_idle);
    p.ignore_static_geometry = optionalParam(pnh, "ignore_static_geometry", p.ignore_static_geometry);
    p.rate = optionalParam(pnh, "rate", p.rate);
    for (const char* retired : {"ssm_preset", "ssm_reaction_time"})
      rossini_ros::refuseRetiredParam(pnh, retired, rossini_ros::safetyValuesInCell(p.cell_file));
    p.horizon_rate = optionalParam(pnh, "horizon_rate", p.horizon_rate);
    p.speed_scale = optionalParam(pnh, "speed_scale", p.speed_scale);
    if (!(p.horizon_rate > 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("horizon_rate") + " must be > 0");
    if (!(p.speed_scale > 0.0 && p.speed_scale <= 1.0))
      throw std::runtime_error("parameter " + pnh.resolveName("speed_scale") + " must be in (0, 1]");

    ExecutionControllerOptions& c = p.controller;
    c.goal_tolerance = 2e-3;
    c.limits.alpha_min = optionalParam(pnh, "alpha_min", c.limits.alpha_min);
    c.input_timeout = optionalParam(pnh, "input_timeout", c.input_timeout);
    c.use_separation = optionalParam(pnh, "use_separation", c.use_separation);
    c.use_shells = optionalParam(pnh, "use_shells", c.use_shells);
    c.retreat_in_protective_stop = optionalParam(pnh, "retreat_in_protective_stop", c.retreat_in_protective_stop);
    c.speed_limit_margin = optionalParam(pnh, "speed_limit_margin", c.speed_limit_margin);
    c.use_separation_rows = optionalParam(pnh, "use_separation_rows", c.use_separation_rows);
    c.separation_distance_margin = optionalParam(pnh, "separation_distance_margin", c.separation_distance_margin);
    c.separation_frame_period = optionalParam(pnh, "separation_frame_period", c.separation_frame_period);
    c.separation_direction_cone = optionalParam(pnh, "separation_direction_cone", c.separation_direction_cone);
    c.human_bound.max_speed = optionalParam(pnh, "human_max_speed", c.human_bound.max_speed);
    c.human_bound.max_acceleration = optionalParam(pnh, "human_max_acceleration", c.human_bound.max_acceleration);
    c.goal_tolerance = optionalParam(pnh, "goal_tolerance", c.goal_tolerance);
    c.tracking_gain = optionalParam(pnh, "tracking_gain", c.tracking_gain);

    MotionSupervisorOptions& s = p.supervisor;
    s.planner.time_limit = 0.5;
    s.give_up_timeout = 10.0;
    s.beta_enabled = optionalParam(pnh, "beta_enabled", s.beta_enabled);
    s.beta_replan_period = optionalParam(pnh, "beta_replan_period", s.beta_replan_period);
    s.dynamic.horizon = optionalParam(pnh, "horizon", s.dynamic.horizon);
    s.dynamic.horizon_step = optionalParam(pnh, "horizon_step", s.dynamic.horizon_step);
    s.planner.time_limit = optionalParam(pnh, "planning_time", s.planner.time_limit);
    s.clearance = optionalParam(pnh, "clearance", s.clearance);
    s.human_clearance = optionalParam(pnh, "human_clearance", s.human_clearance);
    s.horizon_clearance = optionalParam(pnh, "horizon_clearance", s.human_clearance);
    s.give_up_timeout = optionalParam(pnh, "give_up_timeout", s.give_up_timeout);
    p.task.give_up_timeout = s.give_up_timeout;  // one rule for the supervisor's horizon and the task's progress
    return p;
  }

  /// The dynamic_reconfigure server, started with the values read at configure() (not the .cfg defaults).
  void startTuning() {
    horizon_rate_ = params_.horizon_rate;
    beta_enabled_ = params_.supervisor.beta_enabled;
    beta_replan_period_ = params_.supervisor.beta_replan_period;
    tuning_server_ = std::make_unique<TuningServer>(tuning_mutex_, getMTPrivateNodeHandle());
    ExecutionTuningConfig initial;
    initial.alpha_min = params_.controller.limits.alpha_min;
    initial.beta_enabled = params_.supervisor.beta_enabled;
    initial.beta_replan_period = params_.supervisor.beta_replan_period;
    initial.horizon_rate = params_.horizon_rate;
    tuning_server_->updateConfig(initial);
    tuning_server_->setCallback([this](ExecutionTuningConfig& c, std::uint32_t) { onTuning(c); });
  }

  /// alpha_min reaches the controller at once (under the lock of the control loop); the beta replans reach the
  /// supervisor at the action thread's next tick (it is the action thread's); the horizon rate at its next sleep.
  void onTuning(ExecutionTuningConfig& c) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      controller_->setAlphaMin(c.alpha_min);
    } catch (const std::invalid_argument& e) {
      NODELET_ERROR("execution %s: reconfigure refused: %s", params_.robot.c_str(), e.what());
      c.alpha_min = controller_->options().limits.alpha_min;
    }
    beta_enabled_ = c.beta_enabled;
    beta_replan_period_ = c.beta_replan_period;
    beta_pending_ = true;
    horizon_rate_ = c.horizon_rate;
    NODELET_INFO("execution %s: tuning: alpha_min %.2f, beta %s (at most one replan per %.2f s), horizon %.1f Hz",
                 params_.robot.c_str(), c.alpha_min, c.beta_enabled ? "on" : "off", c.beta_replan_period,
                 c.horizon_rate);
  }

  /// In the action thread, before a tick: the beta replans as dynamic_reconfigure last set them.
  void applyBetaTuning() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!beta_pending_) return;
    supervisor_->setBetaReplanning(beta_enabled_, beta_replan_period_);
    beta_pending_ = false;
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
    rossini_ros::CapsuleSet human = rossini_ros::capsulesOf(*msg, rossini_msgs::Capsule::OWNER_HUMAN);
    s.capsules = std::move(human.capsules);
    s.velocities = std::move(human.velocities);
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
    if (msg->header.frame_id != cell_.frame) {
      s.valid = false;
      s.reason = "separation in frame '" + msg->header.frame_id + "', expected '" + cell_.frame + "'";
    }
    s.min_distance = msg->min_distance;
    s.closest_robot_point =
        rossini_core::Vec3(msg->closest_robot_point.x, msg->closest_robot_point.y, msg->closest_robot_point.z);
    s.direction = rossini_core::Vec3(msg->direction.x, msg->direction.y, msg->direction.z);
    s.human_speed = msg->human_speed;
    for (const auto& l : msg->links) {
      LinkSeparationInput in;
      in.link = l.link;
      in.distance = l.distance;
      in.robot_point = rossini_core::Vec3(l.robot_point.x, l.robot_point.y, l.robot_point.z);
      in.direction = rossini_core::Vec3(l.direction.x, l.direction.y, l.direction.z);
      s.links.push_back(in);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    separation_ = s;
  }

  // ---------------------------------------------------------------- control loop

  void onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
    rossini_ros::JointReading joints = rossini_ros::readJoints(*msg, joint_names_);
    if (joints.status == rossini_ros::JointReading::Status::OtherRobot) return;
    if (joints.ok() && joints.q_dot.size() == 0) {
      joints.status = rossini_ros::JointReading::Status::Malformed;
      joints.error = "joint state has no velocities";
    }
    if (!joints.ok()) {
      // A cycle all the same: the controller holds the robot (HoldCause::JointState) and says so.
      NODELET_ERROR_THROTTLE(1.0, "execution %s: %s: holding", params_.robot.c_str(), joints.error.c_str());
      joints.q = joints.q_dot = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(joint_names_.size()), std::nan(""));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    // One control cycle per T_r (~rate) of joint-state time, on a grid of period T_r: a driver may publish joint
    // states faster than the robot takes commands (the Schindler arm: set-points every 20 ms, the Whirlpool arm
    // every 100 ms). A cycle is due from 5 % of T_r before its grid time (the stamps' jitter); after a gap of more
    // than a period the grid restarts at the stamp, and so does a stamp that goes back (a restarted clock).
    const double stamp = msg->header.stamp.toSec();
    const double T_r = controller_->options().limits.T_r;
    if (stamp >= last_cycle_stamp_ && stamp < next_cycle_stamp_ - 0.05 * T_r) return;
    next_cycle_stamp_ =
        stamp < last_cycle_stamp_ || stamp > next_cycle_stamp_ + T_r ? stamp + T_r : next_cycle_stamp_ + T_r;
    last_cycle_stamp_ = stamp;
    ControlInputs in;
    in.time = stamp;
    in.q = joints.q;
    in.q_dot = joints.q_dot;
    in.shells = shells_;
    in.separation = separation_;
    last_joint_wall_ = ros::WallTime::now();
    const ControlOutput out = controller_->step(in);
    health_->recordCycle(out, last_joint_wall_.toSec());
    last_output_ = out;
    last_protective_stop_ = out.protective_stop;
    have_output_ = true;
    if (out.hold_cause != HoldCause::None && out.hold_cause != HoldCause::Idle)
      NODELET_WARN_THROTTLE(1.0, "execution %s: holding: %s", params_.robot.c_str(), out.hold_reason.c_str());
    if (in.q.allFinite()) last_q_ = in.q;
    const bool commanded = commandDue(out, in.q_dot);
    if (commanded) publishCommand(out.q_dot_cmd, in.q);
    publishScaling(msg->header.stamp, out, in, commanded);
    publishOverride(out.scaling.alpha);
  }

  /// Whether this cycle publishes its command (under mutex_): always with command_when_idle; else while a goal runs
  /// or the controller has a trajectory, and after that until a cycle that commands zero with the robot at rest
  /// (that cycle's command is the last one). An input hold without a trajectory (a camera gone while idle, inputs
  /// not yet there at start) commands nothing: the arm is the user's controller's until a goal comes.
  bool commandDue(const ControlOutput& out, const Eigen::VectorXd& q_dot) {
    if (params_.command_when_idle) return true;
    if (goal_active_ || controller_->hasTrajectory()) {
      silent_ = false;
      return true;
    }
    if (silent_) return false;
    silent_ = q_dot.allFinite() && q_dot.cwiseAbs().maxCoeff() < kAtRest && out.q_dot_cmd.isZero(0.0);
    return true;
  }
  static constexpr double kAtRest = 1e-3;  ///< [rad/s | m/s] every joint slower than this: at rest

  /// alpha for stacks that keep their own controller: Float64 in [0, 1] and Int64 floor(100 alpha) (never
  /// rounded up). Only while someone listens: two more messages per control cycle cost CPU.
  void publishOverride(double alpha) {
    const double a = std::isfinite(alpha) ? std::clamp(alpha, 0.0, 1.0) : 0.0;
    if (speed_scaling_pub_.getNumSubscribers() > 0) {
      auto m = boost::make_shared<std_msgs::Float64>();
      m->data = a;
      speed_scaling_pub_.publish(m);
    }
    if (speed_override_pub_.getNumSubscribers() > 0) {
      auto m = boost::make_shared<std_msgs::Int64>();
      m->data = static_cast<std::int64_t>(std::floor(100.0 * a + 1e-9));
      speed_override_pub_.publish(m);
    }
  }

  bool onHold(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    controller_->externalHold("held by " + hold_srv_.getService() + " (call " + unhold_srv_.getService() +
                              " to resume)");
    NODELET_WARN("execution %s: held by %s", params_.robot.c_str(), hold_srv_.getService().c_str());
    res.success = true;
    res.message = "holding: alpha = 0 from the next control cycle";
    return true;
  }

  bool onUnhold(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    res.success = controller_->externallyHeld();
    res.message = res.success ? "resumed" : "was not held";
    controller_->releaseExternalHold();
    NODELET_INFO("execution %s: %s by %s", params_.robot.c_str(), res.message.c_str(),
                 unhold_srv_.getService().c_str());
    return true;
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

  void publishScaling(const ros::Time& stamp, const ControlOutput& out, const ControlInputs& in, bool commanded) {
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
    s->protective_stop_detail = out.protective_detail;
    s->binding = out.scaling.binding;
    s->command.assign(out.q_dot_cmd.data(), out.q_dot_cmd.data() + out.q_dot_cmd.size());
    s->commanded = commanded;
    if (in.shells) s->shells_stamp = ros::Time(in.shells->stamp);
    if (in.separation) s->separation_stamp = ros::Time(in.separation->stamp);
    for (std::size_t i = 0; i < out.points.size(); ++i) {
      s->control_points.push_back(out.points[i].name);
      s->distances.push_back(out.points[i].distance);
      s->velocities_toward_human.push_back(
          i < out.scaling.velocity_toward_human.size() ? out.scaling.velocity_toward_human[i] : 0.0);
      s->velocity_limits.push_back(out.points[i].v_max);
    }
    scaling_pub_.publish(s);
  }

  /// /diagnostics (ExecutionHealth): error while an input holds the robot or the joint states have stopped, warning
  /// while an RS4 stop, a hold request, a failed replan or a protective stop holds it.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ExecutionHealth::Status s = health_->status(ros::WallTime::now().toSec(), running_goal_);
    stat.summary(static_cast<std::uint8_t>(s.level), s.message);
    for (const auto& [key, value] : s.values) stat.add(key, value);
    stat.add("alpha_min", controller_->options().limits.alpha_min);
    stat.add("beta replans", beta_enabled_ ? "on" : "off");
    stat.add("beta replan period [s]", beta_replan_period_);
    stat.add("horizon rate [Hz]", horizon_rate_.load());
  }

  /// No joint state for longer than input_timeout (wall time: a stopped /clock must not hide it).
  void onWatchdog(const ros::WallTimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (last_joint_wall_.isZero() ||
        (ros::WallTime::now() - last_joint_wall_).toSec() < params_.controller.input_timeout)
      return;
    if (controller_->hasTrajectory())
      NODELET_ERROR_THROTTLE(1.0, "execution %s: no joint state on %s for %.2f s: commanding zero velocity",
                             params_.robot.c_str(), joint_sub_.getTopic().c_str(),
                             (ros::WallTime::now() - last_joint_wall_).toSec());
    if (params_.control_interface == "velocity" && (params_.command_when_idle || goal_active_ || !silent_))
      publishCommand(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joint_names_.size())), last_q_);
  }

  // ---------------------------------------------------------------- ExecuteTask

  /// Waits one horizon period of sim time, polling the clock every millisecond of wall time, and returns
  /// after at most one wall second even if this process's clock does not advance (ros::Rate on sim time
  /// was seen to block the action thread for good), so that preemption and the checks keep running.
  void sleepTick() const {
    const double period = 1.0 / horizon_rate_;
    const ros::Time start = ros::Time::now();
    const ros::WallTime cap = ros::WallTime::now() + ros::WallDuration(std::max(1.0, period));
    while (ros::ok() && !unloading_ && (ros::Time::now() - start).toSec() < period && ros::WallTime::now() < cap) {
      if (ros::Time::now() < start) return;  // the clock jumped back (a new simulation)
      ros::WallDuration(0.001).sleep();
    }
  }

  static uint8_t resultCode(TaskOutcome outcome) {
    switch (outcome) {
      case TaskOutcome::Running:
      case TaskOutcome::Success: return Result::SUCCESS;
      case TaskOutcome::UnknownTask: return Result::UNKNOWN_TASK;
      case TaskOutcome::NoPlan: return Result::NO_PLAN;
      case TaskOutcome::InvalidInput: return Result::INVALID_INPUT;
      case TaskOutcome::Stopped: return Result::STOPPED;
      case TaskOutcome::InfeasibleHorizon: return Result::INFEASIBLE_HORIZON;
      case TaskOutcome::Preempted: return Result::PREEMPTED;
    }
    return Result::INVALID_INPUT;
  }

  /// The controller's latest cycle and the latest valid shells, for TaskExecution (under the lock); `preempt`: the
  /// client of the running goal asked to cancel it.
  TaskInputs taskInputs(bool preempt) const {
    TaskInputs in;
    in.preempt_requested = preempt || unloading_;
    std::lock_guard<std::mutex> lock(mutex_);
    ControllerSnapshot& c = in.controller;
    if (have_output_) c.q = last_q_;
    c.s = controller_->s();
    c.beta = controller_->lastBeta();
    c.finished = last_output_.finished;
    c.alpha = last_output_.scaling.alpha;
    c.hold_reason = last_output_.hold_reason;
    c.hold_cause = last_output_.hold_cause;
    c.protective_stop = last_protective_stop_;
    c.binding = last_output_.scaling.binding;
    if (shells_ && shells_->valid) in.human = shells_->capsules;
    return in;
  }

  /// Applies a step's command to the controller and logs it.
  void apply(const TaskStep& step) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      switch (step.command) {
        case TaskStep::Command::None: break;
        case TaskStep::Command::Follow:
          controller_->follow(*step.trajectory);
          last_output_.finished = false;
          break;
        case TaskStep::Command::Replace: controller_->replace(*step.trajectory); break;
        case TaskStep::Command::Clear: controller_->clear(); break;
      }
      if (step.hold) controller_->hold(*step.hold);
    }
    for (const auto& w : step.warnings) NODELET_WARN("execution %s: %s", params_.robot.c_str(), w.c_str());
    if (step.replan != ReplanKind::None)
      NODELET_INFO("execution %s: replanned (%s)", params_.robot.c_str(), step.replanned.c_str());
  }

  /// From a start()'s step: applies steps and ticks at the horizon rate until the task ends; `feedback` publishes
  /// the feedback of a step that has some; `preempted` says whether the goal's client asked to cancel it.
  TaskStep runTask(TaskStep step, const std::function<void(const TaskStep&)>& feedback,
                   const std::function<bool()>& preempted) {
    while (true) {
      apply(step);
      if (step.feedback) feedback(step);
      if (step.outcome != TaskOutcome::Running) return step;
      if (!step.again) sleepTick();
      TaskInputs in = taskInputs(preempted());
      in.preempt_requested |= !ros::ok() || unloading_;  // shutting down or unloaded: brake and hold
      applyBetaTuning();
      step = task_->tick(in);
    }
  }

  void publishTaskFeedback(const TaskStep& step) {
    rossini_msgs::ExecuteTaskFeedback f;
    f.goal_index = static_cast<uint32_t>(step.goal_index);
    f.goal_count = static_cast<uint32_t>(step.goal_count);
    f.progress = step.progress;
    f.alpha = step.alpha;
    f.replan = step.replan == ReplanKind::Horizon ? rossini_msgs::ExecuteTaskFeedback::REPLAN_HORIZON
               : step.replan == ReplanKind::Beta  ? rossini_msgs::ExecuteTaskFeedback::REPLAN_BETA
                                                  : rossini_msgs::ExecuteTaskFeedback::REPLAN_NONE;
    f.replan_reason = step.replanned;
    f.replans = static_cast<uint32_t>(step.replans);
    server_->publishFeedback(f);
  }

  /// The goal of the other action if one runs (then `lock` is not held), else "" with `lock` held.
  std::string claim(std::unique_lock<std::mutex>& lock) {
    lock = std::unique_lock<std::mutex>(goal_mutex_, std::try_to_lock);
    if (lock.owns_lock()) return {};
    std::lock_guard<std::mutex> guard(mutex_);
    return "the execution layer of robot " + params_.robot + " is carrying out " + running_goal_ +
           ": cancel it first (one goal at a time)";
  }
  /// A goal starts (`what` names it for the refusal of the other action) or, with "", ends.
  void setRunning(const std::string& what) {
    std::lock_guard<std::mutex> guard(mutex_);
    running_goal_ = what;
    goal_active_ = !what.empty();
  }

  void execute(const rossini_msgs::ExecuteTaskGoalConstPtr& goal) {
    task_status_->started(*goal);
    const std::string what = goal->task_id.empty() ? "a configuration (ExecuteTask)" : "task " + goal->task_id;
    std::unique_lock<std::mutex> busy;
    const std::string refusal = claim(busy);
    const auto preempted = [this] { return server_->isPreemptRequested(); };
    TaskStep step;
    if (!refusal.empty()) {
      step.outcome = TaskOutcome::InvalidInput;
      step.reason = refusal;
    } else if (goal->task_id.empty() == goal->configuration.empty()) {
      step.outcome = TaskOutcome::InvalidInput;
      step.reason = "an ExecuteTask goal names a task_id or gives a configuration, not both and not neither";
    } else {
      setRunning(what);
      step = goal->task_id.empty()
                 ? task_->startConfiguration(
                       Eigen::Map<const Eigen::VectorXd>(goal->configuration.data(),
                                                         static_cast<Eigen::Index>(goal->configuration.size())),
                       goal->avoid_areas, taskInputs(preempted()))
                 : task_->start(goal->task_id, goal->avoid_areas, taskInputs(preempted()));
      if (step.outcome == TaskOutcome::Running)
        NODELET_INFO("execution %s: %s, %zu goal configuration(s)", params_.robot.c_str(), what.c_str(),
                     task_->goals().size());
      step = runTask(step, [this](const TaskStep& s) { publishTaskFeedback(s); }, preempted);
      setRunning("");
    }
    Result r;
    r.error = resultCode(step.outcome);
    r.reason =
        unloading_ ? "the execution layer was unloaded (its process or its loader ended): " + step.reason : step.reason;
    r.duration = step.duration;
    r.replans = static_cast<uint32_t>(step.replans);
    task_status_->finished(r);
    if (step.outcome == TaskOutcome::Success) {
      NODELET_INFO("execution %s: %s done in %.2f s (%d replans)", params_.robot.c_str(), what.c_str(), r.duration,
                   step.replans);
      server_->setSucceeded(r);
      return;
    }
    NODELET_WARN("execution %s: task aborted: %s", params_.robot.c_str(), step.reason.c_str());
    if (step.outcome == TaskOutcome::Preempted)
      server_->setPreempted(r, step.reason);
    else
      server_->setAborted(r, step.reason);
  }

  // ---------------------------------------------------------------- FollowJointTrajectory

  /// The goal's points in the robot's joint order and their times, or the refusal (error code and reason).
  struct TrajectoryGoal {
    std::vector<Eigen::VectorXd> points;
    std::vector<double> times;  ///< [s] time_from_start
    int32_t error = TrajectoryResult::SUCCESSFUL;
    std::string reason;
  };
  TrajectoryGoal readTrajectory(const rossini_control_msgs::FollowJointTrajectoryGoal& goal) const {
    TrajectoryGoal g;
    const auto refuse = [&](int32_t error, const std::string& reason) {
      g.error = error;
      g.reason = reason;
      return g;
    };
    const std::vector<std::string>& names = goal.trajectory.joint_names;
    if (names.size() != joint_names_.size())
      return refuse(TrajectoryResult::INVALID_JOINTS, "the trajectory names " + std::to_string(names.size()) +
                                                          " joints, robot " + params_.robot + " has " +
                                                          std::to_string(joint_names_.size()));
    std::vector<std::size_t> column(joint_names_.size(), names.size());  // our joint j is the goal's column[j]
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto it = std::find(joint_names_.begin(), joint_names_.end(), names[k]);
      if (it == joint_names_.end())
        return refuse(TrajectoryResult::INVALID_JOINTS,
                      "joint '" + names[k] + "' is not a joint of robot " + params_.robot);
      std::size_t& c = column[static_cast<std::size_t>(it - joint_names_.begin())];
      if (c != names.size()) return refuse(TrajectoryResult::INVALID_JOINTS, "joint '" + names[k] + "' is named twice");
      c = k;
    }
    const ros::Time stamp = goal.trajectory.header.stamp;
    if (goal.trajectory.points.empty()) return refuse(TrajectoryResult::INVALID_GOAL, "the trajectory has no points");
    if (!stamp.isZero() && stamp + goal.trajectory.points.back().time_from_start < ros::Time::now())
      return refuse(TrajectoryResult::OLD_HEADER_TIMESTAMP,
                    "the trajectory (header.stamp " + std::to_string(stamp.toSec()) + " s) ended in the past");
    for (std::size_t i = 0; i < goal.trajectory.points.size(); ++i) {
      const auto& p = goal.trajectory.points[i];
      if (p.positions.size() != names.size())
        return refuse(TrajectoryResult::INVALID_GOAL, "point " + std::to_string(i) + " has " +
                                                          std::to_string(p.positions.size()) + " positions for " +
                                                          std::to_string(names.size()) + " joints");
      Eigen::VectorXd q(static_cast<Eigen::Index>(joint_names_.size()));
      for (std::size_t j = 0; j < joint_names_.size(); ++j) q[static_cast<Eigen::Index>(j)] = p.positions[column[j]];
      g.points.push_back(q);
      g.times.push_back(p.time_from_start.toSec());
    }
    return g;
  }

  void publishTrajectoryFeedback() {
    const TaskInputs in = taskInputs(false);
    if (in.controller.q.size() == 0) return;
    rossini_control_msgs::FollowJointTrajectoryFeedback f;
    f.header.stamp = ros::Time::now();
    f.joint_names = joint_names_;
    const Eigen::VectorXd desired = supervisor_->trajectory().position(in.controller.s);
    const Eigen::VectorXd error = desired - in.controller.q;
    f.desired.positions.assign(desired.data(), desired.data() + desired.size());
    f.actual.positions.assign(in.controller.q.data(), in.controller.q.data() + in.controller.q.size());
    f.error.positions.assign(error.data(), error.data() + error.size());
    trajectory_server_->publishFeedback(f);
  }

  /// The first joint farther than its goal_tolerance (> 0) from the trajectory's last point, or "".
  std::string goalToleranceViolation(const rossini_control_msgs::FollowJointTrajectoryGoal& goal,
                                     const Eigen::VectorXd& last) const {
    const Eigen::VectorXd q = taskInputs(false).controller.q;
    for (const auto& tol : goal.goal_tolerance) {
      const auto it = std::find(joint_names_.begin(), joint_names_.end(), tol.name);
      if (it == joint_names_.end() || !(tol.position > 0.0) || q.size() != last.size()) continue;
      const auto j = static_cast<Eigen::Index>(it - joint_names_.begin());
      if (std::abs(q[j] - last[j]) > tol.position)
        return "joint " + tol.name + " ended " + std::to_string(std::abs(q[j] - last[j])) +
               " from the last point, its goal_tolerance is " + std::to_string(tol.position);
    }
    return {};
  }

  /// Result codes: a goal refused before the robot moves is INVALID_JOINTS, INVALID_GOAL (malformed, out of the
  /// limits, a colliding path, or another goal running) or OLD_HEADER_TIMESTAMP; one that ends while it is followed
  /// for another reason than success (no progress for give_up_timeout: a persistent stop, the human staying too
  /// close, bad input) is PATH_TOLERANCE_VIOLATED with the cause in error_string; GOAL_TOLERANCE_VIOLATED when the
  /// robot ends outside a goal_tolerance; a cancelled goal is preempted (SUCCESSFUL, the robot brakes to a stop).
  void followTrajectory(const rossini_control_msgs::FollowJointTrajectoryGoalConstPtr& goal) {
    TrajectoryResult r;
    std::unique_lock<std::mutex> busy;
    TrajectoryGoal g;
    g.reason = claim(busy);
    if (!g.reason.empty())
      g.error = TrajectoryResult::INVALID_GOAL;
    else
      g = readTrajectory(*goal);
    if (g.error != TrajectoryResult::SUCCESSFUL) {
      r.error_code = g.error;
      r.error_string = g.reason;
      NODELET_WARN("execution %s: FollowJointTrajectory refused: %s", params_.robot.c_str(), g.reason.c_str());
      trajectory_server_->setAborted(r, g.reason);
      return;
    }
    setRunning("a FollowJointTrajectory goal");
    const auto preempted = [this] { return trajectory_server_->isPreemptRequested(); };
    TaskStep step = task_->startPath(g.points, g.times, taskInputs(preempted()));
    const bool refused = step.outcome != TaskOutcome::Running && step.outcome != TaskOutcome::Success;
    if (step.outcome == TaskOutcome::Running)
      NODELET_INFO("execution %s: FollowJointTrajectory, %zu points over %.2f s", params_.robot.c_str(),
                   g.points.size(), g.times.back());
    step = runTask(step, [this](const TaskStep&) { publishTrajectoryFeedback(); }, preempted);
    setRunning("");
    r.error_string = step.reason;
    if (step.outcome == TaskOutcome::Success) r.error_string = goalToleranceViolation(*goal, g.points.back());
    if (step.outcome == TaskOutcome::Success && r.error_string.empty()) {
      NODELET_INFO("execution %s: FollowJointTrajectory done in %.2f s", params_.robot.c_str(), step.duration);
      trajectory_server_->setSucceeded(r);
      return;
    }
    if (step.outcome == TaskOutcome::Preempted) {
      trajectory_server_->setPreempted(r, step.reason);
      return;
    }
    r.error_code = step.outcome == TaskOutcome::Success ? TrajectoryResult::GOAL_TOLERANCE_VIOLATED
                   : refused                            ? TrajectoryResult::INVALID_GOAL
                                                        : TrajectoryResult::PATH_TOLERANCE_VIOLATED;
    NODELET_WARN("execution %s: FollowJointTrajectory %s: %s", params_.robot.c_str(), refused ? "refused" : "aborted",
                 r.error_string.c_str());
    trajectory_server_->setAborted(r, r.error_string);
  }

  std::atomic<bool> unloading_{false};      ///< set by the destructor: the action thread ends its task
  std::atomic<double> horizon_rate_{20.0};  ///< [Hz] dynamic_reconfigure's horizon_rate (params_.horizon_rate at start)
  Params params_;
  rossini_core::CellDescription cell_;
  rossini_core::RobotModel model_;
  std::vector<std::string> joint_names_;
  std::unique_ptr<ExecutionController> controller_;
  std::unique_ptr<MotionSupervisor> supervisor_;  ///< used by the action thread only (through task_)
  std::unique_ptr<TaskExecution> task_;           ///< the action thread's
  /// the latest goal, for a restarted scheduler (declared before server_: the action thread outlives it otherwise)
  std::unique_ptr<rossini_ros::TaskStatusService> task_status_;
  std::unique_ptr<Server> server_;
  std::unique_ptr<TrajectoryServer> trajectory_server_;
  std::mutex goal_mutex_;     ///< held by the action thread that runs a goal (either action)
  std::string running_goal_;  ///< what it runs, for the refusal of the other (under mutex_)
  bool goal_active_ = false;  ///< a goal runs (under mutex_)
  bool silent_ = true;        ///< command_when_idle false: idle and at rest, no commands (under mutex_)
  ros::Publisher command_pub_, scaling_pub_, speed_scaling_pub_, speed_override_pub_;
  ros::ServiceServer hold_srv_, unhold_srv_;
  ros::Subscriber joint_sub_, shells_sub_, separation_sub_;
  ros::WallTimer watchdog_, diagnostics_timer_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;

  mutable std::mutex mutex_;  ///< guards everything below and controller_
  std::optional<HumanShells> shells_;
  std::optional<SeparationInput> separation_;
  ControlOutput last_output_;
  double last_cycle_stamp_ = -std::numeric_limits<double>::infinity();  ///< [s] joint-state stamp of the last cycle
  double next_cycle_stamp_ = -std::numeric_limits<double>::infinity();  ///< [s] grid time of the next cycle
  bool have_output_ = false;
  bool last_protective_stop_ = false;
  Eigen::VectorXd last_q_;
  ros::WallTime last_joint_wall_;
  std::optional<ExecutionHealth> health_;
  bool beta_enabled_ = true;         ///< dynamic_reconfigure's beta_enabled (the supervisor's after the next tick)
  double beta_replan_period_ = 0.5;  ///< [s] dynamic_reconfigure's beta_replan_period
  bool beta_pending_ = false;        ///< not yet handed to the supervisor

  boost::recursive_mutex tuning_mutex_;          ///< dynamic_reconfigure's own
  std::unique_ptr<TuningServer> tuning_server_;  ///< last: its callback uses the members above
};

}  // namespace rossini_execution

PLUGINLIB_EXPORT_CLASS(rossini_execution::ExecutionNodelet, nodelet::Nodelet)
