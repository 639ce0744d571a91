/// rossini_mobile/PredictableNodelet: the safe and predictable dynamic planner of thesis section 6.1 on ROS.
/// A goal q_f (a JointState by joint name) is planned when the robot has no plan running: Alg. 9 - the RRT-Connect
/// path past the cell's static geometry (rossini_execution::JointSpacePlanner, the operator ignored), the time-optimal
/// trajectory and the tubes of cubes of edge <= lambda_h around the control points' paths (makePredictablePlan). Then
/// one control cycle per joint state of its robot: the Optimizer solves (6.10) with the ISO/TS 15066 rows of the
/// operator's capsules (the perception shells), and the low-level controller (6.12) tracks its virtual state:
/// qd_cmd = qd_ref + K_l (q_ref - q) (the attracting sign; see predictable_optimizer.h), clamped to the velocity
/// limits. lambda_h for the next plan comes from a parameter or a topic (the operator's confidence).
/// Fail-safe: no goal, a refused goal, stale or bad input, or (6.10) without a solution command zero velocity, and
/// PredictableState says why. Parameters: rossini_mobile/README.md.
#include <rossini_core/description.h>
#include <rossini_core/ssm.h>
#include <rossini_execution/collision_checker.h>
#include <rossini_execution/joint_space_planner.h>
#include <rossini_mobile/cube_tube.h>
#include <rossini_mobile/predictable_optimizer.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/PredictableState.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/joint_state.h>
#include <rossini_ros/params.h>
#include <rossini_ros/topics.h>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Float64MultiArray.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rossini_mobile {

using rossini_ros::optionalParam;
using rossini_ros::requiredParam;

class PredictableNodelet : public nodelet::Nodelet {
 public:
  struct Params {
    std::string cell_file;        ///< required: cells/<cell>.yaml
    std::string description_dir;  ///< rossini_description directory
    std::string robot;            ///< required: robot instance name
    /// links whose capsule centres are the control points (section 6.1.4 used 4)
    std::vector<std::string> control_points{"base_link", "upper_arm_link", "forearm_link", "wrist_3_link"};
    /// ids of the cell's static geometry to leave out (Table 6.1 without section 6.1.4's obstacles)
    std::vector<std::string> ignore_static_geometry;
    double lambda_h = 0.3;            ///< [m] the largest cube edge until the lambda topic says otherwise
    CubeTubeOptions tubes;            ///< max_edge is lambda_h (clearance 0: the cubes keep the capsule radius)
    double planner_time_limit = 1.0;  ///< [s] wall time for RRT-Connect
    double planner_clearance = 0.1;   ///< [m] padding of every link capsule for the planned path
    double blend = 0.02;              ///< [rad | m] corner blending of the planned path (within the clearance)
    int planner_seed = 0;             ///< > 0: seeds OMPL (reproducible plans)
    double low_level_gain = 5.0;      ///< [1/s] K_l of (6.12) (K_l period < 1)
    double input_timeout = 0.1;       ///< [s] capsules older than this (sim time): stop
    double goal_tolerance = 0.01;     ///< [rad | m] max joint error at the goal
    /// (0, 1]: share of the velocity box that q_des(t) uses (TOPP-RA); the rest is the headroom with which q^v and the
    /// robot make up a slowdown (the ISO rows, the base's 50 Hz) before q_des ends
    double trajectory_speed = 0.9;
    /// how q_des(tau)'s time argument advances (TimeLaw; "nominal": tau = t, section 6.1.3 as printed)
    TimeLaw time_law = TimeLaw::Nominal;
    PredictableOptions optimizer;  ///< period from the model's control rate unless ~period is set
  };

