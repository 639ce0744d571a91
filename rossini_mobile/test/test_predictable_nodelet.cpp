/// rostest (predictable_nodelet.test): the predictable planner's nodelet on ROS, in lock step (this node is the clock)
/// with a simulated MPO-500 + UR10e (rossini_sim::RobotSimulator at 500 Hz) and a scripted operator's capsules, on the
/// mobile_predictable cell with its two obstacles: without a goal, and for refused goals, it commands zero; a goal is
/// planned past the obstacles and reached with every control point in its tube, every link's speed toward the operator
/// within (3.14) on the command sent, and the control points' capsules clear of the obstacles; stale capsules stop it
/// and it resumes.
#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>
#include <rossini_core/ssm.h>
#include <rossini_mobile/cube_tube.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/PredictableState.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/topics.h>
#include <rossini_sim/robot_simulator.h>

#include <gtest/gtest.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Float64MultiArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace {

using rossini_core::Vec3;

constexpr double kPeriod = 0.002;  ///< [s] the model's 500 Hz

/// The robot, the operator and the clock, in lock step with the nodelet.
class Lockstep {
 public:
  Lockstep() {
    const std::string description = ros::package::getPath("rossini_description");
    cell = rossini_core::loadCell(description + "/cells/mobile_predictable.yaml", description);
    model_ = rossini_core::loadRobotModel(description, cell.robot("arm").model);
    chain.emplace(model_.chain());
    sim.emplace(rossini_sim::RobotSimulatorConfig::fromModel(model_, *chain, 1.0 / kPeriod, 25),
                cell.robot("arm").home);
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>(rossini_ros::topics::kClock, 10);
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>(rossini_ros::topics::kJointStates, 10);
    shells_pub_ = nh_.advertise<rossini_msgs::CapsuleArray>(rossini_ros::topics::kHumanShells, 10);
    goal_pub = nh_.advertise<sensor_msgs::JointState>(rossini_ros::topics::kPredictableGoal, 10);
    lambda_pub = nh_.advertise<std_msgs::Float64>(rossini_ros::topics::kPredictableLambda, 10, true);
    command_sub_ = nh_.subscribe<std_msgs::Float64MultiArray>(
        rossini_ros::topics::velocityCommand("arm"), 100,
        [this](const std_msgs::Float64MultiArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          command_ = m->data;
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    state_sub_ = nh_.subscribe<rossini_msgs::PredictableState>(
        rossini_ros::topics::kPredictableState, 100,
        [this](const rossini_msgs::PredictableState::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          state_ = m;
          cv_.notify_all();
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    spinner_.start();
    for (int i = 0; i < 1000 && ros::Time::now().isZero(); ++i) {
      publishClock();
      ros::WallDuration(0.01).sleep();
    }
    for (int i = 0; i < 500 && (goal_pub.getNumSubscribers() == 0 || lambda_pub.getNumSubscribers() == 0); ++i)
      ros::WallDuration(0.01).sleep();
  }

  /// Cycles until the nodelet answers (wall timeout).
  bool waitForNodelet(double wall_timeout = 60.0) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_timeout);
    while (ros::WallTime::now() < deadline)
      if (cycle()) return true;
    return false;
  }

  /// One cycle: the clock, the operator's capsules (unless !publish_human) and the joint state; waits for the
  /// PredictableState of this stamp and integrates the command. False when the nodelet did not answer within 2 s.
  bool cycle(bool publish_human = true) {
    const ros::Time stamp(t_);
    publishClock();
    human_sent = operatorCapsules();
    if (publish_human) {
      rossini_msgs::CapsuleArray arr;
      arr.header.stamp = stamp;
      arr.header.frame_id = "world";
      arr.valid = true;
      for (const auto& c : operatorCapsules())
        arr.capsules.push_back(rossini_ros::toMsg(c, velocity, "operator", rossini_msgs::Capsule::OWNER_HUMAN));
      shells_pub_.publish(arr);
    }
    sensor_msgs::JointState js;
    js.header.stamp = stamp;
    js.name = chain->jointNames();
    const Eigen::VectorXd q = sim->position(), v = sim->velocity();
    q_sent = q;
    js.position.assign(q.data(), q.data() + q.size());
    js.velocity.assign(v.data(), v.data() + v.size());
    joint_pub_.publish(js);
    std::unique_lock<std::mutex> lock(mutex_);
    if (!cv_.wait_for(lock, std::chrono::seconds(2), [&] { return state_ && state_->header.stamp == stamp; }))
      return false;
    state = state_;
    const std::vector<double> command = command_;
    lock.unlock();
    sim->commandVelocity(command);
    sim->step();
    at += kPeriod * velocity;
    t_ += kPeriod;
    return true;
  }

  /// The operator: a body and a forearm capsule standing at `at` [m] (world floor point).
  std::vector<rossini_core::Capsule> operatorCapsules() const {
    return {rossini_core::Capsule{at + Vec3(0, 0, 0.1), at + Vec3(0, 0, 1.6), 0.2},
            rossini_core::Capsule{at + Vec3(0, 0, 1.2), at + Vec3(0.3, 0, 1.2), 0.06}};
  }

  void sendGoal(const Eigen::VectorXd& q) {
    for (int i = 0; i < 500 && goal_pub.getNumSubscribers() == 0; ++i) ros::WallDuration(0.01).sleep();
    sensor_msgs::JointState g;
    g.name = chain->jointNames();
    g.position.assign(q.data(), q.data() + q.size());
    goal_pub.publish(g);
  }

  std::optional<rossini_sim::RobotSimulator> sim;
  std::optional<rossini_core::KinematicChain> chain;
  rossini_core::CellDescription cell;
  rossini_msgs::PredictableState::ConstPtr state;  ///< the last cycle's
  Eigen::VectorXd q_sent;                          ///< the joint state of the last cycle
  std::vector<rossini_core::Capsule> human_sent;   ///< the operator's capsules of the last cycle
  ros::Publisher goal_pub, lambda_pub;
  Vec3 at{-1.2, -2.2, 0.0};  ///< [m] the operator's floor point (away from the robot at the start)
  Vec3 velocity = Vec3::Zero();

 private:
  void publishClock() {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(t_);
    clock_pub_.publish(c);
  }

  rossini_core::RobotModel model_;
  double t_ = 1.0;
  ros::NodeHandle nh_;
  ros::Publisher clock_pub_, joint_pub_, shells_pub_;
  ros::Subscriber command_sub_, state_sub_;
  ros::AsyncSpinner spinner_{1};
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<double> command_;
  rossini_msgs::PredictableState::ConstPtr state_;
};

class PredictableNodelet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cell_ = std::make_unique<Lockstep>();
    ASSERT_TRUE(cell_->waitForNodelet()) << "the predictable nodelet does not answer";
  }
  static void TearDownTestSuite() { cell_.reset(); }
  static std::unique_ptr<Lockstep> cell_;
  static inline const rossini_core::SsmParameters ssm_ = rossini_core::ssmPreset("table4_3");
  static inline double worst_excess_ = -std::numeric_limits<double>::infinity();

