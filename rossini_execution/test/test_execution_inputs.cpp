/// rostest (execution_inputs.test): the execution nodelet refuses what it cannot do and fails safe on bad
/// input, driven in lock step by LockstepCell on test/cells/bench_bad_goal.yaml (give_up_timeout 1 s):
/// unknown and robot-incapable tasks, a goal in collision, NaN joint states, stale shells, a persistent
/// RS4 stop, and preemption; the hold / unhold services, the speed-override outputs, the task status service and the
/// diagnostics.
#include "lockstep_cell.h"

#include <rossini_execution/execution_controller.h>
#include <rossini_msgs/TaskStatus.h>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/package.h>
#include <ros/service.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Int64.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace {

using rossini_execution_test::CycleInputs;
using rossini_execution_test::LockstepCell;
using Result = rossini_msgs::ExecuteTaskResult;
using State = actionlib::SimpleClientGoalState;

constexpr double kGiveUp = 1.0;          ///< [s] ~give_up_timeout in execution_inputs.test
constexpr double kInputTimeout = 0.1;    ///< [s] ~input_timeout (config/execution.yaml)
constexpr double kHorizonPeriod = 0.05;  ///< [s] 1 / ~horizon_rate: the action thread's tick

class ExecutionInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cell_ = std::make_unique<LockstepCell>(
        ros::package::getPath("rossini_execution") + "/test/cells/bench_bad_goal.yaml", "arm", 1.0);
    ASSERT_TRUE(cell_->waitForNodelet()) << "the execution nodelet does not answer";
  }
  static void TearDownTestSuite() { cell_.reset(); }

  /// Cycles with good inputs (an empty cell) until `done` holds or `sim_timeout` passes; false on timeout.
  static bool cycleUntil(const std::function<bool()>& done, double sim_timeout, CycleInputs in = {}) {
    const double end = cell_->time() + sim_timeout;
    while (cell_->time() < end) {
      if (!cell_->cycle(in)) return false;
      if (done()) return true;
    }
    return false;
  }
  /// Cycles with good inputs for `sim_time`; false when the nodelet stopped answering.
  static bool idle(double sim_time) {
    const double end = cell_->time() + sim_time;
    while (cell_->time() < end)
      if (!cell_->cycle({})) return false;
    return true;
  }
  static double speed() { return cell_->sim->velocity().cwiseAbs().maxCoeff(); }
  static bool zeroCommand() {
    for (double v : cell_->command)
      if (v != 0.0) return false;
    return true;
  }
  /// Puts the robot at home and lets the nodelet see it at rest.
  static void restAtHome() {
    cell_->reset(cell_->cell.robot("arm").home);
    ASSERT_TRUE(idle(0.02));
  }
  static void send(const std::string& task, const std::vector<std::string>& avoid_areas = {},
                   const std::string& request_id = {}) {
    rossini_msgs::ExecuteTaskGoal g;
    g.task_id = task;
    g.avoid_areas = avoid_areas;
    g.request_id = request_id;
    cell_->client->sendGoal(g);
  }
  static rossini_msgs::TaskStatus::Response taskStatus() {
    rossini_msgs::TaskStatus s;
    EXPECT_TRUE(ros::service::call(rossini_ros::topics::kTaskStatusService, s)) << "no task status service";
    return s.response;
  }
  static rossini_msgs::ExecuteTaskResult::ConstPtr run(const std::string& task, double sim_timeout,
                                                       const std::vector<std::string>& avoid_areas = {}) {
    send(task, avoid_areas);
    if (!cycleUntil([] { return cell_->client->getState().isDone(); }, sim_timeout)) return nullptr;
    return cell_->client->getResult();
  }

  static std::unique_ptr<LockstepCell> cell_;
};

std::unique_ptr<LockstepCell> ExecutionInputs::cell_;

