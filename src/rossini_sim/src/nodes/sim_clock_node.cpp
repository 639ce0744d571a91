/// sim_clock: publishes rosgraph_msgs/Clock on /clock, advancing simulated time by ~step [s] every
/// step / real_time_factor seconds of wall time. Every other node of the simulation runs with
/// /use_sim_time = true; this one paces itself on wall time only. A SimFault SILENCE for target "clock" stalls it:
/// no /clock for `duration` seconds of wall time, then time goes on from where it stood (a stalled clock, issue 21).
/// With ~wait_for (topic names), time starts only once each of them has a publisher: a scenario scripted in sim
/// time then starts with its nodes up however slowly they load (a loaded machine); none within ~wait_timeout
/// seconds of wall time is a fatal error naming the topics still missing.
#include "rossini_sim/ros_params.h"

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rossini_msgs/SimFault.h>

#include <boost/make_shared.hpp>

#include <rossini_ros/topics.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rossini_sim {

class SimClockNode {
 public:
  struct Params {
    double real_time_factor = 1.0;      ///< [-] simulated seconds per wall second, > 0
    double step = 0.001;                ///< [s] simulated time between two /clock messages, > 0
    double start_time = 0.0;            ///< [s] simulated time before the first step, >= 0
    std::vector<std::string> wait_for;  ///< topics that must have a publisher before time starts
    double wait_timeout = 60.0;         ///< [s] of wall time for them, > 0
  };

  SimClockNode(ros::NodeHandle nh, const ros::NodeHandle& pnh) : params_(readParameters(pnh)) {
    pub_ = nh.advertise<rosgraph_msgs::Clock>(rossini_ros::topics::kClock, 10);
    fault_sub_ = nh.subscribe(rossini_ros::topics::kSimFaults, 10, &SimClockNode::onFault, this);
  }

  /// Blocks (wall time) until every ~wait_for topic has a publisher; throws naming those that have none after
  /// ~wait_timeout.
  void waitForPublishers(const ros::NodeHandle& nh) const {
    std::set<std::string> missing;
    for (const std::string& t : params_.wait_for) missing.insert(nh.resolveName(t));
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(params_.wait_timeout);
    const ros::WallTime start = ros::WallTime::now();
    while (!missing.empty() && ros::ok()) {
      ros::master::V_TopicInfo advertised;
      if (ros::master::getTopics(advertised))
        for (const ros::master::TopicInfo& t : advertised) missing.erase(t.name);
      if (missing.empty()) break;
      if (ros::WallTime::now() > deadline) {
        std::string names;
        for (const std::string& t : missing) names += (names.empty() ? "" : ", ") + t;
        throw std::runtime_error("no publisher of " + names + " within ~wait_timeout " +
                                 std::to_string(params_.wait_timeout) + " s of wall time: time does not start");
      }
      ros::WallDuration(0.05).sleep();
    }
    if (!params_.wait_for.empty())
      ROS_INFO("sim_clock: the %zu awaited topics have publishers after %.2f s of wall time", params_.wait_for.size(),
               (ros::WallTime::now() - start).toSec());
  }

  void run(const ros::NodeHandle& nh) {
    waitForPublishers(nh);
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
    p.wait_for = optionalParam(pnh, "wait_for", p.wait_for);
    p.wait_timeout = optionalParam(pnh, "wait_timeout", p.wait_timeout);
    if (!(p.wait_timeout > 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("wait_timeout") + " must be > 0 s");
    for (const std::string& t : p.wait_for)
      if (t.empty()) throw std::runtime_error("parameter " + pnh.resolveName("wait_for") + " has an empty topic name");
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
  // Outside the try: the last NodeHandle gone shuts roscpp down, and with it the console the FATAL line goes to.
  ros::NodeHandle nh, pnh("~");
  try {
    rossini_sim::SimClockNode node(nh, pnh);
    node.run(nh);
  } catch (const std::exception& e) {
    ROS_FATAL("sim_clock: %s", e.what());
    return 1;
  }
  return 0;
}