  /// Cycles until the nodelet runs a new plan (its state has a duration and is ok), at most `cycles`.
  static bool waitForPlan(int cycles = 2500) {
    Lockstep& c = *cell_;
    for (int k = 0; k < cycles; ++k) {
      if (!c.cycle()) return false;
      if (c.state->ok && c.state->duration > 0.0 && !c.state->finished) return true;
    }
    return false;
  }

  /// Checks one running cycle: the command within the velocity limits, every control point within a cube
  /// diagonal of its nominal path, every link's commanded speed toward the operator within its (3.14) limit, and
  /// the control points' capsules clear of the cell's obstacles (measured on the simulated robot).
  static void checkCycle(double lambda_h, int k) {
    Lockstep& c = *cell_;
    const auto& s = *c.state;
    ASSERT_EQ(s.command.size(), c.chain->dof());
    for (std::size_t j = 0; j < s.command.size(); ++j)
      ASSERT_LE(std::abs(s.command[j]), c.chain->velocityLimits()(static_cast<Eigen::Index>(j)) + 1e-9);
    for (double d : s.path_deviation) ASSERT_LE(d, lambda_h * std::sqrt(3.0) + 1e-6) << "cycle " << k;
    for (std::size_t r = 0; r < s.toward_human.size(); ++r)
      ASSERT_LE(s.toward_human[r], s.v_max[r] + 1e-6) << "cycle " << k << " link " << s.iso_links[r];
    // Independently, on what is sent to the robot (q_dot_cmd with the low-level correction of (6.12)): every link's
    // closest point to the operator, its speed toward him against (3.14) at that distance (he stands still here).
    // The nodelet scales the K_l correction into the rows; margin 5 mm/s for the rows being formed at q^v, not q.
    const Eigen::VectorXd command =
        Eigen::Map<const Eigen::VectorXd>(s.command.data(), static_cast<Eigen::Index>(s.command.size()));
    const auto poses = c.chain->linkPoses(c.q_sent);
    const auto links = c.chain->capsules(c.q_sent);
    for (std::size_t i = 0; i < links.size(); ++i) {
      const auto& lc = c.chain->linkCapsules()[i];
      if (lc.segment == rossini_core::LinkCapsule::kRoot) continue;
      const auto d = rossini_core::minimumDistance({links[i]}, c.human_sent);
      const auto J = c.chain->pointJacobian(c.q_sent, lc.segment, poses[lc.segment].inverse() * d.closest.on_first);
      const double toward = (J.topRows<3>() * command).dot(d.closest.direction);
      const double limit = rossini_core::maxRobotSpeed(std::max(0.0, d.closest.distance), 0.0, ssm_);
      ASSERT_LE(toward, limit + 5e-3) << "cycle " << k << ": " << lc.link << " at " << d.closest.distance << " m";
      worst_excess_ = std::max(worst_excess_, toward - limit);
    }
    const auto capsules = c.chain->capsules(c.sim->position());
    const auto obstacles = rossini_mobile::obstacleBoxes(c.cell);
    for (const std::string& link : s.control_points) {
      for (std::size_t i = 0; i < capsules.size(); ++i) {
        if (c.chain->linkCapsules()[i].link != link) continue;
        for (const auto& o : obstacles) {
          ASSERT_GT(rossini_core::capsuleBoxDistance(capsules[i], o.box.min, o.box.max), 0.0)
              << "cycle " << k << ": " << link << " touches " << o.id;
        }
      }
    }
  }
};
std::unique_ptr<Lockstep> PredictableNodelet::cell_;