  void onInit() override {
    ros::NodeHandle& nh = getMTNodeHandle();
    ros::NodeHandle& pnh = getMTPrivateNodeHandle();
    try {
      params_ = readParameters(pnh);
      const rossini_core::CellDescription cell = rossini_core::withoutStaticGeometry(
          rossini_core::loadCell(params_.cell_file, params_.description_dir), params_.ignore_static_geometry);
      if (!params_.ignore_static_geometry.empty())
        NODELET_WARN(
            "predictable %s: plans ignore %zu of the cell's static geometry (parameter ignore_static_geometry)",
            params_.robot.c_str(), params_.ignore_static_geometry.size());
      const rossini_core::RobotInstance& instance = cell.robot(params_.robot);
      model_ = std::make_unique<rossini_core::RobotModel>(
          rossini_core::loadRobotModel(params_.description_dir, instance.model));
      if (!pnh.hasParam("period")) params_.optimizer.period = 1.0 / model_->control_rate;
      // A base that holds each command for its own period reacts no sooner than that (robots/<model>.yaml).
      params_.optimizer.ssm = rossini_core::ssmForBase(cell.requireSafety("the predictable planner"), *model_);
      params_.optimizer.cube_horizon = std::max(params_.optimizer.cube_horizon, params_.optimizer.period);
      params_.optimizer.validate();
      if (!(params_.low_level_gain >= 0.0 && params_.low_level_gain * params_.optimizer.period < 1.0))
        throw std::runtime_error("parameter " + pnh.resolveName("low_level_gain") +
                                 " must be >= 0 and below 1 / period (it would overshoot every cycle)");
      chain_ = std::make_unique<rossini_core::KinematicChain>(model_->chain());
      limits_ = rossini_core::boxLimits(*model_, *chain_);
      params_.optimizer.velocity_limits = limits_.velocity;
      for (const std::string& link : params_.control_points) capsules_.push_back(capsuleIndex(*chain_, link));
      world_from_root_ = instance.base_pose.isometry();
      root_from_world_ = world_from_root_.inverse();
      frame_ = cell.frame;
      joint_names_ = chain_->jointNames();
      checker_ = std::make_unique<rossini_execution::CollisionChecker>(*chain_, world_from_root_, cell.static_geometry,
                                                                       params_.planner_clearance);
      static_geometry_ = cell.static_geometry;
      obstacles_ = obstacleBoxes(cell);
      for (ObstacleBox& o : obstacles_) {  // into the chain's root frame (identity for the mobile cells)
        const Vec3 a = root_from_world_ * o.box.min, b = root_from_world_ * o.box.max;
        o.box.min = a.cwiseMin(b);
        o.box.max = a.cwiseMax(b);
      }
      if (params_.planner_seed > 0) rossini_execution::seedPlanner(static_cast<unsigned>(params_.planner_seed));
    } catch (const std::exception& e) {
      NODELET_FATAL("predictable: %s", e.what());
      throw;
    }
    lambda_h_ = params_.lambda_h;
    command_pub_ = nh.advertise<std_msgs::Float64MultiArray>(rossini_ros::topics::velocityCommand(params_.robot), 1);
    state_pub_ = nh.advertise<rossini_msgs::PredictableState>(rossini_ros::topics::kPredictableState, 50);
    goal_sub_ = nh.subscribe(rossini_ros::topics::kPredictableGoal, 1, &PredictableNodelet::onGoal, this);
    lambda_sub_ = nh.subscribe(rossini_ros::topics::kPredictableLambda, 1, &PredictableNodelet::onLambda, this);
    shells_sub_ = nh.subscribe(rossini_ros::topics::kHumanShells, 1, &PredictableNodelet::onShells, this,
                               ros::TransportHints().tcpNoDelay());
    joint_sub_ = nh.subscribe(rossini_ros::topics::kJointStates, 1, &PredictableNodelet::onJointState, this,
                              ros::TransportHints().tcpNoDelay());
    NODELET_INFO(
        "predictable %s: %zu joints, %zu control points, lambda_h %.2f m, period %.4f s, K_l %.1f 1/s, time law %s",
        params_.robot.c_str(), joint_names_.size(), capsules_.size(), lambda_h_, params_.optimizer.period,
        params_.low_level_gain, toString(params_.time_law));
  }

