/// rostest (two_namespaces.test): two execution layers for two robots in the namespaces cell_a and cell_b, with
/// rossini's default names, which are relative. Each is driven in lock step by its own LockstepCell (one clock); the
/// test asserts that names resolve in the namespace, that a goal moves only its own robot and commands nothing in
/// the other namespace, and that two goals sent at once both run, each slowed only by the operator of its own cell.
#include "lockstep_cell.h"

#include <rossini_control_msgs/FollowJointTrajectoryAction.h>

#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/package.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <set>

namespace {

using rossini_execution_test::CycleInputs;
using rossini_execution_test::LockstepCell;
using FjtClient = actionlib::SimpleActionClient<rossini_control_msgs::FollowJointTrajectoryAction>;
using State = actionlib::SimpleClientGoalState;

class TwoNamespaces : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string cell = ros::package::getPath("rossini_execution") + "/test/cells/bench_bad_goal.yaml";
    a_ = std::make_unique<LockstepCell>(cell, "arm", 1.0, "", "cell_a", true);
    b_ = std::make_unique<LockstepCell>(cell, "arm", 1.0, "", "cell_b", false);
    ros::NodeHandle nh_a("cell_a"), nh_b("cell_b");
    fjt_a_ = std::make_unique<FjtClient>(nh_a, rossini_ros::topics::kFollowJointTrajectoryAction, false);
    fjt_b_ = std::make_unique<FjtClient>(nh_b, rossini_ros::topics::kFollowJointTrajectoryAction, false);
    // Until both nodelets answer a cycle (they may still be loading: a silent cycle is retried) and serve both actions.
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
    bool ready = false;
    while (!ready && ros::WallTime::now() < deadline)
      ready = cycleBoth({}, {}) && a_->client->isServerConnected() && b_->client->isServerConnected() &&
              fjt_a_->isServerConnected() && fjt_b_->isServerConnected();
    ASSERT_TRUE(ready) << "the two execution nodelets do not both answer";
  }
  static void TearDownTestSuite() {
    fjt_a_.reset();
    fjt_b_.reset();
    b_.reset();
    a_.reset();
  }

  /// One lock-step cycle of both cells (cell_a drives the clock).
  static bool cycleBoth(const CycleInputs& in_a, const CycleInputs& in_b) {
    a_->send(in_a);
    b_->send(in_b);
    const bool answered_a = a_->finish();
    const bool answered_b = b_->finish();
    return answered_a && answered_b;
  }
  static bool cycleUntil(const std::function<bool()>& done, double sim_timeout, const CycleInputs& in_a = {},
                         const CycleInputs& in_b = {}) {
    const double end = a_->time() + sim_timeout;
    while (a_->time() < end) {
      if (!cycleBoth(in_a, in_b)) return false;
      if (done()) return true;
    }
    return false;
  }
  static void restAtHome() {
    a_->reset(a_->cell.robot("arm").home);
    b_->reset(b_->cell.robot("arm").home);
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(cycleBoth({}, {}));
  }
  static double speed(const LockstepCell& c) { return c.sim->velocity().cwiseAbs().maxCoeff(); }
  /// The base joint from home to home + 0.794 rad through home + 0.397 rad, in `seconds` (as
  /// follow_joint_trajectory's).
  static rossini_control_msgs::FollowJointTrajectoryGoal sweep(const LockstepCell& c, double seconds) {
    rossini_control_msgs::FollowJointTrajectoryGoal g;
    g.trajectory.joint_names = c.chain->jointNames();
    for (int k = 1; k <= 2; ++k) {
      Eigen::VectorXd q = c.cell.robot("arm").home;
      q[0] += k * 0.397;
      trajectory_msgs::JointTrajectoryPoint p;
      p.positions.assign(q.data(), q.data() + q.size());
      p.time_from_start = ros::Duration(seconds * k / 2.0);
      g.trajectory.points.push_back(p);
    }
    return g;
  }
  static double errorToSweepEnd(const LockstepCell& c) {
    Eigen::VectorXd q = c.cell.robot("arm").home;
    q[0] += 2 * 0.397;
    return (c.sim->position() - q).cwiseAbs().maxCoeff();
  }

  static std::unique_ptr<LockstepCell> a_, b_;
  static std::unique_ptr<FjtClient> fjt_a_, fjt_b_;
};
std::unique_ptr<LockstepCell> TwoNamespaces::a_;
std::unique_ptr<LockstepCell> TwoNamespaces::b_;
std::unique_ptr<FjtClient> TwoNamespaces::fjt_a_;
std::unique_ptr<FjtClient> TwoNamespaces::fjt_b_;