TEST_F(PredictableNodelet, CommandsZeroWithoutAGoalAndRefusesBadGoals) {
  Lockstep& c = *cell_;
  const Eigen::VectorXd q0 = c.sim->position();
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(c.cycle());
  EXPECT_FALSE(c.state->ok);
  EXPECT_NE(c.state->error.find("no goal"), std::string::npos) << c.state->error;
  for (double v : c.state->command) EXPECT_EQ(v, 0.0);

  const auto expectRefused = [&](const sensor_msgs::JointState& goal, const std::string& what) {
    for (int i = 0; i < 500 && c.goal_pub.getNumSubscribers() == 0; ++i) ros::WallDuration(0.01).sleep();
    c.goal_pub.publish(goal);
    bool refused = false;
    for (int k = 0; k < 500 && !refused; ++k) {
      ASSERT_TRUE(c.cycle());
      refused =
          c.state->error.find("goal refused") != std::string::npos && c.state->error.find(what) != std::string::npos;
      ASSERT_FALSE(c.state->ok && c.state->duration > 0.0) << "a bad goal was planned";
    }
    EXPECT_TRUE(refused) << "expected a refusal naming '" << what << "', state: " << c.state->error;
  };
  sensor_msgs::JointState missing;
  missing.name = {"base_x_joint", "base_y_joint"};
  missing.position = {1.0, 0.0};
  expectRefused(missing, "joints");
  sensor_msgs::JointState nan;
  nan.name = c.chain->jointNames();
  nan.position.assign(c.chain->dof(), 0.0);
  nan.position[4] = std::numeric_limits<double>::quiet_NaN();
  expectRefused(nan, "finite");
  sensor_msgs::JointState outside = nan;
  outside.position = std::vector<double>(q0.data(), q0.data() + q0.size());
  outside.position[4] = 100.0;
  expectRefused(outside, "limits");
  EXPECT_LT((c.sim->position() - q0).cwiseAbs().maxCoeff(), 1e-9) << "the robot moved without a goal";
}

