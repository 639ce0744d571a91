/// rostest (sim_clock_gate.test): sim_clock's ~wait_for holds time until each awaited topic has a publisher, and
/// one that never comes ends the node with a fatal error naming it. Runs on wall time.
#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/Empty.h>

#include <functional>
#include <string>
#include <vector>

namespace {

/// Spins the global queue until `done` holds or `timeout` seconds of wall time pass.
bool waitFor(const std::function<bool()>& done, double timeout) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    if (done()) return true;
  }
  return done();
}

TEST(SimClockGate, TimeStartsOnlyOnceEveryAwaitedTopicHasAPublisher) {
  ros::NodeHandle nh;
  std::vector<rosgraph_msgs::Clock> ticks;
  ros::Subscriber sub = nh.subscribe<rosgraph_msgs::Clock>(
      "/gated_clock", 100, [&](const rosgraph_msgs::Clock::ConstPtr& m) { ticks.push_back(*m); });
  ASSERT_TRUE(waitFor([&] { return sub.getNumPublishers() > 0; }, 20.0)) << "sim_clock_gated never advertised";
  ros::Publisher a = nh.advertise<std_msgs::Empty>("/gate_a", 1);
  EXPECT_FALSE(waitFor([&] { return !ticks.empty(); }, 1.5)) << "time started with /gate_b not advertised";
  ros::Publisher b = nh.advertise<std_msgs::Empty>("/gate_b", 1);  // the relative name of the launch, resolved
  ASSERT_TRUE(waitFor([&] { return ticks.size() >= 10; }, 10.0)) << "time did not start with both advertised";
  EXPECT_LT(ticks.front().clock.toSec(), 0.1) << "time went on while it waited";
}

/// What sim_clock_timeout said and did, from the test's start on (it gives up 6 s after its own).
struct TimeoutWatch {
  bool ticked = false;
  std::string fatal;
  ros::Subscriber clock, log;
};
TimeoutWatch* timeout_watch = nullptr;

TEST(SimClockGate, AnAwaitedTopicThatNeverComesIsAFatalErrorNamingIt) {
  TimeoutWatch& w = *timeout_watch;
  ASSERT_TRUE(waitFor([&] { return !w.fatal.empty(); }, 20.0)) << "no fatal error from sim_clock_timeout";
  EXPECT_NE(w.fatal.find("/never_advertised"), std::string::npos) << w.fatal;
  EXPECT_FALSE(w.ticked) << "time started without its awaited topic";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_clock_gate");
  ros::NodeHandle nh;
  TimeoutWatch watch;
  watch.clock = nh.subscribe<rosgraph_msgs::Clock>("/timeout_clock", 10,
                                                   [&](const rosgraph_msgs::Clock::ConstPtr&) { watch.ticked = true; });
  watch.log = nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& m) {
    if (m->name == "/sim_clock_timeout" && m->level == rosgraph_msgs::Log::FATAL) watch.fatal = m->msg;
  });
  timeout_watch = &watch;
  return RUN_ALL_TESTS();
}
