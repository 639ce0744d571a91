/// sim_clock: publishes rosgraph_msgs/Clock on /clock, advancing simulated time by ~step [s] every
/// step / real_time_factor seconds of wall time. Every other node of the simulation runs with
/// /use_sim_time = true; this one paces itself on wall time only. A SimFault SILENCE for target "clock" stalls it:
/// no /clock for `duration` seconds of wall time, then time goes on from where it stood (a stalled clock, issue 21).
#include "rossini_sim/ros_params.h"

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rossini_msgs/SimFault.h>

#include <boost/make_shared.hpp>

#include <rossini_ros/topics.h>

#include <atomic>
#include <stdexcept>
#include <string>

namespace rossini_sim {

class SimClockNode {
 public:
  struct Params {
    double real_time_factor = 1.0;  ///< [-] simulated seconds per wall second, > 0
    double step = 0.001;            ///< [s] simulated time between two /clock messages, > 0
    double start_time = 0.0;        ///< [s] simulated time before the first step, >= 0
  };

  SimClockNode(ros::NodeHandle nh, const ros::NodeHandle& pnh) : params_(readParameters(pnh)) {
    pub_ = nh.advertise<rosgraph_msgs::Clock>(rossini_ros::topics::kClock, 10);
    fault_sub_ = nh.subscribe(rossini_ros::topics::kSimFaults, 10, &SimClockNode::onFault, this);
  }

  void run() {
    ROS_INFO("sim_clock: step %.4f s, real-time factor %.3f", params_.step, params_.real_time_factor);
    const double wall_period = params_.step / params_.real_time_factor;
    ros::WallTime anchor = ros::WallTime::now();
    long ticks = 0;
    double sim_anchor = params_.start_time;
    ros::AsyncSpinner spinner(1);  // the fault subscription; this loop publishes
    spinner.start();
    while (ros::ok()) {
      const double stall = stall_.exchange(0.0);
      if (stall > 0.0) {
        ROS_WARN("sim_clock: stalled at %.3f s for %.2f s of wall time", sim_anchor + ticks * params_.step, stall);
        ros::WallDuration(stall).sleep();
        sim_anchor += ticks * params_.step;
        ticks = 0;
        anchor = ros::WallTime::now();
        ROS_WARN("sim_clock: running again");
      }
      ++ticks;
      auto msg = boost::make_shared<rosgraph_msgs::Clock>();
      msg->clock = ros::Time(sim_anchor + ticks * params_.step);
      pub_.publish(msg);
      const ros::WallTime due = anchor + ros::WallDuration(ticks * wall_period);
      const ros::WallDuration wait = due - ros::WallTime::now();
      if (wait.toSec() > 0.0) {
        wait.sleep();
      } else if (-wait.toSec() > 0.5) {
        // More than half a second behind (machine overloaded): restart the schedule instead of bursting.
        sim_anchor += ticks * params_.step;
        ticks = 0;
        anchor = ros::WallTime::now();
      }
    }
  }

 private:
  static Params readParameters(const ros::NodeHandle& pnh) {
    Params p;
    p.real_time_factor = optionalParam(pnh, "real_time_factor", p.real_time_factor);
    p.step = optionalParam(pnh, "step", p.step);
    p.start_time = optionalParam(pnh, "start_time", p.start_time);
    if (!(p.real_time_factor > 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("real_time_factor") + " must be > 0");
    if (!(p.step > 0.0)) throw std::runtime_error("parameter " + pnh.resolveName("step") + " must be > 0 s");
    if (!(p.start_time >= 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("start_time") + " must be >= 0 s");
    return p;
  }

  void onFault(const rossini_msgs::SimFault::ConstPtr& f) {
    if (f->target != kFaultTarget) return;
    if (f->kind != rossini_msgs::SimFault::SILENCE || !(f->duration > 0.0 && f->duration < 60.0)) {
      ROS_WARN("sim_clock: plays only SILENCE (a stall) of 0 to 60 s, got kind %d for %g s", f->kind, f->duration);
      return;
    }
    stall_ = f->duration;
  }

  static constexpr const char* kFaultTarget = "clock";  ///< SimFault.target of the clock
  Params params_;
  ros::Publisher pub_;
  ros::Subscriber fault_sub_;
  std::atomic<double> stall_{0.0};  ///< [s] of wall time to stall before the next step; 0: none
};

}  // namespace rossini_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_clock");
  try {
    rossini_sim::SimClockNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_clock: %s", e.what());
    return 1;
  }
  return 0;
}
