/// rostest (follow_joint_trajectory.test): the execution nodelet's FollowJointTrajectory front, driven in lock
/// step by LockstepCell on test/cells/bench_bad_goal.yaml (give_up_timeout 1 s). Its messages are control_msgs'
/// on the wire (MD5 sums, and a client that calls the types control_msgs/...); a trajectory is followed through its
/// points and slowed by the ISO/TS 15066 rows near an operator, never above them; bad goals are refused before the
/// robot moves; one goal at a time across FollowJointTrajectory and ExecuteTask; a cancel brakes the robot; a stop
/// that does not clear aborts; ExecuteTask takes a goal configuration. The nodelet runs as in a ros_control cell
/// (~command_topic a group controller's, ~command_when_idle false): no command while idle. Its tuning values
/// (dynamic_reconfigure) change at run time and /diagnostics reports the values in use.
#include "lockstep_cell.h"

#include <diagnostic_msgs/DiagnosticArray.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <rossini_control_msgs/FollowJointTrajectoryAction.h>

#include <gtest/gtest.h>
#include <ros/package.h>
#include <std_msgs/Float64.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

namespace {

using rossini_execution_test::CycleInputs;
using rossini_execution_test::LockstepCell;
using FjtAction = rossini_control_msgs::FollowJointTrajectoryAction;
using FjtResult = rossini_control_msgs::FollowJointTrajectoryResult;
using FjtClient = actionlib::SimpleActionClient<FjtAction>;
using State = actionlib::SimpleClientGoalState;

const std::string kCommandTopic = "/arm/joint_group_velocity_controller/command";  ///< follow_joint_trajectory.test

class FollowJointTrajectory : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cell_ = std::make_unique<LockstepCell>(
        ros::package::getPath("rossini_execution") + "/test/cells/bench_bad_goal.yaml", "arm", 1.0, kCommandTopic);
    fjt_ = std::make_unique<FjtClient>(rossini_ros::topics::kFollowJointTrajectoryAction, false);
    ASSERT_TRUE(cell_->waitForNodelet()) << "the execution nodelet does not answer";
    ASSERT_TRUE(cycleUntil([] { return fjt_->isServerConnected(); }, 30.0)) << "no FollowJointTrajectory server";
  }
  static void TearDownTestSuite() {
    fjt_.reset();
    cell_.reset();
  }

  /// Cycles with `in` until `done` holds or `sim_timeout` passes; false on timeout or a silent nodelet.
  static bool cycleUntil(const std::function<bool()>& done, double sim_timeout, const CycleInputs& in = {}) {
    const double end = cell_->time() + sim_timeout;
    while (cell_->time() < end) {
      if (!cell_->cycle(in)) return false;
      if (done()) return true;
    }
    return false;
  }
  static double speed() { return cell_->sim->velocity().cwiseAbs().maxCoeff(); }
  static Eigen::VectorXd home() { return cell_->cell.robot("arm").home; }
  static void restAtHome() {
    cell_->reset(home());
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(cell_->cycle({}));
  }
  /// home → the base joint at 0 → task "free"'s goal (the base joint at +0.397), in `seconds`; joints in the
  /// order `names` (the robot's when empty).
  static rossini_control_msgs::FollowJointTrajectoryGoal sweep(double seconds, std::vector<std::string> names = {}) {
    const std::vector<std::string> ours = cell_->chain->jointNames();
    if (names.empty()) names = ours;
    rossini_control_msgs::FollowJointTrajectoryGoal g;
    g.trajectory.joint_names = names;
    const Eigen::VectorXd q0 = home();
    for (int k = 1; k <= 2; ++k) {
      Eigen::VectorXd q = q0;
      q[0] = q0[0] + k * 0.397;
      trajectory_msgs::JointTrajectoryPoint p;
      for (const auto& n : names) {
        const auto it = std::find(ours.begin(), ours.end(), n);
        p.positions.push_back(it == ours.end() ? 0.0 : q[it - ours.begin()]);
      }
      p.time_from_start = ros::Duration(seconds * k / 2.0);
      g.trajectory.points.push_back(p);
    }
    return g;
  }
  static Eigen::VectorXd sweepEnd() {
    Eigen::VectorXd q = home();
    q[0] += 2 * 0.397;
    return q;
  }
  /// Sends `goal`, cycles until it ends (sim timeout), returns its state.
  static State runGoal(const rossini_control_msgs::FollowJointTrajectoryGoal& goal, double sim_timeout,
                       const CycleInputs& in = {}) {
    fjt_->sendGoal(goal);
    cycleUntil([] { return fjt_->getState().isDone(); }, sim_timeout, in);
    return fjt_->getState();
  }

  static std::unique_ptr<LockstepCell> cell_;
  static std::unique_ptr<FjtClient> fjt_;
};
std::unique_ptr<LockstepCell> FollowJointTrajectory::cell_;
std::unique_ptr<FjtClient> FollowJointTrajectory::fjt_;

