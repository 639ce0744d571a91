/// rostest (cbf_nodelet.test): the CBF nodelet on ROS, driven in lock step (this node is the clock) with a
/// simulated MiR100 + UR10e (rossini_sim::RobotSimulator at 500 Hz) and a scripted operator who leads it, on the
/// mobile_cbf cell: it follows him within R(t) and keeps every link d_safe from him; R follows its topic at the
/// bounded rate; stale capsules, a NaN joint state and the enable service make it brake, and it resumes; a CbfMode
/// centres the sphere on the end effector (the operator guides it) and sets the weights, a bad one is refused.
#include "cbf_operator.h"

#include <rossini_core/description.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/CbfMode.h>
#include <rossini_msgs/CbfState.h>
#include <rossini_msgs/HumanSkeleton.h>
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
#include <std_srvs/SetBool.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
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
    cell_ = rossini_core::loadCell(description + "/cells/mobile_cbf.yaml", description);
    model_ = rossini_core::loadRobotModel(description, cell_.robot("arm").model);
    chain_.emplace(model_.chain());
    human_ = rossini_core::loadHumanModel(description + "/human/human.yaml");
    sim.emplace(rossini_sim::RobotSimulatorConfig::fromModel(model_, *chain_, 1.0 / kPeriod, 25), model_.home);
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>(rossini_ros::topics::kClock, 10);
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>(rossini_ros::topics::kJointStates, 10);
    shells_pub_ = nh_.advertise<rossini_msgs::CapsuleArray>(rossini_ros::topics::kHumanShells, 10);
    skeleton_pub_ = nh_.advertise<rossini_msgs::HumanSkeleton>(rossini_ros::topics::kHumanSkeleton, 10);
    radius_pub = nh_.advertise<std_msgs::Float64>(rossini_ros::topics::kCbfRadius, 10, true);
    mode_pub = nh_.advertise<rossini_msgs::CbfMode>(rossini_ros::topics::kCbfMode, 10, true);
    command_sub_ = nh_.subscribe<std_msgs::Float64MultiArray>(
        rossini_ros::topics::velocityCommand("arm"), 100,
        [this](const std_msgs::Float64MultiArray::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          command_ = m->data;
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    state_sub_ = nh_.subscribe<rossini_msgs::CbfState>(
        rossini_ros::topics::kCbfState, 100,
        [this](const rossini_msgs::CbfState::ConstPtr& m) {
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
    // The operator faces the end effector, his wrist about 0.45 m beyond it.
    const Vec3 ee = endEffector();
    at = Vec3(ee.x() + 1.1, ee.y() - 0.21, 0.0);
    joints_ = rossini_mobile_test::operatorJoints(human_, at, M_PI);
  }

  Vec3 endEffector() const { return chain_->tipPose(sim->position()).translation(); }

  /// Cycles until the nodelet answers (wall timeout).
  bool waitForNodelet(double wall_timeout = 60.0) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_timeout);
    while (ros::WallTime::now() < deadline)
      if (cycle()) return true;
    return false;
  }

  /// One cycle: the operator steps `walk` [m/s] (facing the end effector), then the clock, his capsules and skeleton
  /// (unless !publish_human), the joint state (or `joints_override`); waits for the CbfState of this stamp and
  /// integrates the command. False when the nodelet did not answer within 2 s (wall).
  bool cycle(const Vec3& walk = Vec3::Zero(), bool publish_human = true,
             const std::optional<Eigen::VectorXd>& joints_override = std::nullopt) {
    const ros::Time stamp(t_);
    publishClock();
    at += kPeriod * walk;
    const Vec3 ee = endEffector();
    const std::vector<Vec3> before = joints_;
    joints_ = rossini_mobile_test::operatorJoints(human_, at, std::atan2(ee.y() - at.y(), ee.x() - at.x()));
    if (publish_human) {
      rossini_msgs::CapsuleArray arr;
      arr.header.stamp = stamp;
      arr.header.frame_id = "world";
      arr.valid = true;
      const auto capsules = human_.capsulesAt(joints_);
      for (std::size_t k = 0; k < capsules.size(); ++k)
        arr.capsules.push_back(
            rossini_ros::toMsg(capsules[k], walk, human_.capsules[k].name, rossini_msgs::Capsule::OWNER_HUMAN));
      shells_pub_.publish(arr);
      rossini_msgs::HumanSkeleton sk;
      sk.header = arr.header;
      sk.names = human_.joints;
      for (std::size_t j = 0; j < joints_.size(); ++j) {
        geometry_msgs::Point p;
        p.x = joints_[j].x();
        p.y = joints_[j].y();
        p.z = joints_[j].z();
        sk.positions.push_back(p);
        const Vec3 v = (joints_[j] - before[j]) / kPeriod;
        geometry_msgs::Vector3 vm;
        vm.x = v.x();
        vm.y = v.y();
        vm.z = v.z();
        sk.velocities.push_back(vm);
      }
      skeleton_pub_.publish(sk);
    }
    sensor_msgs::JointState js;
    js.header.stamp = stamp;
    js.name = chain_->jointNames();
    const Eigen::VectorXd q = joints_override ? *joints_override : sim->position();
    js.position.assign(q.data(), q.data() + q.size());
    js.velocity.assign(sim->velocity().data(), sim->velocity().data() + sim->dof());
    joint_pub_.publish(js);
    std::unique_lock<std::mutex> lock(mutex_);
    if (!cv_.wait_for(lock, std::chrono::seconds(2), [&] { return state_ && state_->header.stamp == stamp; }))
      return false;
    state = state_;
    const std::vector<double> command = command_;
    lock.unlock();
    sim->commandVelocity(command);
    sim->step();
    t_ += kPeriod;
    return true;
  }

  /// Distance from every link capsule of the robot to the operator's capsules, minus d_safe (0.3 m) [m].
  double safetyMargin() const {
    const auto d = rossini_core::minimumDistance(chain_->capsules(sim->position()), human_.capsulesAt(joints_));
    return d.closest.distance - 0.3;
  }
  double baseSpeed() const { return std::abs(sim->baseBodyVelocity().x()) + std::abs(sim->baseBodyVelocity().z()); }

  std::optional<rossini_sim::RobotSimulator> sim;
  rossini_msgs::CbfState::ConstPtr state;  ///< the last cycle's
  ros::Publisher radius_pub, mode_pub;
  Vec3 at = Vec3::Zero();  ///< [m] the operator's floor point

 private:
  void publishClock() {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(t_);
    clock_pub_.publish(c);
  }

  rossini_core::CellDescription cell_;
  rossini_core::RobotModel model_;
  std::optional<rossini_core::KinematicChain> chain_;
  rossini_core::HumanModel human_;
  std::vector<Vec3> joints_;
  double t_ = 1.0;
  ros::NodeHandle nh_;
  ros::Publisher clock_pub_, joint_pub_, shells_pub_, skeleton_pub_;
  ros::Subscriber command_sub_, state_sub_;
  ros::AsyncSpinner spinner_{1};
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<double> command_;
  rossini_msgs::CbfState::ConstPtr state_;
};

