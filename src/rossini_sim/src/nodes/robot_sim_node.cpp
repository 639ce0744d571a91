/// robot_sim: ROS wrapper of rossini_sim::RobotSimulator for one robot instance of a cell.
/// Subscribes the joint velocity / position commands and (mobile bases) the Twist command of
/// rossini_ros/topics.h, steps the simulator on ROS (sim) time, publishes sensor_msgs/JointState on
/// topics::kJointStates and TF `<robot>/<link>` (world -> <robot>/<root_link> static from the cell). On request
/// (rossini_msgs/SimFault for this robot) its joint states fall silent or carry NaN positions for a while; the
/// robot itself keeps moving under its commands and its own command watchdog.
#include "rossini_sim/injected_faults.h"
#include "rossini_sim/robot_simulator.h"
#include "rossini_sim/ros_params.h"

#include <rossini_core/description.h>
#include <rossini_msgs/SimFault.h>
#include <rossini_ros/topics.h>

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <rossini_ros/node_main.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rossini_sim {

class RobotSimNode {
 public:
  struct Params {
    std::string cell_file;         ///< required: cells/<cell>.yaml
    std::string description_dir;   ///< rossini_description directory
    std::string robot;             ///< required: robot instance name in the cell
    double rate = 0.0;             ///< [Hz] integration rate; <= 0: the model's control.rate
    int watchdog_cycles = 25;      ///< steps without a fresh command before the robot stops
    double tf_rate = 50.0;         ///< [Hz] TF publication rate
    double position_period = 0.0;  ///< [s] RobotSimulatorConfig::position_period
  };

  RobotSimNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
    params_ = readParameters(pnh);
    const rossini_core::CellDescription cell = rossini_core::loadCell(params_.cell_file, params_.description_dir);
    const rossini_core::RobotInstance& instance = cell.robot(params_.robot);
    model_ = rossini_core::loadRobotModel(params_.description_dir, instance.model);
    chain_.emplace(model_.chain());
    const double rate = params_.rate > 0.0 ? params_.rate : model_.control_rate;
    RobotSimulatorConfig config = RobotSimulatorConfig::fromModel(model_, *chain_, rate, params_.watchdog_cycles);
    config.position_period = params_.position_period;
    sim_.emplace(std::move(config), instance.home);
    prefix_ = instance.name + "/";

    geometry_msgs::TransformStamped base = tf2::eigenToTransform(instance.base_pose.isometry());
    base.header.frame_id = cell.frame;
    base.header.stamp = ros::Time::now();
    base.child_frame_id = prefix_ + model_.root_link;
    static_tf_.sendTransform(base);

    joint_states_pub_ = nh_.advertise<sensor_msgs::JointState>(rossini_ros::topics::kJointStates, 10);
    velocity_sub_ = nh_.subscribe(rossini_ros::topics::velocityCommand(params_.robot), 1, &RobotSimNode::onVelocity,
                                  this, ros::TransportHints().tcpNoDelay());
    position_sub_ = nh_.subscribe(rossini_ros::topics::positionCommand(params_.robot), 1, &RobotSimNode::onPosition,
                                  this, ros::TransportHints().tcpNoDelay());
    if (sim_->isMobile())
      base_sub_ = nh_.subscribe(rossini_ros::topics::baseVelocityCommand(params_.robot), 1, &RobotSimNode::onTwist,
                                this, ros::TransportHints().tcpNoDelay());
    fault_sub_ = nh_.subscribe(rossini_ros::topics::kSimFaults, 10, &RobotSimNode::onFault, this);
    timer_ = nh_.createTimer(ros::Duration(1.0 / rate), &RobotSimNode::onTimer, this);
    ROS_INFO(
        "robot_sim %s: %s (%zu joints) at %.1f Hz, watchdog %d cycles, position set-points reached in %.3f s (0: "
        "at once), cell %s",
        params_.robot.c_str(), model_.model.c_str(), sim_->dof(), rate, params_.watchdog_cycles,
        params_.position_period, cell.name.c_str());
  }

 private:
  static Params readParameters(const ros::NodeHandle& pnh) {
    Params p;
    p.cell_file = requiredParam<std::string>(pnh, "cell_file");
    p.robot = requiredParam<std::string>(pnh, "robot");
    p.description_dir = descriptionDirParam(pnh);
    p.rate = optionalParam(pnh, "rate", p.rate);
    p.watchdog_cycles = optionalParam(pnh, "watchdog_cycles", p.watchdog_cycles);
    p.tf_rate = optionalParam(pnh, "tf_rate", p.tf_rate);
    p.position_period = optionalParam(pnh, "position_period", p.position_period);
    if (!(p.position_period >= 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("position_period") + " must be >= 0 s");
    if (p.watchdog_cycles < 1)
      throw std::runtime_error("parameter " + pnh.resolveName("watchdog_cycles") + " must be >= 1");
    if (!(p.tf_rate > 0.0)) throw std::runtime_error("parameter " + pnh.resolveName("tf_rate") + " must be > 0");
    return p;
  }

  void report(const CommandResult& result, const std::string& topic) {
    if (!result.accepted)
      ROS_ERROR_THROTTLE(1.0, "robot_sim %s: refused the command on %s: %s; the robot decelerates and holds",
                         params_.robot.c_str(), topic.c_str(), result.error.c_str());
  }

  void onVelocity(const std_msgs::Float64MultiArray::ConstPtr& msg) {
    report(sim_->commandVelocity(msg->data), rossini_ros::topics::velocityCommand(params_.robot));
  }
  void onPosition(const std_msgs::Float64MultiArray::ConstPtr& msg) {
    report(sim_->commandPosition(msg->data), rossini_ros::topics::positionCommand(params_.robot));
  }
  void onTwist(const geometry_msgs::Twist::ConstPtr& msg) {
    report(sim_->commandBaseVelocity(msg->linear.x, msg->linear.y, msg->angular.z),
           rossini_ros::topics::baseVelocityCommand(params_.robot));
  }

  void onFault(const rossini_msgs::SimFault::ConstPtr& f) {
    if (f->target != params_.robot) return;
    if (f->kind != rossini_msgs::SimFault::SILENCE && f->kind != rossini_msgs::SimFault::NAN_VALUES) {
      ROS_WARN("robot_sim %s: fault kind %d is not one its joint states play (SILENCE, NAN_VALUES)",
               params_.robot.c_str(), f->kind);
      return;
    }
    faults_.inject(f->kind, f->header.stamp.isZero() ? ros::Time::now().toSec() : f->header.stamp.toSec(), f->duration);
    ROS_WARN("robot_sim %s: injected fault: joint states %s for %.2f s", params_.robot.c_str(),
             f->kind == rossini_msgs::SimFault::SILENCE ? "silent" : "with NaN positions", f->duration);
  }

  void onTimer(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    if (last_step_.isZero()) last_step_ = now;
    // Step as many periods as the (sim) time advanced, so that a coarse /clock does not slow the robot.
    const double period = sim_->config().period;
    const auto due = static_cast<long>(std::floor((now - last_step_).toSec() / period + 1e-6));
    const long steps = std::min(due, static_cast<long>(std::ceil(1.0 / period)));
    for (long i = 0; i < steps; ++i) sim_->step();
    last_step_ = due > steps ? now : last_step_ + ros::Duration(steps * period);
    if (steps == 0 && published_) return;
    publishJointState(now);
    if (!published_ || (now - last_tf_).toSec() >= 1.0 / params_.tf_rate - 1e-9) {
      publishTf(now);
      last_tf_ = now;
    }
    published_ = true;
  }

  void publishJointState(const ros::Time& stamp) {
    if (faults_.active(rossini_msgs::SimFault::SILENCE, stamp.toSec())) return;
    auto msg = boost::make_shared<sensor_msgs::JointState>();
    msg->header.stamp = stamp;
    msg->name = chain_->jointNames();
    const Eigen::VectorXd& q = sim_->position();
    const Eigen::VectorXd& qd = sim_->velocity();
    msg->position.assign(q.data(), q.data() + q.size());
    msg->velocity.assign(qd.data(), qd.data() + qd.size());
    if (faults_.active(rossini_msgs::SimFault::NAN_VALUES, stamp.toSec()))
      std::fill(msg->position.begin(), msg->position.end(), std::nan(""));
    joint_states_pub_.publish(msg);
  }

  void publishTf(const ros::Time& stamp) {
    const std::vector<Eigen::Isometry3d> poses = chain_->linkPoses(sim_->position());
    const std::vector<std::string>& links = chain_->linkNames();
    std::vector<geometry_msgs::TransformStamped> transforms;
    transforms.reserve(links.size());
    for (std::size_t i = 0; i < links.size(); ++i) {
      const Eigen::Isometry3d parent_from_child = i == 0 ? poses[0] : poses[i - 1].inverse() * poses[i];
      geometry_msgs::TransformStamped t = tf2::eigenToTransform(parent_from_child);
      t.header.stamp = stamp;
      t.header.frame_id = prefix_ + (i == 0 ? model_.root_link : links[i - 1]);
      t.child_frame_id = prefix_ + links[i];
      transforms.push_back(t);
    }
    tf_.sendTransform(transforms);
  }

  ros::NodeHandle nh_;
  Params params_;
  rossini_core::RobotModel model_;
  std::optional<rossini_core::KinematicChain> chain_;
  std::optional<RobotSimulator> sim_;
  std::string prefix_;
  ros::Publisher joint_states_pub_;
  ros::Subscriber velocity_sub_, position_sub_, base_sub_;
  ros::Timer timer_;
  ros::Subscriber fault_sub_;
  InjectedFaults faults_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Time last_step_, last_tf_;
  bool published_ = false;
};

}  // namespace rossini_sim

int main(int argc, char** argv) { return rossini_ros::spinNode<rossini_sim::RobotSimNode>(argc, argv, "robot_sim"); }
