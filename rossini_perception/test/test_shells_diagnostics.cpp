/// rostest (shells_diagnostics.test): the safety shells' /diagnostics status "safety shells". ERROR before anything
/// arrives; OK while a full skeleton (the human model's neutral pose, swaying, in front of the lab bench) and the arm's
/// joint states come at 50 Hz; ERROR naming the stale skeleton when it stops while the joint states go on.
#include <rossini_core/description.h>
#include <rossini_msgs/HumanSkeleton.h>
#include <rossini_ros/topics.h>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <cmath>
#include <mutex>
#include <optional>
#include <string>

namespace {

class ShellsDiagnostics : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = rossini_core::loadHumanModel(ros::NodeHandle("~").param<std::string>("human_model", ""));
    sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 10, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
          for (const auto& st : msg->status)
            if (st.name.find("safety shells") != std::string::npos) {
              std::lock_guard<std::mutex> lock(mutex_);
              latest_ = st;
            }
        });
    skeleton_pub_ = nh_.advertise<rossini_msgs::HumanSkeleton>(rossini_ros::topics::kHumanSkeleton, 10);
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>(rossini_ros::topics::kJointStates, 10);
    spinner_.start();
  }

  /// Plays the inputs at 50 Hz (wall) until a fresh status of `level` holding `part` arrives (10 s at most).
  bool waitFor(std::uint8_t level, const std::string& part, bool skeleton, bool joints) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      latest_.reset();
    }
    ros::Rate rate(50.0);
    const ros::Time deadline = ros::Time::now() + ros::Duration(10.0);
    while (ros::Time::now() < deadline) {
      const ros::Time now = ros::Time::now();
      if (skeleton) {
        rossini_msgs::HumanSkeleton s;
        s.header.stamp = now;
        s.header.frame_id = "world";
        s.names = model_.joints;
        // in front of the bench on its operator side (lab.yaml: y = -0.85), swaying 1 cm: a live tracker never
        // repeats a sample (identical ones are a frozen tracker to the shells)
        const Eigen::Isometry3d pose(Eigen::Translation3d(0.01 * std::sin(0.3 * ++samples_), -1.2, 0.0));
        for (const auto& p : model_.neutralPositions(pose)) {
          geometry_msgs::Point q;
          q.x = p.x(), q.y = p.y(), q.z = p.z();
          s.positions.push_back(q);
        }
        skeleton_pub_.publish(s);
      }
      if (joints) {
        sensor_msgs::JointState js;
        js.header.stamp = now;
        js.name = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                   "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
        js.position = {-0.397, -2.034, 1.933, -1.470, -1.571, 0.0};  // lab.yaml's home
        js.velocity.assign(6, 0.0);
        joint_pub_.publish(js);
      }
      rate.sleep();
      std::lock_guard<std::mutex> lock(mutex_);
      if (latest_) {
        seen_ = std::to_string(latest_->level) + " '" + latest_->message + "'";
        if (latest_->level == level && latest_->message.find(part) != std::string::npos) return true;
      }
    }
    return false;
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{1};
  rossini_core::HumanModel model_;
  ros::Subscriber sub_;
  ros::Publisher skeleton_pub_, joint_pub_;
  std::mutex mutex_;
  std::optional<diagnostic_msgs::DiagnosticStatus> latest_;
  std::string seen_ = "(none)";
  int samples_ = 0;
};

TEST_F(ShellsDiagnostics, TheStatusSaysWhetherTheShellsAreValidAndWhyNot) {
  using diagnostic_msgs::DiagnosticStatus;
  EXPECT_TRUE(waitFor(DiagnosticStatus::ERROR, "no skeleton received", false, false)) << "last: " << seen_;
  EXPECT_TRUE(waitFor(DiagnosticStatus::OK, "human and robot shells valid", true, true)) << "last: " << seen_;
  EXPECT_TRUE(waitFor(DiagnosticStatus::ERROR, "human shells invalid: skeleton stale", false, true))
      << "last: " << seen_;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_shells_diagnostics");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