// control_msgs 1.5's MD5 sums (its generated headers, e.g. FollowJointTrajectoryActionGoal.h): a client built
// against control_msgs connects to this server.
TEST_F(FollowJointTrajectory, TheMessagesAreControlMsgsOnTheWire) {
  using namespace rossini_control_msgs;
  EXPECT_STREQ(ros::message_traits::md5sum<FollowJointTrajectoryGoal>(), "69636787b6ecbde4d61d711979bc7ecb");
  EXPECT_STREQ(ros::message_traits::md5sum<FollowJointTrajectoryActionGoal>(), "cff5c1d533bf2f82dd0138d57f4304bb");
  EXPECT_STREQ(ros::message_traits::md5sum<FollowJointTrajectoryResult>(), "493383b18409bfb604b4e26c676401d2");
  EXPECT_STREQ(ros::message_traits::md5sum<FollowJointTrajectoryActionResult>(), "c4fb3b000dc9da4fd99699380efcc5d9");
  EXPECT_STREQ(ros::message_traits::md5sum<FollowJointTrajectoryFeedback>(), "10817c60c2486ef6b33e97dcd87f4474");
  EXPECT_STREQ(ros::message_traits::md5sum<FollowJointTrajectoryActionFeedback>(), "d8920dc4eae9fc107e00999cce4be641");
}

// A client whose types are named control_msgs/... (as MoveIt's are) sends a goal and gets its result: ROS 1
// connects topics by MD5 sum.
TEST_F(FollowJointTrajectory, AClientOfControlMsgsIsServed) {
  restAtHome();
  ros::NodeHandle nh;
  const std::string ns = rossini_ros::topics::kFollowJointTrajectoryAction;
  using rossini_control_msgs::FollowJointTrajectoryActionGoal;
  using rossini_control_msgs::FollowJointTrajectoryActionResult;
  ros::AdvertiseOptions pub_opts;
  pub_opts.init<FollowJointTrajectoryActionGoal>(ns + "/goal", 10);
  pub_opts.datatype = "control_msgs/FollowJointTrajectoryActionGoal";
  ros::Publisher goal_pub = nh.advertise(pub_opts);
  std::mutex m;
  std::optional<FollowJointTrajectoryActionResult> result;
  ros::SubscribeOptions sub_opts;
  sub_opts.init<FollowJointTrajectoryActionResult>(ns + "/result", 10,
                                                   [&](const FollowJointTrajectoryActionResult::ConstPtr& r) {
                                                     std::lock_guard<std::mutex> lock(m);
                                                     if (r->status.goal_id.id == "control_msgs_client") result = *r;
                                                   });
  sub_opts.datatype = "control_msgs/FollowJointTrajectoryActionResult";
  ros::Subscriber result_sub = nh.subscribe(sub_opts);
  ASSERT_TRUE(cycleUntil([&] { return goal_pub.getNumSubscribers() > 0 && result_sub.getNumPublishers() > 0; }, 10.0))
      << "the server does not connect to topics typed control_msgs/...";
  FollowJointTrajectoryActionGoal goal;
  goal.header.stamp = ros::Time::now();
  goal.goal_id.id = "control_msgs_client";
  goal.goal_id.stamp = goal.header.stamp;
  goal.goal = sweep(2.0);
  goal_pub.publish(goal);
  ASSERT_TRUE(cycleUntil(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return result.has_value();
      },
      20.0))
      << "no result";
  EXPECT_EQ(result->status.status, actionlib_msgs::GoalStatus::SUCCEEDED) << result->status.text;
  EXPECT_EQ(result->result.error_code, FjtResult::SUCCESSFUL) << result->result.error_string;
  EXPECT_LT((cell_->sim->position() - sweepEnd()).cwiseAbs().maxCoeff(), 3e-3);
}