class CbfNodelet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cell_ = std::make_unique<Lockstep>();
    ASSERT_TRUE(cell_->waitForNodelet()) << "the CBF nodelet does not answer";
  }
  static void TearDownTestSuite() { cell_.reset(); }
  static std::unique_ptr<Lockstep> cell_;
};
std::unique_ptr<Lockstep> CbfNodelet::cell_;

TEST_F(CbfNodelet, FollowsALeadingOperatorAndKeepsAwayFromHim) {
  Lockstep& c = *cell_;
  const Eigen::Vector2d base0 = c.sim->position().head<2>();
  double worst_follow = -1e9, worst_safety = 1e9;
  for (int k = 0; k < 3000; ++k) {  // 6 s: 0.5 s still, then he walks away along +x and to the side at 0.5 m/s
    ASSERT_TRUE(c.cycle(k < 250 ? Vec3::Zero() : Vec3(0.45, 0.2, 0.0))) << "cycle " << k;
    ASSERT_TRUE(c.state->enabled && c.state->ok) << "cycle " << k << ": " << c.state->error;
    if (c.state->follow_slack < 1e-6) worst_follow = std::max(worst_follow, c.state->follow_distance - c.state->radius);
    worst_safety = std::min(worst_safety, c.safetyMargin());
  }
  const double travel = (c.sim->position().head<2>() - base0).norm();
  std::printf("base travel %.2f m, max |ee - wrist| - R %.4f m, min distance - d_safe %.4f m\n", travel, worst_follow,
              worst_safety);
  EXPECT_GT(travel, 1.5) << "the base did not follow him";
  EXPECT_LE(worst_follow, 0.02) << "the end effector left the sphere (2 cm margin)";
  EXPECT_GE(worst_safety, -0.005) << "a link came within d_safe of him (5 mm margin)";
}

