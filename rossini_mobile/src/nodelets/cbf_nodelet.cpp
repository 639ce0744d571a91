/// rossini_mobile/CbfNodelet: the CBF-QP controller of thesis section 6.2 (rossini_mobile::CbfController) on ROS.
/// One control cycle per joint state of its robot: it reads the operator's capsules (the perception shells), the
/// joint of his skeleton the follow sphere is centred on, and R(t) (a topic, followed at a bounded rate), steps the
/// controller and publishes the chain-joint velocity command and a CbfState. A CbfMode (topic) moves the sphere's
/// centre to the end effector (the operator guides it: the centre then moves with his joint) and sets the weights
/// W. Stale or bad input, a failed QP, or the controller switched off (service): the robot brakes at its
/// acceleration limits (the core's braking command) and CbfState says why. Parameters: rossini_mobile/README.md.
#include <rossini_core/description.h>
#include <rossini_mobile/cbf_controller.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/CbfMode.h>
#include <rossini_msgs/CbfState.h>
#include <rossini_msgs/HumanSkeleton.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/joint_state.h>
#include <rossini_ros/params.h>
#include <rossini_ros/topics.h>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/SetBool.h>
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

class CbfNodelet : public nodelet::Nodelet {
 public:
  struct Params {
    std::string cell_file;                 ///< required: cells/<cell>.yaml
    std::string description_dir;           ///< rossini_description directory
    std::string robot;                     ///< required: robot instance name (a diff_drive model)
    std::string follow_joint = "r_wrist";  ///< skeleton joint x_H of (6.22)
    double radius = 0.8;                   ///< [m] R(t) at the start, until the radius topic says otherwise
    double radius_rate_limit = 0.2;        ///< [m/s] R(t) moves toward the wanted value at most this fast
    double input_timeout = 0.1;            ///< [s] capsules or skeleton older than this (sim time): brake
    bool start_enabled = true;
    CbfOptions cbf;  ///< period from the model's control rate unless ~period is set
  };

  void onInit() override {
    ros::NodeHandle& nh = getMTNodeHandle();
    ros::NodeHandle& pnh = getMTPrivateNodeHandle();
    try {
      params_ = readParameters(pnh);
      const rossini_core::CellDescription cell = rossini_core::loadCell(params_.cell_file, params_.description_dir);
      const rossini_core::RobotInstance& instance = cell.robot(params_.robot);
      const rossini_core::RobotModel model = rossini_core::loadRobotModel(params_.description_dir, instance.model);
      if (!pnh.hasParam("period")) params_.cbf.period = 1.0 / model.control_rate;
      controller_ = std::make_unique<CbfController>(model, params_.cbf);
      world_from_root_ = instance.base_pose.isometry();
      root_from_world_ = world_from_root_.inverse();
      frame_ = cell.frame;
      joint_names_ = controller_->chain().jointNames();
    } catch (const std::exception& e) {
      NODELET_FATAL("cbf: %s", e.what());
      throw;
    }
    radius_ = radius_wanted_ = params_.radius;
    enabled_ = params_.start_enabled;
    command_pub_ = nh.advertise<std_msgs::Float64MultiArray>(rossini_ros::topics::velocityCommand(params_.robot), 1);
    state_pub_ = nh.advertise<rossini_msgs::CbfState>(rossini_ros::topics::kCbfState, 50);
    enable_srv_ = nh.advertiseService(rossini_ros::topics::kCbfEnable, &CbfNodelet::onEnable, this);
    radius_sub_ = nh.subscribe(rossini_ros::topics::kCbfRadius, 10, &CbfNodelet::onRadius, this);
    mode_sub_ = nh.subscribe(rossini_ros::topics::kCbfMode, 10, &CbfNodelet::onMode, this);
    shells_sub_ = nh.subscribe(rossini_ros::topics::kHumanShells, 1, &CbfNodelet::onShells, this,
                               ros::TransportHints().tcpNoDelay());
    skeleton_sub_ = nh.subscribe(rossini_ros::topics::kHumanSkeleton, 1, &CbfNodelet::onSkeleton, this,
                                 ros::TransportHints().tcpNoDelay());
    joint_sub_ = nh.subscribe(rossini_ros::topics::kJointStates, 1, &CbfNodelet::onJointState, this,
                              ros::TransportHints().tcpNoDelay());
    NODELET_INFO("cbf %s: %zu inputs, %zu safety rows, T = %.4f s, follows %s within R = %.2f m, %s",
                 params_.robot.c_str(), controller_->inputs(), controller_->chain().linkCapsules().size(),
                 params_.cbf.period, params_.follow_joint.c_str(), params_.radius, enabled_ ? "enabled" : "disabled");
  }