// The path through the points in the time the trajectory gives; near an operator slowed by the safety layer (the
// protective stop of the braking envelope, the ISO rows (3.14)) and never above the rows (0 m/s margin: they are
// the limit), with the override output carrying alpha and the feedback the tracking.
TEST_F(FollowJointTrajectory, FollowsThePointsAndSlowsNearTheOperator) {
  ros::NodeHandle nh;
  std::atomic<double> least_override{2.0};
  ros::Subscriber override_sub = nh.subscribe<std_msgs::Float64>(
      rossini_ros::topics::kSpeedScaling, 100,
      [&](const std_msgs::Float64::ConstPtr& m) { least_override = std::min(least_override.load(), m->data); });
  ASSERT_TRUE(cycleUntil([&] { return override_sub.getNumPublishers() > 0; }, 10.0));
  std::atomic<int> feedbacks{0};
  std::atomic<bool> feedback_names{true};
  struct Run {
    double duration = 0.0, least_alpha = 1.0, worst_ratio = 0.0;
    int row_violations = 0;
    int human_bound = 0;  ///< cycles in which the protective stop or an ISO row bound alpha
  };
  auto run = [&](const CycleInputs& in) {
    restAtHome();
    Run r;
    const double start = cell_->time();
    fjt_->sendGoal(
        sweep(1.0), FjtClient::SimpleDoneCallback(), FjtClient::SimpleActiveCallback(),
        [&](const rossini_control_msgs::FollowJointTrajectoryFeedbackConstPtr& f) {
          ++feedbacks;
          if (f->joint_names != cell_->chain->jointNames() || f->actual.positions.size() != f->joint_names.size())
            feedback_names = false;
        });
    while (!fjt_->getState().isDone() && cell_->time() < start + 30.0) {
      EXPECT_TRUE(cell_->cycle(in));
      const auto& st = cell_->scaling;
      if (st->protective_stop || st->binding.find("iso:") != std::string::npos) ++r.human_bound;
      if (speed() > 1e-3) r.least_alpha = std::min(r.least_alpha, st->alpha);
      for (std::size_t i = 0; i < st->velocity_limits.size(); ++i) {
        if (st->velocities_toward_human[i] > st->velocity_limits[i] + 1e-9) ++r.row_violations;
        if (st->velocity_limits[i] > 1e-6)
          r.worst_ratio = std::max(r.worst_ratio, st->velocities_toward_human[i] / st->velocity_limits[i]);
      }
    }
    r.duration = cell_->time() - start;
    EXPECT_EQ(fjt_->getState(), State::SUCCEEDED) << fjt_->getState().getText();
    EXPECT_EQ(fjt_->getResult()->error_code, FjtResult::SUCCESSFUL);
    EXPECT_LT((cell_->sim->position() - sweepEnd()).cwiseAbs().maxCoeff(), 3e-3);
    return r;
  };
  const Run alone = run({});
  EXPECT_NEAR(alone.duration, 1.0, 0.15) << "the trajectory's 1 s (the goal's start and end within a horizon tick)";
  CycleInputs in;
  // The operator stands in front of the bench where the sweep ends: the robot turns toward him.
  in.shells = {{rossini_core::Vec3(0.5, -0.5, 1.0), rossini_core::Vec3(0.5, -0.5, 1.6), 0.15}};
  in.velocities = {rossini_core::Vec3::Zero()};
  least_override = 2.0;
  const Run near = run(in);
  EXPECT_EQ(alone.row_violations + near.row_violations, 0);
  EXPECT_EQ(alone.human_bound, 0);
  EXPECT_GT(near.human_bound, 0) << "the operator did not slow the robot";
  EXPECT_LT(near.least_alpha, 0.9);
  EXPECT_GT(near.duration, alone.duration + 0.1);
  EXPECT_LE(least_override.load(), near.least_alpha + 0.01) << "the override output did not carry alpha";
  EXPECT_GT(feedbacks.load(), 0);
  EXPECT_TRUE(feedback_names.load());
  RecordProperty("duration_alone", std::to_string(alone.duration));
  RecordProperty("duration_near", std::to_string(near.duration));
  RecordProperty("least_alpha_near", std::to_string(near.least_alpha));
  RecordProperty("human_bound_cycles_near", std::to_string(near.human_bound));
  RecordProperty("worst_row_ratio", std::to_string(std::max(alone.worst_ratio, near.worst_ratio)));
}