TEST_F(PredictableNodelet, ReachesItsGoalPastTheObstaclesInsideItsTubes) {
  Lockstep& c = *cell_;
  const Eigen::VectorXd qf = c.cell.task("1").goals.front();
  c.sendGoal(qf);
  ASSERT_TRUE(waitForPlan()) << c.state->error;
  const double duration = c.state->duration;
  int k = 0;
  for (; k < static_cast<int>((duration + 4.0) / kPeriod) && !c.state->finished; ++k) {
    ASSERT_TRUE(c.cycle());
    ASSERT_TRUE(c.state->ok) << "cycle " << k << ": " << c.state->error;
    checkCycle(0.3, k);
  }
  std::printf(
      "q_i -> q_f past the obstacles: %.2f s nominal, finished after %.2f s; worst commanded speed toward the "
      "operator minus its limit so far %.5f m/s\n",
      duration, k * kPeriod, worst_excess_);
  EXPECT_TRUE(c.state->finished);
  EXPECT_LT((c.sim->position() - qf).cwiseAbs().maxCoeff(), 0.011);
}

TEST_F(PredictableNodelet, StaleCapsulesStopItAndItResumes) {
  Lockstep& c = *cell_;
  const Eigen::VectorXd qi = c.cell.robot("arm").home;
  c.sendGoal(qi);
  ASSERT_TRUE(waitForPlan()) << c.state->error;
  for (int k = 0; k < 400; ++k) ASSERT_TRUE(c.cycle());
  ASSERT_TRUE(c.state->ok) << c.state->error;
  // The capsules stop coming: within input_timeout (0.1 s) + a cycle the command is zero, the reason named.
  bool stale_seen = false;
  double tau_stopped = -1.0;
  for (int k = 0; k < 150; ++k) {
    ASSERT_TRUE(c.cycle(false));
    if (k > 51) {
      ASSERT_FALSE(c.state->ok) << "cycle " << k;
      for (double v : c.state->command) ASSERT_EQ(v, 0.0) << "cycle " << k;
      stale_seen = stale_seen || c.state->error.find("stale") != std::string::npos;
    }
    if (k == 53) tau_stopped = c.state->trajectory_time;
  }
  EXPECT_TRUE(stale_seen) << c.state->error;
  // The trajectory's time argument over the 96 stopped cycles since: on sim time under the nominal law, held under
  // the progress law (rossini_mobile::TimeLaw; predictable_nodelet_progress.test runs this case with it).
  const std::string law = ros::param::param<std::string>("/predictable/time_law", "nominal");
  EXPECT_NEAR(c.state->trajectory_time - tau_stopped, law == "progress" ? 0.0 : 96 * kPeriod, 1e-6) << law;
  for (int k = 0; k < 3 && !c.state->ok; ++k) ASSERT_TRUE(c.cycle());
  EXPECT_TRUE(c.state->ok) << "it did not resume on fresh capsules: " << c.state->error;
  for (int k = 0; k < 15000 && !c.state->finished; ++k) {
    ASSERT_TRUE(c.cycle());
    ASSERT_TRUE(c.state->ok) << "cycle " << k << ": " << c.state->error;
    checkCycle(0.3, k);
  }
  EXPECT_TRUE(c.state->finished) << "it did not get back to q_i";
}

TEST_F(PredictableNodelet, TakesLambdaForTheNextPlanFromItsTopic) {
  Lockstep& c = *cell_;
  ASSERT_TRUE(c.state->finished) << "the previous plan should have finished";
  std_msgs::Float64 lambda;
  lambda.data = 0.01;  // below min_edge (0.02 m): refused
  c.lambda_pub.publish(lambda);
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(c.cycle());
  EXPECT_NEAR(c.state->lambda_h, 0.3, 1e-12);
  lambda.data = 0.05;
  c.lambda_pub.publish(lambda);
  for (int k = 0; k < 500 && std::abs(c.state->lambda_h - 0.05) > 1e-12; ++k) ASSERT_TRUE(c.cycle());
  ASSERT_NEAR(c.state->lambda_h, 0.05, 1e-12) << "the nodelet did not take lambda_h from its topic";
  c.sendGoal(c.cell.task("1").goals.front());
  ASSERT_TRUE(waitForPlan()) << c.state->error;
  EXPECT_NEAR(c.state->lambda_h, 0.05, 1e-12);
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(c.cycle());
    ASSERT_TRUE(c.state->ok) << "cycle " << k << ": " << c.state->error;
    checkCycle(0.05, k);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_predictable_nodelet");
  return RUN_ALL_TESTS();
}
