/// @file lockstep_cell.h
/// Test harness for the execution nodelet's rostests: this node stands in for the robot
/// (rossini_sim::RobotSimulator), the perception layer, RS4 and the clock, in lock step with the nodelet.
/// Every cycle publishes /clock, the separation, the human shells and the joint state, then waits for the
/// nodelet's ScalingState stamped with that cycle and, if it says a command was published, for the command. A
/// cycle without a command keeps the last one (as a ros_control group controller does). Its names resolve in a
/// namespace (one cell per execution nodelet: two cells in two namespaces share the clock of the one that drives it,
/// each cycle being send() on every cell, then finish() on every cell).
#pragma once

#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/ExecuteTaskAction.h>
#include <rossini_msgs/ScalingState.h>
#include <rossini_msgs/Separation.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/topics.h>
#include <rossini_sim/robot_simulator.h>

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>

#include <ros/package.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rossini_execution_test {

using rossini_core::Capsule;
using rossini_core::Vec3;
using Client = actionlib::SimpleActionClient<rossini_msgs::ExecuteTaskAction>;

/// What one cycle publishes besides the robot's joint state.
struct CycleInputs {
  std::vector<Capsule> shells;   ///< human shells in world (padded)
  std::vector<Vec3> velocities;  ///< one per shell [m/s]
  bool shells_valid = true;
  bool publish_shells = true;                     ///< false: the perception layer is silent this cycle
  bool stop = false;                              ///< RS4 stop
  bool publish_separation = true;                 ///< false: RS4 is silent this cycle
  std::optional<Eigen::VectorXd> joint_override;  ///< published instead of the simulated joint positions
};

class LockstepCell {
 public:
  static constexpr double kPeriod = 0.002;  ///< [s] 500 Hz (ur10e control rate; the nodelet's T_r)