// Refused before the robot moves, with control_msgs' codes and a reason naming the fault.
TEST_F(FollowJointTrajectory, RefusesWhatItCannotFollow) {
  restAtHome();
  double fastest = 0.0;
  auto refused = [&](const rossini_control_msgs::FollowJointTrajectoryGoal& g, int32_t code, const std::string& text) {
    const State s = runGoal(g, 5.0);
    EXPECT_EQ(s, State::ABORTED) << s.getText();
    ASSERT_TRUE(fjt_->getResult());
    EXPECT_EQ(fjt_->getResult()->error_code, code) << fjt_->getResult()->error_string;
    EXPECT_NE(fjt_->getResult()->error_string.find(text), std::string::npos) << fjt_->getResult()->error_string;
    fastest = std::max(fastest, speed());
  };
  std::vector<std::string> names = cell_->chain->jointNames();
  names[2] = "elbow";
  refused(sweep(2.0, names), FjtResult::INVALID_JOINTS, "joint 'elbow' is not a joint of robot arm");
  names = cell_->chain->jointNames();
  names.pop_back();
  refused(sweep(2.0, names), FjtResult::INVALID_JOINTS, "names 5 joints");
  names = cell_->chain->jointNames();
  names[1] = names[0];
  refused(sweep(2.0, names), FjtResult::INVALID_JOINTS, "named twice");
  auto g = sweep(2.0);
  g.trajectory.points[1].positions.pop_back();
  refused(g, FjtResult::INVALID_GOAL, "point 1 has 5 positions");
  g = sweep(2.0);
  g.trajectory.points[1].positions[1] = 0.8;  // the upper arm into the bench top (the cell's into_bench task)
  refused(g, FjtResult::INVALID_GOAL, "point 1 is in collision with the cell");
  g = sweep(2.0);
  g.trajectory.points[0].positions[3] = std::nan("");
  refused(g, FjtResult::INVALID_GOAL, "point 0 is not finite");
  g = sweep(2.0);
  g.trajectory.points.clear();
  refused(g, FjtResult::INVALID_GOAL, "no points");
  g = sweep(0.5);
  g.trajectory.header.stamp = ros::Time::now() - ros::Duration(0.6);
  refused(g, FjtResult::OLD_HEADER_TIMESTAMP, "ended in the past");
  EXPECT_LT(fastest, 1e-9) << "a refused goal moved the robot";
}

// One goal at a time: a FollowJointTrajectory goal while a task runs is refused naming the task, and the other
// way round; the running goal goes on.
TEST_F(FollowJointTrajectory, OneGoalAtATime) {
  restAtHome();
  rossini_msgs::ExecuteTaskGoal task;
  task.task_id = "free";
  cell_->client->sendGoal(task);
  ASSERT_TRUE(cycleUntil([] { return speed() > 1e-3; }, 5.0)) << "task free did not start";
  EXPECT_EQ(runGoal(sweep(2.0), 2.0), State::ABORTED);
  EXPECT_EQ(fjt_->getResult()->error_code, FjtResult::INVALID_GOAL);
  EXPECT_NE(fjt_->getResult()->error_string.find("is carrying out task free"), std::string::npos)
      << fjt_->getResult()->error_string;
  EXPECT_FALSE(cell_->client->getState().isDone()) << "the task was disturbed";
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 20.0));
  EXPECT_EQ(cell_->client->getState(), State::SUCCEEDED) << cell_->client->getState().getText();

  restAtHome();
  fjt_->sendGoal(sweep(4.0));
  ASSERT_TRUE(cycleUntil([] { return speed() > 1e-3; }, 5.0)) << "the trajectory did not start";
  task.task_id = "home";
  cell_->client->sendGoal(task);
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 2.0));
  EXPECT_EQ(cell_->client->getState(), State::ABORTED);
  EXPECT_EQ(cell_->client->getResult()->error, rossini_msgs::ExecuteTaskResult::INVALID_INPUT);
  EXPECT_NE(cell_->client->getResult()->reason.find("FollowJointTrajectory"), std::string::npos)
      << cell_->client->getResult()->reason;
  ASSERT_TRUE(cycleUntil([] { return fjt_->getState().isDone(); }, 20.0));
  EXPECT_EQ(fjt_->getState(), State::SUCCEEDED) << fjt_->getState().getText();
}

