/// rostest (wall time, no simulator): RobotTaskClient against an ExecuteTask action server that goes away and
/// comes back, as an execution layer unloaded by its manager and loaded again does. A goal the lost server had
/// not started (still pending) is sent again to the new server and reported once, by it; a goal the lost server
/// had started is reported failed once (when a server is back), and the new server gets nothing.
#include "rossini_cognitive/ros_interface.h"

#include <actionlib/server/action_server.h>
#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rossini_msgs/ExecuteTaskAction.h>
#include <rossini_ros/topics.h>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace {

using rossini_cognitive::RobotTaskClient;
using Server = actionlib::ActionServer<rossini_msgs::ExecuteTaskAction>;

/// An action server that accepts its goals (or leaves them pending) and, when `succeed`, ends them at once.
class TestServer {
 public:
  TestServer(ros::NodeHandle& nh, bool accept, bool succeed)
      : server_(nh, rossini_ros::topics::kExecuteTaskAction, false) {
    server_.registerGoalCallback([this, accept, succeed](Server::GoalHandle g) {
      goals.push_back(*g.getGoal());
      if (accept) g.setAccepted();
      if (accept && succeed) {
        rossini_msgs::ExecuteTaskResult r;
        r.error = rossini_msgs::ExecuteTaskResult::SUCCESS;
        g.setSucceeded(r);
      }
      handles_.push_back(g);
    });
    server_.start();
  }
  std::vector<rossini_msgs::ExecuteTaskGoal> goals;

 private:
  Server server_;
  std::vector<Server::GoalHandle> handles_;  ///< pending or active goals stay so while the server lives
};

class RobotTaskClientTest : public ::testing::Test {
 protected:
  /// Runs the callbacks and `client.ready()` (as the scheduler's tick does) until `done` holds; wall time.
  bool waitFor(const std::function<bool()>& done, double timeout = 20.0) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && ros::WallTime::now() < deadline) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
      ready_ = client_.ready();
      if (done()) return true;
    }
    return false;
  }

  void send() {
    ASSERT_TRUE(client_.send(
        "T1", {}, [this](const std::string&, const RobotTaskClient::Result& r) { results_.push_back(r); }, "run/1"));
  }

  ros::NodeHandle nh_;
  RobotTaskClient client_{nh_, "test"};
  bool ready_ = false;
  std::vector<RobotTaskClient::Result> results_;
};

TEST_F(RobotTaskClientTest, PendingGoalOfALostServerIsSentAgainToTheNextServer) {
  auto lost = std::make_unique<TestServer>(nh_, false, false);
  ASSERT_TRUE(waitFor([&] { return ready_; })) << "the first server never connected";
  send();
  ASSERT_TRUE(waitFor([&] { return !lost->goals.empty(); })) << "the first server got no goal";
  lost.reset();
  ASSERT_TRUE(waitFor([&] { return !ready_; })) << "the client never saw the server go away";
  EXPECT_TRUE(results_.empty()) << "a goal never started was reported: " << results_.front().reason;
  TestServer next(nh_, true, true);
  ASSERT_TRUE(waitFor([&] { return !results_.empty(); })) << "the goal was not sent again";
  ASSERT_EQ(next.goals.size(), 1u);
  EXPECT_EQ(next.goals[0].task_id, "T1");
  EXPECT_EQ(next.goals[0].request_id, "run/1");
  waitFor([] { return false; }, 0.5);  // nothing more may come
  ASSERT_EQ(results_.size(), 1u);
  EXPECT_TRUE(results_[0].success) << results_[0].reason;
  EXPECT_FALSE(client_.active());
}

TEST_F(RobotTaskClientTest, StartedGoalOfALostServerFailsOnce) {
  auto lost = std::make_unique<TestServer>(nh_, true, false);
  ASSERT_TRUE(waitFor([&] { return ready_; })) << "the first server never connected";
  send();
  ASSERT_TRUE(waitFor([&] { return client_.started(); })) << "the client never saw the goal accepted";
  lost.reset();
  ASSERT_TRUE(waitFor([&] { return !ready_; })) << "the client never saw the server go away";
  TestServer next(nh_, true, true);  // the loss is reported when a server is back (the scheduler's tick runs then)
  ASSERT_TRUE(waitFor([&] { return !results_.empty(); })) << "the lost goal was never reported";
  waitFor([] { return false; }, 0.5);
  ASSERT_EQ(results_.size(), 1u);
  EXPECT_FALSE(results_[0].success);
  EXPECT_EQ(results_[0].reason, "the execution layer disconnected");
  EXPECT_TRUE(next.goals.empty()) << "a started goal was sent again";
  EXPECT_FALSE(client_.active());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_robot_task_client");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