 private:
  static Params readParameters(const ros::NodeHandle& pnh) {
    Params p;
    p.cell_file = requiredParam<std::string>(pnh, "cell_file");
    p.robot = requiredParam<std::string>(pnh, "robot");
    p.description_dir = rossini_ros::packagePathParam(pnh, "description_dir", "rossini_description");
    p.follow_joint = optionalParam(pnh, "follow_joint", p.follow_joint);
    p.radius = optionalParam(pnh, "radius", p.radius);
    p.radius_rate_limit = optionalParam(pnh, "radius_rate_limit", p.radius_rate_limit);
    p.input_timeout = optionalParam(pnh, "input_timeout", p.input_timeout);
    p.start_enabled = optionalParam(pnh, "start_enabled", p.start_enabled);
    CbfOptions& o = p.cbf;
    o.period = optionalParam(pnh, "period", o.period);
    o.xi_follow = optionalParam(pnh, "xi_follow", o.xi_follow);
    o.xi_safety = optionalParam(pnh, "xi_safety", o.xi_safety);
    o.xi_orientation = optionalParam(pnh, "xi_orientation", o.xi_orientation);
    o.xi_manipulability = optionalParam(pnh, "xi_manipulability", o.xi_manipulability);
    o.safety_distance = optionalParam(pnh, "safety_distance", o.safety_distance);
    o.sfl_offset = optionalParam(pnh, "sfl_offset", o.sfl_offset);
    o.min_manipulability = optionalParam(pnh, "min_manipulability", o.min_manipulability);
    o.beta_follow = optionalParam(pnh, "beta_follow", o.beta_follow);
    o.beta_orientation = optionalParam(pnh, "beta_orientation", o.beta_orientation);
    o.beta_manipulability = optionalParam(pnh, "beta_manipulability", o.beta_manipulability);
    o.base_weight = optionalParam(pnh, "base_weight", o.base_weight);
    o.arm_weight = optionalParam(pnh, "arm_weight", o.arm_weight);
    const std::vector<double> tcp = optionalParam(pnh, "tcp", std::vector<double>{0.0, 0.0, 0.0});
    if (tcp.size() != 3) throw std::runtime_error("parameter " + pnh.resolveName("tcp") + " needs 3 numbers [m]");
    o.tcp = Vec3(tcp[0], tcp[1], tcp[2]);
    try {
      o.validate();
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(pnh.getNamespace() + ": " + e.what());
    }
    if (!(p.radius > 0.0)) throw std::runtime_error("parameter " + pnh.resolveName("radius") + " must be > 0 m");
    if (!(p.radius_rate_limit > 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("radius_rate_limit") + " must be > 0 m/s");
    if (!(p.input_timeout > 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("input_timeout") + " must be > 0 s");
    return p;
  }

  bool onEnable(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (req.data && !enabled_) {
      controller_->reset();  // warm starts from before the pause are no start
      // Guiding resumes from where the end effector is now, not from where the operator's hand moved meanwhile.
      if (centre_ == rossini_msgs::CbfMode::CENTRE_END_EFFECTOR) anchor_pending_ = true;
    }
    enabled_ = req.data;
    res.success = true;
    res.message = enabled_ ? "CBF controller enabled" : "CBF controller disabled: the robot brakes and holds";
    return true;
  }

  void onRadius(const std_msgs::Float64::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!(msg->data > 0.0) || !std::isfinite(msg->data)) {
      NODELET_ERROR("cbf %s: refused R = %f on %s: it must be > 0 m and finite; R stays %.3f m", params_.robot.c_str(),
                    msg->data, radius_sub_.getTopic().c_str(), radius_wanted_);
      return;
    }
    radius_wanted_ = msg->data;
  }

  void onMode(const rossini_msgs::CbfMode::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto refuse = [&](const std::string& why) {
      NODELET_ERROR("cbf %s: refused mode '%s' on %s: %s; the mode stays '%s'", params_.robot.c_str(),
                    msg->name.c_str(), mode_sub_.getTopic().c_str(), why.c_str(), mode_.c_str());
    };
    if (msg->centre != rossini_msgs::CbfMode::CENTRE_FOLLOW_JOINT &&
        msg->centre != rossini_msgs::CbfMode::CENTRE_END_EFFECTOR)
      return refuse("unknown centre " + std::to_string(msg->centre));
    CbfOptions options = controller_->options();
    options.base_weight = msg->base_weight;
    options.arm_weight = msg->arm_weight;
    try {
      controller_->setOptions(options);
    } catch (const std::invalid_argument& e) {
      return refuse(e.what());
    }
    mode_ = msg->name;
    centre_ = msg->centre;
    tasks_.orientation = msg->orientation;
    anchor_pending_ = centre_ == rossini_msgs::CbfMode::CENTRE_END_EFFECTOR;
    NODELET_INFO("cbf %s: mode '%s': centre %s, w_b %g, w_m %g, orientation CBF %s", params_.robot.c_str(),
                 mode_.c_str(),
                 centre_ == rossini_msgs::CbfMode::CENTRE_END_EFFECTOR ? "on the end effector" : "on the follow joint",
                 options.base_weight, options.arm_weight, tasks_.orientation ? "on" : "off");
  }

  void onShells(const rossini_msgs::CapsuleArray::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    shells_ = msg;
  }

  void onSkeleton(const rossini_msgs::HumanSkeleton::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    skeleton_ = msg;
  }

  /// The operator in the robot's root frame, or an error naming what is wrong with him.
  std::string humanAt(const ros::Time& now, CbfHuman& h) const {
    if (!shells_) return "no human capsules on " + shells_sub_.getTopic() + " yet";
    if (!skeleton_) return "no skeleton on " + skeleton_sub_.getTopic() + " yet";
    const double shells_age = (now - shells_->header.stamp).toSec(),
                 skeleton_age = (now - skeleton_->header.stamp).toSec();
    if (shells_age > params_.input_timeout)
      return "human capsules are stale (" + std::to_string(shells_age) + " s old, more than " +
             std::to_string(params_.input_timeout) + " s)";
    if (skeleton_age > params_.input_timeout)
      return "skeleton is stale (" + std::to_string(skeleton_age) + " s old, more than " +
             std::to_string(params_.input_timeout) + " s)";
    if (shells_->header.frame_id != frame_ || skeleton_->header.frame_id != frame_)
      return "human capsules (frame '" + shells_->header.frame_id + "') and skeleton (frame '" +
             skeleton_->header.frame_id + "') must be in the cell frame '" + frame_ + "'";
    if (!shells_->valid) return "human capsules are invalid: " + shells_->reason;
    const rossini_ros::CapsuleSet set = rossini_ros::capsulesOf(*shells_, rossini_msgs::Capsule::OWNER_HUMAN);
    const Eigen::Matrix3d R = root_from_world_.linear();
    for (std::size_t k = 0; k < set.capsules.size(); ++k) {
      rossini_core::Capsule c = set.capsules[k];
      c.a = root_from_world_ * c.a;
      c.b = root_from_world_ * c.b;
      h.capsules.push_back(c);
      // The shells give one worst-case velocity per capsule: both ends move with it.
      h.velocity_a.push_back(R * set.velocities[k]);
      h.velocity_b.push_back(R * set.velocities[k]);
    }
    const auto it = std::find(skeleton_->names.begin(), skeleton_->names.end(), params_.follow_joint);
    if (it == skeleton_->names.end()) return "the skeleton has no joint '" + params_.follow_joint + "'";
    const auto j = static_cast<std::size_t>(it - skeleton_->names.begin());
    if (j >= skeleton_->positions.size()) return "the skeleton has fewer positions than names";
    const auto& p = skeleton_->positions[j];
    h.follow_center = root_from_world_ * Vec3(p.x, p.y, p.z);
    if (j < skeleton_->velocities.size()) {
      const auto& v = skeleton_->velocities[j];
      h.follow_velocity = R * Vec3(v.x, v.y, v.z);
    }
    return "";
  }

  void onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
    const rossini_ros::JointReading joints = rossini_ros::readJoints(*msg, joint_names_);
    if (joints.status == rossini_ros::JointReading::Status::OtherRobot) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = msg->header.stamp;
    const double dt = last_stamp_.isZero() ? params_.cbf.period : std::clamp((now - last_stamp_).toSec(), 0.0, 0.1);
    last_stamp_ = now;
    // R(t) follows the wanted radius at a bounded rate, so that dR/dt in (6.23) and (6.29) is known.
    const double step =
        std::clamp(radius_wanted_ - radius_, -params_.radius_rate_limit * dt, params_.radius_rate_limit * dt);
    radius_ += step;
    const double radius_rate = dt > 0.0 ? step / dt : 0.0;

    CbfInputs in;
    in.u_des = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(controller_->inputs()));
    in.u_act = last_u_.size() ? last_u_ : in.u_des;
    std::string error;
    if (!joints.ok()) {
      error = joints.error;
    } else {
      in.q = joints.q;
      if (joints.q_dot.size()) {
        // Chain-joint velocities -> [v, omega, arm]: the base's forward speed along its heading (6.26).
        const double c = std::cos(in.q(2)), s = std::sin(in.q(2));
        in.u_act.resize(in.u_des.size());
        in.u_act << c * joints.q_dot(0) + s * joints.q_dot(1), joints.q_dot(2), joints.q_dot.tail(in.u_des.size() - 2);
      }
      in.human.radius = radius_;
      in.human.radius_rate = radius_rate;
      in.tasks = tasks_;
      error = humanAt(now, in.human);
    }