TEST_F(CbfNodelet, RadiusFollowsItsTopicAtTheBoundedRate) {
  Lockstep& c = *cell_;
  std_msgs::Float64 bad, wanted;
  bad.data = -1.0;
  c.radius_pub.publish(bad);  // refused: R stays
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(c.cycle());
  EXPECT_NEAR(c.state->radius, 0.8, 1e-9);
  wanted.data = 0.6;
  c.radius_pub.publish(wanted);
  double max_rate = 0.0;
  for (int k = 0; k < 1000 && std::abs(c.state->radius - 0.6) > 1e-9; ++k) {
    ASSERT_TRUE(c.cycle());
    max_rate = std::max(max_rate, std::abs(c.state->radius_rate));
  }
  EXPECT_NEAR(c.state->radius, 0.6, 1e-9) << "R did not reach the topic's 0.6 m within 2 s";
  EXPECT_LE(max_rate, 0.2 + 1e-9) << "R changed faster than radius_rate_limit";
  EXPECT_GT(max_rate, 0.19);
}

TEST_F(CbfNodelet, StaleCapsulesAndNaNJointStatesMakeItBrakeAndItResumes) {
  Lockstep& c = *cell_;
  // Get the robot moving again: he walks on.
  for (int k = 0; k < 250; ++k) ASSERT_TRUE(c.cycle(Vec3(0.45, 0.0, 0.0)));
  ASSERT_TRUE(c.state->ok) << c.state->error;
  // He vanishes from the shells and the skeleton: within input_timeout (0.1 s) + a cycle, the nodelet brakes.
  double previous = c.baseSpeed();
  bool stale_seen = false;
  for (int k = 0; k < 400; ++k) {
    ASSERT_TRUE(c.cycle(Vec3(0.45, 0.0, 0.0), false));
    if (k > 51) {
      ASSERT_FALSE(c.state->ok) << "cycle " << k;
      stale_seen = stale_seen || c.state->error.find("stale") != std::string::npos;
      ASSERT_LE(c.baseSpeed(), previous + 1e-9) << "cycle " << k << ": the robot sped up without its input";
    }
    previous = c.baseSpeed();
  }
  EXPECT_TRUE(stale_seen) << c.state->error;
  EXPECT_LT(c.baseSpeed(), 1e-6) << "0.8 s after its input went stale the base still moved";
  // Fresh input again: the capsules and the skeleton come on connections of their own, so the joint state of the
  // first cycle may reach the nodelet before them; within three cycles it runs again.
  for (int k = 0; k < 3 && !(c.state->ok); ++k) ASSERT_TRUE(c.cycle(Vec3(0.45, 0.0, 0.0)));
  EXPECT_TRUE(c.state->ok) << "it did not resume on fresh input: " << c.state->error;
  // A NaN in the joint state: braking, the reason named.
  Eigen::VectorXd q = c.sim->position();
  q(5) = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(c.cycle(Vec3::Zero(), true, q));
  EXPECT_FALSE(c.state->ok);
  EXPECT_NE(c.state->error.find("not finite"), std::string::npos) << c.state->error;
  ASSERT_TRUE(c.cycle());
  EXPECT_TRUE(c.state->ok) << c.state->error;
}

TEST_F(CbfNodelet, TheEnableServiceStopsAndResumesIt) {
  Lockstep& c = *cell_;
  std_srvs::SetBool off, on;
  off.request.data = false;
  on.request.data = true;
  ASSERT_TRUE(ros::service::waitForService(rossini_ros::topics::kCbfEnable, ros::Duration(10.0)));
  ASSERT_TRUE(ros::service::call(rossini_ros::topics::kCbfEnable, off));
  for (int k = 0; k < 500; ++k) {
    ASSERT_TRUE(c.cycle(Vec3(0.3, 0.0, 0.0)));
    ASSERT_FALSE(c.state->enabled);
  }
  EXPECT_LT(c.baseSpeed(), 1e-6) << "disabled for 1 s, the base still moved";
  EXPECT_LT(c.sim->velocity().tail(6).cwiseAbs().maxCoeff(), 1e-6) << "disabled for 1 s, the arm still moved";
  ASSERT_TRUE(ros::service::call(rossini_ros::topics::kCbfEnable, on));
  ASSERT_TRUE(c.cycle());
  EXPECT_TRUE(c.state->enabled && c.state->ok) << c.state->error;
}

rossini_msgs::CbfMode mode(const std::string& name, std::uint8_t centre, double base_weight, double arm_weight,
                           bool orientation) {
  rossini_msgs::CbfMode m;
  m.orientation = orientation;
  m.name = name;
  m.centre = centre;
  m.base_weight = base_weight;
  m.arm_weight = arm_weight;
  return m;
}

Vec3 vec(const geometry_msgs::Point& p) { return Vec3(p.x, p.y, p.z); }