// Every name of the execution layer resolves in its namespace; nothing is advertised at the root names.
TEST_F(TwoNamespaces, NamesResolveInTheNamespace) {
  ros::master::V_TopicInfo topics;
  ASSERT_TRUE(ros::master::getTopics(topics));
  std::set<std::string> names;
  for (const auto& t : topics) names.insert(t.name);
  for (const std::string& relative :
       {rossini_ros::topics::kScalingState, rossini_ros::topics::kSpeedScaling, rossini_ros::topics::kSpeedOverride,
        rossini_ros::topics::velocityCommand("arm"), rossini_ros::topics::kFollowJointTrajectoryAction + "/status",
        rossini_ros::topics::kExecuteTaskAction + "/status"}) {
    EXPECT_EQ(names.count("/cell_a/" + relative), 1u) << relative;
    EXPECT_EQ(names.count("/cell_b/" + relative), 1u) << relative;
    EXPECT_EQ(names.count("/" + relative), 0u) << relative << " is advertised at the root";
  }
  for (const char* service : {"hold", "unhold", "task_status"}) {
    EXPECT_TRUE(ros::service::exists(std::string("/cell_a/execution/") + service, false)) << service;
    EXPECT_TRUE(ros::service::exists(std::string("/cell_b/execution/") + service, false)) << service;
  }
}

// A goal in cell_a moves cell_a's robot; cell_b's nodelet, idle, publishes no command and its robot stays at rest.
TEST_F(TwoNamespaces, AGoalMovesOnlyItsOwnRobot) {
  restAtHome();
  fjt_a_->sendGoal(sweep(*a_, 1.0));
  int b_commands = 0;
  double b_fastest = 0.0;
  ASSERT_TRUE(cycleUntil(
      [&] {
        b_commands += b_->commanded ? 1 : 0;
        b_fastest = std::max(b_fastest, speed(*b_));
        return fjt_a_->getState().isDone();
      },
      20.0));
  EXPECT_EQ(fjt_a_->getState(), State::SUCCEEDED) << fjt_a_->getState().getText();
  EXPECT_LT(errorToSweepEnd(*a_), 3e-3);
  EXPECT_EQ(b_commands, 0) << "cell_b's execution layer commanded its robot while idle";
  EXPECT_EQ(b_fastest, 0.0);
  EXPECT_LT((b_->sim->position() - b_->cell.robot("arm").home).cwiseAbs().maxCoeff(), 1e-12);
}

// Two goals at once, one per namespace: both are accepted (with shared names the second would be refused as "one
// goal at a time") and both succeed. The operator stands in cell_b only: cell_b's robot is slowed by its ISO rows
// or protective stop, cell_a's runs in the trajectory's 1 s.
TEST_F(TwoNamespaces, TwoGoalsAtOnceEachUnderItsOwnOperator) {
  restAtHome();
  CycleInputs near;
  near.shells = {{rossini_core::Vec3(0.5, -0.5, 1.0), rossini_core::Vec3(0.5, -0.5, 1.6), 0.15}};
  near.velocities = {rossini_core::Vec3::Zero()};
  const double start = a_->time();
  double end_a = 0.0, end_b = 0.0;
  int bound_a = 0, bound_b = 0, violations = 0;
  fjt_a_->sendGoal(sweep(*a_, 1.0));
  fjt_b_->sendGoal(sweep(*b_, 1.0));
  auto count = [&](const LockstepCell& c, int& bound) {
    const auto& st = c.scaling;
    if (st->protective_stop || st->binding.find("iso:") != std::string::npos) ++bound;
    for (std::size_t i = 0; i < st->velocity_limits.size(); ++i)
      if (st->velocities_toward_human[i] > st->velocity_limits[i] + 1e-9) ++violations;
  };
  ASSERT_TRUE(cycleUntil(
      [&] {
        count(*a_, bound_a);
        count(*b_, bound_b);
        if (end_a == 0.0 && fjt_a_->getState().isDone()) end_a = a_->time() - start;
        if (end_b == 0.0 && fjt_b_->getState().isDone()) end_b = b_->time() - start;
        return end_a > 0.0 && end_b > 0.0;
      },
      30.0, {}, near));
  EXPECT_EQ(fjt_a_->getState(), State::SUCCEEDED) << fjt_a_->getState().getText();
  EXPECT_EQ(fjt_b_->getState(), State::SUCCEEDED) << fjt_b_->getState().getText();
  EXPECT_LT(errorToSweepEnd(*a_), 3e-3);
  EXPECT_LT(errorToSweepEnd(*b_), 3e-3);
  EXPECT_NEAR(end_a, 1.0, 0.15) << "cell_a's robot is slowed by cell_b's operator";
  EXPECT_GT(end_b, end_a + 0.1) << "cell_b's operator did not slow cell_b's robot";
  EXPECT_EQ(bound_a, 0);
  EXPECT_GT(bound_b, 0);
  EXPECT_EQ(violations, 0);
  RecordProperty("duration_a", std::to_string(end_a));
  RecordProperty("duration_b", std::to_string(end_b));
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_two_namespaces");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