    rossini_msgs::CbfState::Ptr state(new rossini_msgs::CbfState);
    state->follow_distance = std::numeric_limits<double>::quiet_NaN();
    if (error.empty()) {
      const Vec3 joint = in.human.follow_center, ee = controller_->endEffector(in.q);
      if (centre_ == rossini_msgs::CbfMode::CENTRE_END_EFFECTOR) {
        if (anchor_pending_) {
          anchor_offset_ = ee - joint;
          anchor_pending_ = false;
        }
        in.human.follow_center = joint + anchor_offset_;  // moves with the joint (its velocity stays the joint's)
      }
      state->end_effector = rossini_ros::toPoint(world_from_root_ * ee);
      state->follow_center = rossini_ros::toPoint(world_from_root_ * in.human.follow_center);
      state->follow_joint = rossini_ros::toPoint(world_from_root_ * joint);
      state->follow_distance = (ee - in.human.follow_center).norm();
    }

    state->header.stamp = now;
    state->header.frame_id = frame_;
    state->enabled = enabled_;
    state->mode = mode_;
    state->centre = centre_;
    state->radius = radius_;
    state->radius_rate = radius_rate;
    CbfOutput out;
    if (!enabled_ || !error.empty()) {
      // Braking: the core's fail-safe input; without a heading (a bad joint state) a zero command, which the
      // robot's own deceleration limits then follow.
      out.u = controller_->brakingInput(in.u_act);
      out.q_dot = joints.ok() ? controller_->jointVelocities(out.u, joints.q(2))
                              : Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joint_names_.size()));
      out.min_safety_h = std::numeric_limits<double>::infinity();
      out.error = enabled_ ? error : "disabled";
      if (!error.empty()) NODELET_WARN_THROTTLE(1.0, "cbf %s: %s: braking", params_.robot.c_str(), error.c_str());
    } else {
      const auto t0 = std::chrono::steady_clock::now();
      out = controller_->step(in);
      state->solve_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!out.ok) NODELET_WARN_THROTTLE(1.0, "cbf %s: %s: braking", params_.robot.c_str(), out.error.c_str());
    }
    last_u_ = out.u;
    state->ok = out.ok;
    state->error = out.error;
    state->h_follow = out.follow.h;
    state->h_orientation = out.orientation.h;
    state->h_manipulability = out.manipulability.h;
    state->min_safety_h = out.min_safety_h;
    state->follow_slack = out.follow.slack;
    state->orientation_slack = out.orientation.slack;
    state->manipulability_slack = out.manipulability.slack;
    for (const CbfRow& row : out.safety) state->max_safety_slack = std::max(state->max_safety_slack, row.slack);
    state->safety_stage = out.safety_stage;
    state->iterations = out.iterations;
    state->command.assign(out.u.data(), out.u.data() + out.u.size());

    std_msgs::Float64MultiArray::Ptr command(new std_msgs::Float64MultiArray);
    command->data.assign(out.q_dot.data(), out.q_dot.data() + out.q_dot.size());
    command_pub_.publish(command);
    state_pub_.publish(state);
  }

  Params params_;
  std::unique_ptr<CbfController> controller_;
  Eigen::Isometry3d root_from_world_ = Eigen::Isometry3d::Identity(), world_from_root_ = Eigen::Isometry3d::Identity();
  std::string frame_;
  std::vector<std::string> joint_names_;
  std::mutex mutex_;
  rossini_msgs::CapsuleArray::ConstPtr shells_;
  rossini_msgs::HumanSkeleton::ConstPtr skeleton_;
  double radius_ = 0.8, radius_wanted_ = 0.8;
  bool enabled_ = true;
  std::string mode_;  ///< the CbfMode in force ("" : the parameters' weights, centred on the follow joint)
  std::uint8_t centre_ = rossini_msgs::CbfMode::CENTRE_FOLLOW_JOINT;
  CbfTasks tasks_;                     ///< the mode's (orientation); follow and manipulability always on
  bool anchor_pending_ = false;        ///< the next cycle with valid input takes the end effector as the centre
  Vec3 anchor_offset_ = Vec3::Zero();  ///< [m] centre - follow joint, in the root frame
  ros::Time last_stamp_;
  Eigen::VectorXd last_u_;
  ros::Publisher command_pub_, state_pub_;
  ros::Subscriber radius_sub_, mode_sub_, shells_sub_, skeleton_sub_, joint_sub_;
  ros::ServiceServer enable_srv_;
};

}  // namespace rossini_mobile

PLUGINLIB_EXPORT_CLASS(rossini_mobile::CbfNodelet, nodelet::Nodelet)