  /// Loads the cell and robot; starts the clock at `t0` and the action client. `command_topic`: where the nodelet
  /// publishes its commands (empty: its default, rossini_ros::topics::velocityCommand(robot)); `ns`: the namespace
  /// the nodelet's names resolve in; `drives_clock`: this cell publishes /clock (false: another cell of this process
  /// does, constructed first with the same t0).
  LockstepCell(const std::string& cell_file, const std::string& robot, double t0, const std::string& command_topic = {},
               const std::string& ns = {}, bool drives_clock = true)
      : robot_name_(robot), t_(t0), drives_clock_(drives_clock), nh_(ns) {
    const std::string description = ros::package::getPath("rossini_description");
    cell = rossini_core::loadCell(cell_file, description);
    model = rossini_core::loadRobotModel(description, cell.robot(robot).model);
    chain.emplace(model.chain());
    base = cell.robot(robot).base_pose.isometry();
    if (drives_clock_) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>(rossini_ros::topics::kClock, 10);
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>(rossini_ros::topics::kJointStates, 10);
    shells_pub_ = nh_.advertise<rossini_msgs::CapsuleArray>(rossini_ros::topics::kHumanShells, 10);
    separation_pub_ = nh_.advertise<rossini_msgs::Separation>(rossini_ros::topics::kSeparation, 10);
    scaling_sub_ = nh_.subscribe<rossini_msgs::ScalingState>(
        rossini_ros::topics::kScalingState, 100,
        [this](const rossini_msgs::ScalingState::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          scaling_ = m;
          cv_.notify_all();
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    command_sub_ = nh_.subscribe<std_msgs::Float64MultiArray>(
        command_topic.empty() ? rossini_ros::topics::velocityCommand(robot) : command_topic, 100,
        [this](const std_msgs::Float64MultiArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          command_ = m->data;
          ++commands_;
          cv_.notify_all();
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    spinner_.start();
    // The action client waits for a valid (sim) time: this node is the clock.
    for (int i = 0; i < 1000 && ros::Time::now().isZero(); ++i) {
      rosgraph_msgs::Clock c;
      c.clock = ros::Time(t_);
      if (drives_clock_) clock_pub_.publish(c);
      ros::WallDuration(0.01).sleep();
    }
    if (ros::Time::now().isZero())
      throw std::runtime_error("this node does not receive its own " + rossini_ros::topics::kClock);
    client = std::make_unique<Client>(nh_, rossini_ros::topics::kExecuteTaskAction, false);
    reset(cell.robot(robot).home);
  }

  /// Puts the simulated robot at rest at q.
  void reset(const Eigen::VectorXd& q) {
    sim.emplace(rossini_sim::RobotSimulatorConfig::fromModel(model, *chain, 1.0 / kPeriod, 25), q);
  }

  /// Cycles until the nodelet answers and the action server is connected (wall timeout).
  bool waitForNodelet(double wall_timeout = 60.0) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_timeout);
    while (ros::WallTime::now() < deadline)
      if (cycle({}) && client->isServerConnected()) return true;
    return false;
  }

  /// One lock-step cycle at the current time; integrates the command into the simulated robot and
  /// advances the time. Returns false when the nodelet did not answer within 2 s (wall).
  bool cycle(const CycleInputs& in) {
    send(in);
    return finish();
  }

  /// The first half of a cycle: publishes the clock (if this cell drives it) and the cycle's inputs.
  void send(const CycleInputs& in) {
    const ros::Time stamp(t_);
    if (drives_clock_) {
      rosgraph_msgs::Clock c;
      c.clock = stamp;
      clock_pub_.publish(c);
    }
    if (in.publish_separation) {
      rossini_msgs::Separation sep;
      sep.header.stamp = stamp;
      sep.header.frame_id = "world";
      sep.valid = true;
      sep.stop = in.stop;
      sep.reason = in.stop ? "scripted stop" : "";
      sep.delta_s = in.stop ? 0.0 : 1.0;
      separation_pub_.publish(sep);
    }
    if (in.publish_shells) {
      rossini_msgs::CapsuleArray arr;
      arr.header.stamp = stamp;
      arr.header.frame_id = "world";
      arr.valid = in.shells_valid;
      arr.reason = in.shells_valid ? "" : "scripted invalid shells";
      for (std::size_t i = 0; i < in.shells.size(); ++i)
        arr.capsules.push_back(rossini_ros::toMsg(in.shells[i], in.velocities[i], "limb" + std::to_string(i),
                                                  rossini_msgs::Capsule::OWNER_HUMAN));
      shells_pub_.publish(arr);
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      commands_before_ = commands_;
    }
    sensor_msgs::JointState js;
    js.header.stamp = stamp;
    js.name = chain->jointNames();
    const Eigen::VectorXd q = in.joint_override ? *in.joint_override : sim->position();
    js.position.assign(q.data(), q.data() + q.size());
    js.velocity.assign(sim->velocity().data(), sim->velocity().data() + sim->dof());
    q_sent = q;
    joint_pub_.publish(js);
  }

  /// The second half: waits for the nodelet's answer to send()'s cycle, integrates its command and advances the
  /// time. False when the nodelet did not answer within 2 s (wall).
  bool finish() {
    const ros::Time stamp(t_);
    std::unique_lock<std::mutex> lock(mutex_);
    const bool ok = cv_.wait_for(lock, std::chrono::seconds(2), [&] {
      return scaling_ && scaling_->header.stamp == stamp && (!scaling_->commanded || commands_ > commands_before_);
    });
    if (!ok) return false;
    commanded = scaling_->commanded;
    if (commanded) command = command_;
    scaling = scaling_;
    lock.unlock();
    sim->commandVelocity(command);
    sim->step();
    t_ += kPeriod;
    return true;
  }

  double time() const { return t_; }

  rossini_core::CellDescription cell;
  rossini_core::RobotModel model;
  std::optional<rossini_core::KinematicChain> chain;
  Eigen::Isometry3d base;
  std::optional<rossini_sim::RobotSimulator> sim;
  std::unique_ptr<Client> client;
  // the last cycle's exchange
  Eigen::VectorXd q_sent;                        ///< joint positions published
  std::vector<double> command;                   ///< the nodelet's latest command
  bool commanded = false;                        ///< the nodelet published a command in the last cycle
  rossini_msgs::ScalingState::ConstPtr scaling;  ///< the nodelet's ScalingState

 private:
  std::string robot_name_;
  double t_;
  bool drives_clock_;
  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{1};
  ros::Publisher clock_pub_, joint_pub_, shells_pub_, separation_pub_;
  ros::Subscriber scaling_sub_, command_sub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  rossini_msgs::ScalingState::ConstPtr scaling_;
  std::vector<double> command_;
  int commands_ = 0;
  int commands_before_ = 0;  ///< commands_ when send() published the joint state
};

}  // namespace rossini_execution_test