 private:
  static Params readParameters(const ros::NodeHandle& pnh) {
    Params p;
    p.cell_file = requiredParam<std::string>(pnh, "cell_file");
    p.robot = requiredParam<std::string>(pnh, "robot");
    p.description_dir = rossini_ros::packagePathParam(pnh, "description_dir", "rossini_description");
    p.control_points = optionalParam(pnh, "control_points", p.control_points);
    p.ignore_static_geometry = optionalParam(pnh, "ignore_static_geometry", p.ignore_static_geometry);
    p.lambda_h = optionalParam(pnh, "lambda_h", p.lambda_h);
    p.tubes.min_edge = optionalParam(pnh, "min_edge", p.tubes.min_edge);
    p.tubes.overlap = optionalParam(pnh, "overlap", p.tubes.overlap);
    p.planner_time_limit = optionalParam(pnh, "planner_time_limit", p.planner_time_limit);
    p.planner_clearance = optionalParam(pnh, "planner_clearance", p.planner_clearance);
    p.planner_seed = optionalParam(pnh, "planner_seed", p.planner_seed);
    p.blend = optionalParam(pnh, "blend", p.blend);
    p.low_level_gain = optionalParam(pnh, "low_level_gain", p.low_level_gain);
    p.input_timeout = optionalParam(pnh, "input_timeout", p.input_timeout);
    p.goal_tolerance = optionalParam(pnh, "goal_tolerance", p.goal_tolerance);
    p.trajectory_speed = optionalParam(pnh, "trajectory_speed", p.trajectory_speed);
    const std::string time_law = optionalParam<std::string>(pnh, "time_law", toString(p.time_law));
    try {
      p.time_law = timeLawFromString(time_law);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("parameter " + pnh.resolveName("time_law") + ": " + e.what());
    }
    rossini_ros::refuseRetiredParam(pnh, "ssm_preset", rossini_ros::safetyValuesInCell(p.cell_file));
    PredictableOptions& o = p.optimizer;
    o.period = optionalParam(pnh, "period", o.period);
    o.position_gain = optionalParam(pnh, "position_gain", o.position_gain);
    o.velocity_gain = optionalParam(pnh, "velocity_gain", o.velocity_gain);
    o.cube_margin = optionalParam(pnh, "cube_margin", o.cube_margin);
    o.cube_horizon = optionalParam(pnh, "cube_horizon", o.cube_horizon);
    o.max_qp_solves = optionalParam(pnh, "max_qp_solves", o.max_qp_solves);
    try {
      o.validate();
      CubeTubeOptions t = p.tubes;
      t.max_edge = p.lambda_h;
      t.validate();
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(pnh.getNamespace() + ": " + e.what());
    }
    if (p.control_points.empty())
      throw std::runtime_error("parameter " + pnh.resolveName("control_points") + " lists no link");
    if (!(p.planner_time_limit > 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("planner_time_limit") + " must be > 0 s");
    if (!(p.planner_clearance >= 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("planner_clearance") + " must be >= 0 m");
    if (!(p.blend > 0.0 && p.blend < p.planner_clearance))
      throw std::runtime_error("parameter " + pnh.resolveName("blend") + " must be > 0 and below planner_clearance");
    if (!(p.input_timeout > 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("input_timeout") + " must be > 0 s");
    if (!(p.goal_tolerance > 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("goal_tolerance") + " must be > 0");
    if (!(p.trajectory_speed > 0.0 && p.trajectory_speed <= 1.0))
      throw std::runtime_error("parameter " + pnh.resolveName("trajectory_speed") + " must be in (0, 1]");
    return p;
  }

  void onLambda(const std_msgs::Float64::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!std::isfinite(msg->data) || msg->data < params_.tubes.min_edge) {
      NODELET_ERROR(
          "predictable %s: refused lambda_h = %f on %s: it must be finite and >= min_edge %.3f m; it stays "
          "%.3f m",
          params_.robot.c_str(), msg->data, lambda_sub_.getTopic().c_str(), params_.tubes.min_edge, lambda_h_);
      return;
    }
    lambda_h_ = msg->data;
    NODELET_INFO("predictable %s: lambda_h %.3f m for the next plan", params_.robot.c_str(), lambda_h_);
  }

  void refuseGoal(const std::string& why) {
    goal_error_ = "goal refused: " + why;
    NODELET_ERROR("predictable %s: %s", params_.robot.c_str(), goal_error_.c_str());
  }

  /// Plans in this callback's thread; the control cycles go on meanwhile (the mutex is held only to read the state
  /// and to install the plan).
  void onGoal(const sensor_msgs::JointState::ConstPtr& msg) {
    Eigen::VectorXd start;
    double lambda_h = 0.0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (optimizer_ && !finished_) return refuseGoal("a plan is running (send the next goal when it has finished)");
      if (q_.size() == 0) return refuseGoal("no joint state of the robot yet");
      start = q_;
      lambda_h = lambda_h_;
    }
    const rossini_ros::JointReading goal = rossini_ros::readJoints(*msg, joint_names_);
    if (!goal.ok()) {
      std::lock_guard<std::mutex> lock(mutex_);
      return refuseGoal(goal.status == rossini_ros::JointReading::Status::OtherRobot
                            ? "it does not name the joints of " + params_.robot
                            : "goal " + goal.error);
    }
    if (!chain_->withinLimits(goal.q)) {
      std::lock_guard<std::mutex> lock(mutex_);
      return refuseGoal("outside the joint limits");
    }
    std::unique_ptr<PredictableOptimizer> optimizer;
    PredictablePlan plan;
    std::size_t waypoints = 0;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      rossini_execution::JointSpacePlanner planner(*checker_, {params_.planner_time_limit, 0.005, true});
      const rossini_execution::PlanResult path = planner.plan(start, goal.q);
      if (!path.success) {
        std::lock_guard<std::mutex> lock(mutex_);
        return refuseGoal("no path: " + path.reason);
      }
      waypoints = path.waypoints.size();
      CubeTubeOptions tubes = params_.tubes;
      tubes.max_edge = lambda_h;
      // With q_des at the box limits, a lag of q^v or of the robot (a slowdown at the operator, the base's 50 Hz
      // commands) could never be made up before q_des ends, and the time to q_f depended on it (test/predictable.test).
      plan = makePredictablePlan(*chain_, path.waypoints, limits_.acceleration, capsules_, obstacles_, tubes,
                                 params_.blend, 0.01, params_.trajectory_speed * limits_.velocity);
      // The blended corners leave the checked polyline: q_des itself is checked (unpadded) every 10 ms.
      const rossini_execution::CollisionChecker unpadded(*chain_, world_from_root_, static_geometry_, 0.0);
      for (double t = 0.0; t <= plan.trajectory->duration() + 0.005; t += 0.01) {
        std::string why;
        if (!unpadded.isValid(plan.trajectory->position(std::min(t, plan.trajectory->duration())), &why)) {
          std::lock_guard<std::mutex> lock(mutex_);
          return refuseGoal("the timed trajectory is not free at t = " + std::to_string(t) + " s: " + why);
        }
      }
      optimizer = std::make_unique<PredictableOptimizer>(*chain_, plan.points, limits_.acceleration, params_.optimizer);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      return refuseGoal(e.what());
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::size_t cubes = 0;
    for (const auto& p : plan.points) cubes += p.tube.cubes.size();
    std::lock_guard<std::mutex> lock(mutex_);
    if (q_.size() && (q_ - start).cwiseAbs().maxCoeff() > params_.goal_tolerance)
      return refuseGoal("the robot moved while the goal was planned");
    optimizer->reset(q_);  // from where the robot is now (within goal_tolerance of the planned start)
    optimizer_ = std::move(optimizer);
    plan_ = std::move(plan);
    plan_lambda_ = lambda_h;
    clock_ = TrajectoryClock(params_.time_law);  // tau = 0 at the next control cycle
    last_cycle_ = ros::Time();
    goal_ = goal.q;
    finished_ = false;
    goal_error_.clear();
    NODELET_INFO("predictable %s: planned in %.0f ms: %zu waypoints, %.2f s nominal, %zu cubes (lambda_h %.2f m)",
                 params_.robot.c_str(), ms, waypoints, plan_.trajectory->duration(), cubes, lambda_h);
  }

  void onShells(const rossini_msgs::CapsuleArray::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    shells_ = msg;
  }

  /// The operator in the robot's root frame, or an error naming what is wrong.
  std::string humanAt(const ros::Time& now, PredictableInput& in) const {
    if (!shells_) return "no human capsules on " + shells_sub_.getTopic() + " yet";
    const double age = (now - shells_->header.stamp).toSec();
    if (age > params_.input_timeout)
      return "human capsules are stale (" + std::to_string(age) + " s old, more than " +
             std::to_string(params_.input_timeout) + " s)";
    if (shells_->header.frame_id != frame_)
      return "human capsules are in frame '" + shells_->header.frame_id + "', not the cell frame '" + frame_ + "'";
    if (!shells_->valid) return "human capsules are invalid: " + shells_->reason;
    const rossini_ros::CapsuleSet set = rossini_ros::capsulesOf(*shells_, rossini_msgs::Capsule::OWNER_HUMAN);
    for (std::size_t k = 0; k < set.capsules.size(); ++k) {
      rossini_core::Capsule c = set.capsules[k];
      c.a = root_from_world_ * c.a;
      c.b = root_from_world_ * c.b;
      in.human.push_back(c);
      in.human_velocities.push_back(root_from_world_.linear() * set.velocities[k]);
    }
    return "";
  }

  void onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
    const rossini_ros::JointReading joints = rossini_ros::readJoints(*msg, joint_names_);
    if (joints.status == rossini_ros::JointReading::Status::OtherRobot) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = msg->header.stamp;
    rossini_msgs::PredictableState::Ptr state(new rossini_msgs::PredictableState);
    state->header.stamp = now;
    state->header.frame_id = frame_;
    state->lambda_h = optimizer_ && !finished_ ? plan_lambda_ : lambda_h_;
    Eigen::VectorXd command = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joint_names_.size()));
    std::string error;
    PredictableInput in;
    Eigen::VectorXd applied;
    if (!joints.ok()) {
      error = joints.error;
    } else {
      q_ = joints.q;
      if (!optimizer_) error = goal_error_.empty() ? "no goal yet" : goal_error_;
    }
    if (optimizer_) {
      if (!last_cycle_.isZero()) clock_.advance((now - last_cycle_).toSec());
      last_cycle_ = now;
    }
    if (error.empty()) {
      state->trajectory_time = clock_.time();
      state->duration = plan_.trajectory->duration();
      in = nominalInput(*plan_.trajectory, clock_.time());
      error = humanAt(now, in);
    }
    if (error.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      const PredictableOutput out = optimizer_->step(in);
      state->solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fill(out, *state);
      if (out.stopped) {
        error = out.reason;
      } else {
        // (6.12): track the virtual state. The correction is scaled down where it would take a link faster toward
        // the operator than its ISO row allows (the rows hold for u; u + s c keeps them for s in [0, 1]).
        const Eigen::VectorXd correction = params_.low_level_gain * (out.q_v - q_);
        double scale = 1.0;
        for (std::size_t k = 0; k < out.iso.size(); ++k) {
          const double jc = out.iso[k].jacobian.dot(correction);
          if (jc > 1e-12) scale = std::min(scale, std::max(0.0, out.iso[k].v_max - out.toward_human[k]) / jc);
        }
        const Eigen::VectorXd& limit = limits_.velocity;
        command = (out.u + scale * correction).cwiseMax(-limit).cwiseMin(limit);
        state->reference.assign(out.u.data(), out.u.data() + out.u.size());
        applied = out.u;
        // Under the progress law tau only nears the end as fast as the decelerating q^v lets it (sigma < 1 while u
        // lags qd_des), so q_des within a tenth of the tolerance of q_f counts as ended too.
        const bool q_des_ended = state->trajectory_time >= state->duration ||
                                 (params_.time_law == TimeLaw::Progress &&
                                  (in.q_des - goal_).cwiseAbs().maxCoeff() <= 0.1 * params_.goal_tolerance);
        finished_ = q_des_ended && (q_ - goal_).cwiseAbs().maxCoeff() <= params_.goal_tolerance;
      }
    }
    // The virtual state's input of this cycle; none (a stop, or no step) holds a Progress clock.
    if (optimizer_) clock_.record(in.qd_des, applied);
    state->finished = optimizer_ && finished_;
    state->ok = error.empty();
    state->error = error;
    if (!error.empty() && optimizer_)
      NODELET_WARN_THROTTLE(1.0, "predictable %s: %s: stopped", params_.robot.c_str(), error.c_str());
    state->command.assign(command.data(), command.data() + command.size());
    std_msgs::Float64MultiArray::Ptr cmd(new std_msgs::Float64MultiArray);
    cmd->data = state->command;
    command_pub_.publish(cmd);
    state_pub_.publish(state);
  }

  void fill(const PredictableOutput& out, rossini_msgs::PredictableState& state) const {
    for (std::size_t i = 0; i < capsules_.size(); ++i) {
      state.control_points.push_back(chain_->linkCapsules()[capsules_[i]].link);
      if (i < out.points.size()) {
        state.points.push_back(rossini_ros::toPoint(world_from_root_ * out.points[i]));
        double nearest = std::numeric_limits<double>::infinity();
        for (const Vec3& p : plan_.points[i].tube.path) nearest = std::min(nearest, (p - out.points[i]).norm());
        state.path_deviation.push_back(nearest);
      }
      if (i < out.cube.size()) state.cubes.push_back(static_cast<std::uint32_t>(out.cube[i]));
    }
    for (std::size_t k = 0; k < out.iso.size(); ++k) {
      state.iso_links.push_back(out.iso[k].name);
      state.v_max.push_back(out.iso[k].v_max);
      state.toward_human.push_back(k < out.toward_human.size() ? out.toward_human[k] : 0.0);
    }
    state.acceleration_relaxed = out.acceleration_relaxed;
    state.qp_solves = out.qp_solves;
    state.complete = out.complete;
  }

  Params params_;
  std::unique_ptr<rossini_core::RobotModel> model_;
  std::unique_ptr<rossini_core::KinematicChain> chain_;
  rossini_core::BoxLimits limits_;  ///< the velocity and acceleration box (an omni base's x, y: norm bounds / sqrt 2)
  std::unique_ptr<rossini_execution::CollisionChecker> checker_;
  std::vector<rossini_core::GeometrySpec> static_geometry_;
  std::vector<ObstacleBox> obstacles_;
  std::vector<std::size_t> capsules_;
  Eigen::Isometry3d root_from_world_ = Eigen::Isometry3d::Identity(), world_from_root_ = Eigen::Isometry3d::Identity();
  std::string frame_;
  std::vector<std::string> joint_names_;
  std::mutex mutex_;
  rossini_msgs::CapsuleArray::ConstPtr shells_;
  std::unique_ptr<PredictableOptimizer> optimizer_;
  PredictablePlan plan_;
  double lambda_h_ = 0.3, plan_lambda_ = 0.3;
  TrajectoryClock clock_;
  ros::Time last_cycle_;  ///< of the plan's last control cycle (zero: none yet)
  Eigen::VectorXd q_, goal_;
  bool finished_ = false;
  std::string goal_error_;
  ros::Publisher command_pub_, state_pub_;
  ros::Subscriber goal_sub_, lambda_sub_, shells_sub_, joint_sub_;
};

}  // namespace rossini_mobile

PLUGINLIB_EXPORT_CLASS(rossini_mobile::PredictableNodelet, nodelet::Nodelet)