// A cancelled goal brakes to a stop off the path's end; a stop that does not clear aborts the goal after
// give_up_timeout (1 s) with PATH_TOLERANCE_VIOLATED and the cause.
TEST_F(FollowJointTrajectory, ACancelBrakesAndAPersistentStopAborts) {
  restAtHome();
  fjt_->sendGoal(sweep(2.0));
  ASSERT_TRUE(cycleUntil([] { return speed() > 0.05; }, 5.0)) << "the trajectory did not start";
  fjt_->cancelGoal();
  ASSERT_TRUE(cycleUntil([] { return fjt_->getState().isDone(); }, 2.0));
  EXPECT_EQ(fjt_->getState(), State::PREEMPTED) << fjt_->getState().getText();
  ASSERT_TRUE(cycleUntil([] { return speed() < 1e-6; }, 1.0)) << "the robot did not brake to a stop";
  EXPECT_GT((cell_->sim->position() - sweepEnd()).cwiseAbs().maxCoeff(), 0.05) << "it stopped short of the end";

  restAtHome();
  CycleInputs stop;
  stop.stop = true;
  const State s = runGoal(sweep(2.0), 5.0, stop);
  EXPECT_EQ(s, State::ABORTED) << s.getText();
  EXPECT_EQ(fjt_->getResult()->error_code, FjtResult::PATH_TOLERANCE_VIOLATED);
  EXPECT_NE(fjt_->getResult()->error_string.find("no progress"), std::string::npos) << fjt_->getResult()->error_string;
  EXPECT_LT(speed(), 1e-9) << "the robot moved under the stop";
}

// ExecuteTask with a configuration instead of a task id: planned and reached; a malformed one is refused.
TEST_F(FollowJointTrajectory, ExecuteTaskTakesAConfiguration) {
  restAtHome();
  rossini_msgs::ExecuteTaskGoal g;
  const Eigen::VectorXd end = sweepEnd();
  g.configuration.assign(end.data(), end.data() + end.size());
  cell_->client->sendGoal(g);
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 20.0));
  EXPECT_EQ(cell_->client->getState(), State::SUCCEEDED) << cell_->client->getState().getText();
  EXPECT_LT((cell_->sim->position() - end).cwiseAbs().maxCoeff(), 3e-3);

  g.task_id = "home";
  cell_->client->sendGoal(g);
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 2.0));
  EXPECT_EQ(cell_->client->getResult()->error, rossini_msgs::ExecuteTaskResult::INVALID_INPUT);
  EXPECT_NE(cell_->client->getResult()->reason.find("not both"), std::string::npos);
  g.task_id.clear();
  g.configuration.pop_back();
  cell_->client->sendGoal(g);
  ASSERT_TRUE(cycleUntil([] { return cell_->client->getState().isDone(); }, 2.0));
  EXPECT_EQ(cell_->client->getResult()->error, rossini_msgs::ExecuteTaskResult::INVALID_INPUT);
  EXPECT_NE(cell_->client->getResult()->reason.find("5 values"), std::string::npos)
      << cell_->client->getResult()->reason;
}

// ~command_when_idle false: after a goal the commands stop once the robot is at rest, the last one a zero velocity
// (which a ros_control group controller keeps); they resume with the next goal.
TEST_F(FollowJointTrajectory, NoCommandWhileIdle) {
  restAtHome();
  ASSERT_EQ(runGoal(sweep(1.0), 5.0), State::SUCCEEDED);
  int commanded = 0, settling = 0;
  for (int i = 0; i < 250; ++i) {  // 0.5 s idle
    ASSERT_TRUE(cell_->cycle({}));
    if (cell_->commanded) {
      ++commanded;
      settling = i + 1;
    }
  }
  EXPECT_LT(settling, 50) << "commands went on for " << settling << " idle cycles";
  EXPECT_LT(commanded, 50);
  ASSERT_FALSE(cell_->command.empty());
  for (double v : cell_->command) EXPECT_EQ(v, 0.0) << "the last command before the silence";
  EXPECT_LT(speed(), 1e-3);
  // RS4 falls silent while no goal runs: the layer holds, but there is nothing of its own to brake.
  CycleInputs rs4_silent;
  rs4_silent.publish_separation = false;
  int commanded_on_hold = 0;
  for (int i = 0; i < 250; ++i) {
    ASSERT_TRUE(cell_->cycle(rs4_silent));
    if (cell_->commanded) ++commanded_on_hold;
  }
  EXPECT_EQ(commanded_on_hold, 0) << "an input hold while idle commanded the arm";
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(cell_->cycle({}));
  fjt_->sendGoal(sweep(1.0));
  ASSERT_TRUE(cycleUntil([] { return cell_->commanded && speed() > 1e-3; }, 2.0)) << "commands did not resume";
  ASSERT_TRUE(cycleUntil([] { return fjt_->getState().isDone(); }, 5.0));
  EXPECT_EQ(fjt_->getState(), State::SUCCEEDED);
  RecordProperty("idle_cycles_commanded", std::to_string(commanded));
  RecordProperty("hold_cycles_commanded_while_idle", std::to_string(commanded_on_hold));
}