TEST_F(ExecutionInputs, UnknownAndIncapableTasksAreRefused) {
  auto r = run("no_such_task", 5.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(cell_->client->getState(), State::ABORTED);
  EXPECT_EQ(r->error, Result::UNKNOWN_TASK);
  EXPECT_NE(r->reason.find("no_such_task"), std::string::npos) << r->reason;
  r = run("human_only", 5.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->error, Result::UNKNOWN_TASK);
  EXPECT_NE(r->reason.find("not robot-capable"), std::string::npos) << r->reason;
  EXPECT_LT(speed(), 1e-9) << "a refused task must not move the robot";
}

TEST_F(ExecutionInputs, GoalInCollisionIsAbortedWithTheReason) {
  restAtHome();
  const auto r = run("into_bench", 5.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(cell_->client->getState(), State::ABORTED);
  EXPECT_EQ(r->error, Result::NO_PLAN);
  EXPECT_NE(r->reason.find("collision"), std::string::npos) << r->reason;
  EXPECT_NE(r->reason.find("upper_arm_link"), std::string::npos)
      << "the reason should name the colliding link: " << r->reason;
  EXPECT_LT(speed(), 1e-9);
}

TEST_F(ExecutionInputs, AvoidAreasRefuseAGoalInTheHumansAreaAndAnUnknownArea) {
  restAtHome();
  auto r = run("free", 5.0, {"7"});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->error, Result::INVALID_INPUT);
  EXPECT_NE(r->reason.find("'7'"), std::string::npos) << r->reason;
  r = run("free", 5.0, {"2"});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->error, Result::NO_PLAN);
  EXPECT_NE(r->reason.find("area 2"), std::string::npos) << r->reason;
  EXPECT_NE(r->reason.find("avoid_areas"), std::string::npos) << r->reason;
  EXPECT_LT(speed(), 1e-9) << "a refused task must not move the robot";
}

TEST_F(ExecutionInputs, NanJointStatesStopAtOnceAndAbortTheTask) {
  restAtHome();
  send("free");
  ASSERT_TRUE(cycleUntil([] { return speed() > 0.2 && cell_->scaling->s > 0.15; }, 2.0))
      << "the robot did not start moving";
  CycleInputs nan;
  Eigen::VectorXd q = cell_->sim->position();
  q[1] = std::nan("");
  nan.joint_override = q;
  int cycles = 0;
  while (!cell_->client->getState().isDone() && cycles < 2000) {
    ASSERT_TRUE(cell_->cycle(nan));
    ++cycles;
    ASSERT_TRUE(zeroCommand()) << "cycle " << cycles << " after the NaN joint state";
    ASSERT_NE(cell_->scaling->hold_reason.find("NaN"), std::string::npos) << cell_->scaling->hold_reason;
  }
  ASSERT_TRUE(cell_->client->getState().isDone());
  EXPECT_EQ(cell_->client->getState(), State::ABORTED);
  EXPECT_EQ(cell_->client->getResult()->error, Result::INVALID_INPUT) << cell_->client->getResult()->reason;
  // After about give_up_timeout, counted from the last 0.1 s of trajectory progress (seen at a horizon
  // tick): at most that 0.1 s plus one tick sooner than give_up_timeout after the NaN.
  EXPECT_GT(cycles * LockstepCell::kPeriod, kGiveUp - rossini_execution::kMinTaskProgress - kHorizonPeriod - 0.01);
  EXPECT_LT(cycles * LockstepCell::kPeriod, kGiveUp + 0.5);
  EXPECT_LT(speed(), 1e-9) << "the robot must have braked to a stop";
}

TEST_F(ExecutionInputs, StaleShellsStopTheRobotUntilTheyAreFresh) {
  restAtHome();
  send("free");
  ASSERT_TRUE(cycleUntil([] { return speed() > 0.2; }, 2.0));
  CycleInputs silent;
  silent.publish_shells = false;
  int cycles = 0;
  ASSERT_TRUE(cycleUntil(
      [&] {
        ++cycles;
        return zeroCommand();
      },
      1.0, silent));
  // The last shells age past input_timeout: zero within one cycle of the timeout.
  EXPECT_NEAR(cycles * LockstepCell::kPeriod, kInputTimeout, 2 * LockstepCell::kPeriod);
  EXPECT_NE(cell_->scaling->hold_reason.find("stale"), std::string::npos) << cell_->scaling->hold_reason;
  // Fresh shells again: the task resumes and succeeds.
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 5.0));
  EXPECT_EQ(cell_->client->getState(), State::SUCCEEDED) << cell_->client->getResult()->reason;
  EXPECT_LT((cell_->sim->position() - cell_->cell.task("free").goals.back()).cwiseAbs().maxCoeff(), 0.01);
}

TEST_F(ExecutionInputs, PersistentRs4StopAbortsTheTask) {
  restAtHome();
  send("free");
  ASSERT_TRUE(cycleUntil([] { return speed() > 0.2; }, 2.0));
  CycleInputs stop;
  stop.stop = true;
  // The Separation travels on its own connection: the first cycle that uses it commands zero.
  ASSERT_TRUE(cycleUntil([] { return cell_->scaling->hold_reason.rfind("RS4 stop", 0) == 0; }, 0.1, stop));
  EXPECT_TRUE(zeroCommand()) << "a cycle that used an RS4 stop must command zero";
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, kGiveUp + 1.0, stop));
  EXPECT_EQ(cell_->client->getState(), State::ABORTED);
  EXPECT_EQ(cell_->client->getResult()->error, Result::STOPPED) << cell_->client->getResult()->reason;
  EXPECT_NE(cell_->client->getResult()->reason.find("scripted stop"), std::string::npos)
      << cell_->client->getResult()->reason;
}

