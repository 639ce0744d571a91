/// rostest: a velocity command moves the simulated robot (/joint_states changes); when the commands
/// stop, the watchdog brings it to rest and it stays there. Runs on sim time (sim_clock).
#include <rossini_ros/topics.h>

#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>

#include <cmath>
#include <functional>
#include <mutex>

namespace {

class WatchdogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sub_ = nh_.subscribe(rossini_ros::topics::kJointStates, 100, &WatchdogTest::onJointState, this);
    pub_ = nh_.advertise<std_msgs::Float64MultiArray>(rossini_ros::topics::velocityCommand("arm"), 10);
  }

  void onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = msg;
    ++received_;
    if (commanding_) {
      std_msgs::Float64MultiArray cmd;
      cmd.data.assign(msg->position.size(), 0.0);
      cmd.data[0] = 0.3;  // [rad/s] shoulder_pan
      pub_.publish(cmd);
    }
  }

  /// Waits (wall clock, polling the callbacks) until `done` holds or the timeout passes.
  bool waitFor(const std::function<bool()>& done, double timeout) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && ros::WallTime::now() < deadline) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
      std::lock_guard<std::mutex> lock(mutex_);
      if (done()) return true;
    }
    return false;
  }

  ros::NodeHandle nh_;
  ros::Subscriber sub_;
  ros::Publisher pub_;
  std::mutex mutex_;
  sensor_msgs::JointState::ConstPtr latest_;
  long received_ = 0;
  bool commanding_ = false;
};

TEST_F(WatchdogTest, VelocityCommandMovesAndTheWatchdogStops) {
  ASSERT_TRUE(waitFor([&] { return latest_ != nullptr; }, 30.0)) << "no " << rossini_ros::topics::kJointStates;
  double q0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ASSERT_EQ(latest_->name.size(), 6u);
    q0 = latest_->position[0];
    commanding_ = true;
  }
  ASSERT_TRUE(waitFor([&] { return std::abs(latest_->position[0] - q0) > 0.05; }, 30.0)) << "the robot did not move";
  ros::Time stop_time;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_GT(latest_->velocity[0], 0.0);
    commanding_ = false;
    stop_time = latest_->header.stamp;
  }
  ASSERT_TRUE(waitFor([&] { return latest_->velocity[0] == 0.0; }, 30.0)) << "the watchdog did not stop the robot";
  double q_stop;
  long count;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // 10 watchdog cycles at 100 Hz plus braking from 0.3 rad/s at 6.28 rad/s^2 (0.05 s), plus the lag of
    // the commands still in flight on a loaded machine.
    EXPECT_LT((latest_->header.stamp - stop_time).toSec(), 1.0);
    q_stop = latest_->position[0];
    count = received_;
  }
  ASSERT_TRUE(waitFor([&] { return received_ > count + 50; }, 30.0));
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(latest_->position[0], q_stop) << "the robot moved after stopping";
  EXPECT_EQ(latest_->velocity[0], 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_robot_sim_watchdog");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