TEST_F(CbfNodelet, AModeCentresTheSphereOnTheEndEffectorAndTheOperatorGuidesIt) {
  Lockstep& c = *cell_;
  std_msgs::Float64 radius;
  radius.data = 0.15;
  c.radius_pub.publish(radius);
  c.mode_pub.publish(mode("guide", rossini_msgs::CbfMode::CENTRE_END_EFFECTOR, 1.0, 0.01, false));
  bool anchored = false;
  for (int k = 0; k < 100 && !anchored; ++k) {
    ASSERT_TRUE(c.cycle());
    anchored = c.state->mode == "guide";
  }
  ASSERT_TRUE(anchored) << "the mode did not arrive within 100 cycles";
  EXPECT_EQ(c.state->centre, rossini_msgs::CbfMode::CENTRE_END_EFFECTOR);
  EXPECT_LT(c.state->follow_distance, 1e-9) << "the sphere is not centred on the end effector when the mode starts";
  const Vec3 offset = vec(c.state->follow_center) - vec(c.state->follow_joint);
  for (int k = 0; k < 3000 && std::abs(c.state->radius - 0.15) > 1e-9; ++k) ASSERT_TRUE(c.cycle());
  ASSERT_NEAR(c.state->radius, 0.15, 1e-9);
  // He moves his hand (he steps 0.3 m away along +x in 1.5 s): the end effector goes with it, the base (w_b >> w_m)
  // stays. W is small against the slack weights (beta = 1): with w_m = 1 the follow slack was as cheap as moving the
  // arm and the end effector trailed 5 cm outside R.
  const Vec3 ee0 = vec(c.state->end_effector);
  double worst_follow = -1e9, max_base = 0.0, worst_safety = 1e9;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(c.cycle(k < 750 ? Vec3(0.2, 0.0, 0.0) : Vec3::Zero())) << "cycle " << k;
    ASSERT_TRUE(c.state->ok) << c.state->error;
    ASSERT_LT((vec(c.state->follow_center) - vec(c.state->follow_joint) - offset).norm(), 1e-9)
        << "the centre does not move with the follow joint";
    worst_follow = std::max(worst_follow, c.state->follow_distance - c.state->radius);
    max_base = std::max(max_base, c.baseSpeed());
    worst_safety = std::min(worst_safety, c.safetyMargin());
  }
  const double moved = (vec(c.state->end_effector) - ee0).norm();
  std::printf(
      "guided: end effector moved %.3f m, max |ee - centre| - R %.4f m, max base speed %.4f, min distance - "
      "d_safe %.4f m\n",
      moved, worst_follow, max_base, worst_safety);
  EXPECT_GT(moved, 0.3 - 0.15 - 0.02) << "the end effector did not follow his hand (0.3 m, R 0.15 m)";
  EXPECT_LE(worst_follow, 0.02);
  EXPECT_LT(max_base, 0.02) << "the base moved with w_b >> w_m";
  EXPECT_GE(worst_safety, -0.005);
  // A mode with a weight of 0 is refused: the mode stays.
  c.mode_pub.publish(mode("bad", rossini_msgs::CbfMode::CENTRE_FOLLOW_JOINT, 0.0, 1.0, true));
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(c.cycle());
  EXPECT_EQ(c.state->mode, "guide");
  // Switched off and on again, guiding resumes from where the end effector is.
  std_srvs::SetBool off, on;
  off.request.data = false;
  on.request.data = true;
  ASSERT_TRUE(ros::service::call(rossini_ros::topics::kCbfEnable, off));
  for (int k = 0; k < 250; ++k) ASSERT_TRUE(c.cycle(Vec3(0.2, 0.0, 0.0)));
  EXPECT_GT(c.state->follow_distance, 0.03) << "off, the end effector should have stayed behind his hand";
  ASSERT_TRUE(ros::service::call(rossini_ros::topics::kCbfEnable, on));
  ASSERT_TRUE(c.cycle());
  EXPECT_TRUE(c.state->enabled && c.state->ok) << c.state->error;
  EXPECT_LT(c.state->follow_distance, 1e-9) << "not re-centred on the end effector after switching on";
  // Back to the wrist, R 0.8.
  radius.data = 0.8;
  c.radius_pub.publish(radius);
  for (int k = 0; k < 2000 && std::abs(c.state->radius - 0.8) > 1e-9; ++k) ASSERT_TRUE(c.cycle());
  c.mode_pub.publish(mode("follow", rossini_msgs::CbfMode::CENTRE_FOLLOW_JOINT, 1.0, 1.0, true));
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(c.cycle());
  EXPECT_EQ(c.state->mode, "follow");
  EXPECT_LT((vec(c.state->follow_center) - vec(c.state->follow_joint)).norm(), 1e-12);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_cbf_nodelet");
  return RUN_ALL_TESTS();
}