TEST_F(ExecutionInputs, PreemptionBringsTheRobotToASafeStop) {
  restAtHome();
  send("free");
  ASSERT_TRUE(cycleUntil([] { return speed() > 0.5; }, 2.0));
  cell_->client->cancelGoal();
  const double t_cancel = cell_->time();
  ASSERT_TRUE(cycleUntil([] { return zeroCommand(); }, 1.0));
  // The action thread sees the cancel at its next tick.
  EXPECT_LT(cell_->time() - t_cancel, 2 * kHorizonPeriod + 0.02);
  ASSERT_TRUE(cycleUntil([] { return speed() < 1e-9; }, 1.0)) << "the robot must brake to a stop";
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 1.0));
  EXPECT_EQ(cell_->client->getState(), State::PREEMPTED);
  // ... and stay there.
  const Eigen::VectorXd q = cell_->sim->position();
  ASSERT_TRUE(idle(0.2));
  EXPECT_LT((cell_->sim->position() - q).norm(), 1e-9);
}

TEST_F(ExecutionInputs, HoldServicePausesTheTaskAndTheOverrideOutputsCarryAlpha) {
  ros::NodeHandle nh;
  std::atomic<double> scaling_out{-1.0};
  std::atomic<long> override_out{-1};
  ros::Subscriber a = nh.subscribe<std_msgs::Float64>(
      rossini_ros::topics::kSpeedScaling, 10, [&](const std_msgs::Float64::ConstPtr& m) { scaling_out = m->data; });
  ros::Subscriber b = nh.subscribe<std_msgs::Int64>(
      rossini_ros::topics::kSpeedOverride, 10, [&](const std_msgs::Int64::ConstPtr& m) { override_out = m->data; });
  for (int i = 0; i < 200 && (a.getNumPublishers() == 0 || b.getNumPublishers() == 0); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_GT(a.getNumPublishers() * b.getNumPublishers(), 0u) << "no speed-override publisher";
  /// The outputs of the last cycle (they travel on their own connections: wait up to 1 s wall for them).
  const auto outputsMatch = [&] {
    const double alpha = cell_->scaling->alpha;
    for (int i = 0; i < 100; ++i) {
      if (scaling_out == alpha && override_out == static_cast<long>(std::floor(100.0 * alpha + 1e-9))) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  };
  restAtHome();
  send("free");
  ASSERT_TRUE(cycleUntil([] { return speed() > 0.2 && cell_->scaling->alpha > 0.5; }, 2.0));
  EXPECT_TRUE(outputsMatch()) << "alpha " << cell_->scaling->alpha << ", outputs " << scaling_out << " / "
                              << override_out;
  std_srvs::Trigger hold;
  ASSERT_TRUE(ros::service::call(rossini_ros::topics::kHoldService, hold));
  EXPECT_TRUE(hold.response.success);
  ASSERT_TRUE(cycleUntil([] { return zeroCommand(); }, 0.1));
  EXPECT_NE(cell_->scaling->hold_reason.find("held by " + ros::names::resolve(rossini_ros::topics::kHoldService)),
            std::string::npos)
      << cell_->scaling->hold_reason;
  EXPECT_TRUE(outputsMatch());
  EXPECT_EQ(override_out, 0);
  // Held for twice give_up_timeout: a pause someone asked for does not abort the task.
  ASSERT_TRUE(idle(2 * kGiveUp));
  EXPECT_FALSE(cell_->client->getState().isDone()) << cell_->client->getResult()->reason;
  EXPECT_TRUE(zeroCommand());
  EXPECT_LT(speed(), 1e-9) << "the robot must have braked to a stop";
  std_srvs::Trigger unhold;
  ASSERT_TRUE(ros::service::call(rossini_ros::topics::kUnholdService, unhold));
  EXPECT_TRUE(unhold.response.success) << unhold.response.message;
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 5.0));
  EXPECT_EQ(cell_->client->getState(), State::SUCCEEDED) << cell_->client->getResult()->reason;
  std_srvs::Trigger again;
  ASSERT_TRUE(ros::service::call(rossini_ros::topics::kUnholdService, again));
  EXPECT_FALSE(again.response.success) << "unhold without a hold says so";
}