/// The execution nodelet's /diagnostics values (the latest status of "execution arm").
class ExecutionDiagnostics {
 public:
  ExecutionDiagnostics() : sub_(ros::NodeHandle().subscribe("/diagnostics", 10, &ExecutionDiagnostics::on, this)) {}
  /// Waits (wall time) until `key` is `want` within 1e-6 (numbers) or equal (text); false after `timeout` s.
  bool waitFor(const std::string& key, const std::string& want, double timeout = 5.0) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::WallTime::now() < end) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = std::find_if(values_.begin(), values_.end(), [&](const auto& kv) { return kv.key == key; });
        if (it != values_.end() && matches(it->value, want)) return true;
      }
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }

 private:
  static bool matches(const std::string& got, const std::string& want) {
    try {
      return std::abs(std::stod(got) - std::stod(want)) < 1e-6;
    } catch (const std::exception&) {
      return got == want;
    }
  }
  void on(const diagnostic_msgs::DiagnosticArray& a) {
    for (const auto& s : a.status) {
      if (s.name.find("execution arm") == std::string::npos) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      values_ = s.values;
    }
  }
  std::mutex mutex_;
  std::vector<diagnostic_msgs::KeyValue> values_;
  ros::Subscriber sub_;
};

dynamic_reconfigure::Reconfigure::Response reconfigure(double alpha_min, bool beta, double horizon_rate) {
  dynamic_reconfigure::Reconfigure srv;
  dynamic_reconfigure::DoubleParameter d;
  d.name = "alpha_min", d.value = alpha_min;
  srv.request.config.doubles.push_back(d);
  d.name = "horizon_rate", d.value = horizon_rate;
  srv.request.config.doubles.push_back(d);
  dynamic_reconfigure::BoolParameter b;
  b.name = "beta_enabled", b.value = beta;
  srv.request.config.bools.push_back(b);
  EXPECT_TRUE(ros::service::call("/execution/set_parameters", srv)) << "no dynamic_reconfigure service";
  return srv.response;
}

double configured(const dynamic_reconfigure::Reconfigure::Response& r, const std::string& name) {
  for (const auto& d : r.config.doubles)
    if (d.name == name) return d.value;
  return std::nan("");
}

// dynamic_reconfigure: alpha_min, beta on/off and the horizon rate change while the nodelet runs; /diagnostics reads
// alpha_min back from the controller; a value outside the .cfg's range is clamped to it (alpha_min < 1), never
// taken; a goal still runs to its end at the new horizon rate.
TEST_F(FollowJointTrajectory, TuningValuesChangeAtRunTime) {
  ExecutionDiagnostics diagnostics;
  double alpha_min0 = 0.0, horizon_rate0 = 0.0;
  bool beta0 = true;
  ASSERT_TRUE(ros::param::get("/execution/alpha_min", alpha_min0));
  ASSERT_TRUE(ros::param::get("/execution/horizon_rate", horizon_rate0));
  ASSERT_TRUE(ros::param::get("/execution/beta_enabled", beta0));
  EXPECT_TRUE(diagnostics.waitFor("alpha_min", std::to_string(alpha_min0))) << "the start value is not the one read";

  const auto set = reconfigure(0.55, false, 10.0);
  EXPECT_EQ(configured(set, "alpha_min"), 0.55);
  EXPECT_TRUE(diagnostics.waitFor("alpha_min", "0.55"));
  EXPECT_TRUE(diagnostics.waitFor("beta replans", "off"));
  EXPECT_TRUE(diagnostics.waitFor("horizon rate [Hz]", "10"));
  restAtHome();
  EXPECT_EQ(runGoal(sweep(1.0), 5.0), State::SUCCEEDED);

  const auto clamped = reconfigure(1.5, true, 20.0);
  EXPECT_EQ(configured(clamped, "alpha_min"), 0.99) << "the .cfg's maximum";
  EXPECT_TRUE(diagnostics.waitFor("alpha_min", "0.99"));
  EXPECT_TRUE(diagnostics.waitFor("beta replans", "on"));

  reconfigure(alpha_min0, beta0, horizon_rate0);
  EXPECT_TRUE(diagnostics.waitFor("alpha_min", std::to_string(alpha_min0)));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_follow_joint_trajectory");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