TEST_F(ExecutionInputs, TheTaskStatusServiceReportsTheLatestGoalAndHowItEnded) {
  // What a scheduler that restarted asks (issue 21 item 3).
  using Status = rossini_msgs::TaskStatus::Response;
  restAtHome();
  send("free", {}, "run/42");
  ASSERT_TRUE(cycleUntil([] { return speed() > 0.2; }, 2.0));
  Status s = taskStatus();
  EXPECT_EQ(s.state, Status::ACTIVE);
  EXPECT_EQ(s.task_id, "free");
  EXPECT_EQ(s.request_id, "run/42");
  EXPECT_GT(s.accepted.toSec(), 0.0);
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 5.0));
  s = taskStatus();
  EXPECT_EQ(s.state, Status::FINISHED);
  EXPECT_EQ(s.request_id, "run/42");
  EXPECT_EQ(s.error, Result::SUCCESS) << s.reason;
  EXPECT_GT(s.duration, 0.1);
  send("no_such_task", {}, "run/43");
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 5.0));
  s = taskStatus();
  EXPECT_EQ(s.state, Status::FINISHED);
  EXPECT_EQ(s.task_id, "no_such_task");
  EXPECT_EQ(s.request_id, "run/43");
  EXPECT_EQ(s.error, Result::UNKNOWN_TASK);
  EXPECT_NE(s.reason.find("no_such_task"), std::string::npos) << s.reason;
}

// /diagnostics (once a wall second, ExecutionHealth): OK when idle with good inputs, ERROR naming the input while the
// shells are missing or the joint states have stopped, WARN while a hold request holds a running task.
TEST_F(ExecutionInputs, DiagnosticsSayWhatHoldsTheRobot) {
  ros::NodeHandle nh;
  std::mutex m;
  std::optional<diagnostic_msgs::DiagnosticStatus> latest;
  ros::Subscriber sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
        for (const auto& st : msg->status)
          if (st.name.find("execution arm") != std::string::npos) {
            std::lock_guard<std::mutex> lock(m);
            latest = st;
          }
      });
  std::string seen;
  // Waits (wall time) for a fresh status of `level` whose message holds `part`, cycling with `in` unless `cycle` is
  // false (the joint states stop).
  const auto waitFor = [&](std::uint8_t level, const std::string& part, const CycleInputs& in, bool cycle = true) {
    {
      std::lock_guard<std::mutex> lock(m);
      latest.reset();
    }
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(5.0);
    while (ros::WallTime::now() < deadline) {
      if (cycle) {
        if (!cell_->cycle(in)) return false;
      } else {
        ros::WallDuration(0.01).sleep();
      }
      std::lock_guard<std::mutex> lock(m);
      if (latest) {
        seen = std::to_string(latest->level) + " '" + latest->message + "'";
        if (latest->level == level && latest->message.find(part) != std::string::npos) return true;
      }
    }
    return false;
  };
  using diagnostic_msgs::DiagnosticStatus;
  restAtHome();
  EXPECT_TRUE(waitFor(DiagnosticStatus::OK, "idle", {})) << "last status: " << seen;
  CycleInputs no_shells;
  no_shells.publish_shells = false;
  EXPECT_TRUE(waitFor(DiagnosticStatus::ERROR, "human shells", no_shells)) << "last status: " << seen;
  // A task held by request (a pause does not abort it), then resumed to its end.
  send("free");
  ASSERT_TRUE(cycleUntil([] { return speed() > 0.2; }, 2.0));
  std_srvs::Trigger hold;
  ASSERT_TRUE(ros::service::call(rossini_ros::topics::kHoldService, hold));
  EXPECT_TRUE(waitFor(DiagnosticStatus::WARN, "holding: held by", {})) << "last status: " << seen;
  std_srvs::Trigger unhold;
  ASSERT_TRUE(ros::service::call(rossini_ros::topics::kUnholdService, unhold));
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 10.0));
  EXPECT_EQ(cell_->client->getState(), State::SUCCEEDED) << cell_->client->getResult()->reason;
  EXPECT_TRUE(waitFor(DiagnosticStatus::OK, "idle", {})) << "last status: " << seen;
  EXPECT_TRUE(waitFor(DiagnosticStatus::ERROR, "no joint states", {}, false)) << "last status: " << seen;
  EXPECT_TRUE(waitFor(DiagnosticStatus::OK, "idle", {})) << "last status: " << seen;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_execution_inputs");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
