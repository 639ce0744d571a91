// ground_truth_monitor: the safety invariant of a composed simulated run against the simulator's ground truth
// (GroundTruthCheck, include/rossini_execution/ground_truth_check.h). Per ScalingState (one per control
// cycle; its stamp is the joint state's that the cycle used) it takes that joint state, the true human capsules
// nearest in time, moved by their velocity to the cycle's stamp, and the command the cycle sent, and checks every
// link of the robot. A cycle whose joint state or ground truth has not arrived 0.2 s (sim) later is counted as
// unchecked. Writes the tally as JSON to ~out every 2 s and at shutdown.
// Parameters: ~cell_file, ~robot, ~out (required), ~description_dir. The ISO/TS 15066 values are the cell file's
// `safety` section, as the execution layer's.
#include "rossini_execution/ground_truth_check.h"

#include <ros/ros.h>
#include <rossini_core/description.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/ScalingState.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/joint_state.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/params.h>
#include <rossini_ros/topics.h>
#include <sensor_msgs/JointState.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

namespace {

using rossini_execution::GroundTruthCheck;
using rossini_execution::TrueHumanCapsule;
using rossini_ros::optionalParam;
using rossini_ros::requiredParam;

class GroundTruthMonitor {
 public:
  GroundTruthMonitor(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    const auto cell_file = requiredParam<std::string>(pnh, "cell_file");
    robot_ = requiredParam<std::string>(pnh, "robot");
    out_ = requiredParam<std::string>(pnh, "out");
    const auto description_dir = rossini_ros::packagePathParam(pnh, "description_dir", "rossini_description");
    for (const char* retired : {"ssm_preset", "ssm_reaction_time"})
      rossini_ros::refuseRetiredParam(pnh, retired, rossini_ros::safetyValuesInCell(cell_file));
    const auto cell = rossini_core::loadCell(cell_file, description_dir);
    const auto& instance = cell.robot(robot_);
    const auto model = rossini_core::loadRobotModel(description_dir, instance.model);
    auto chain = model.chain();
    joint_names_ = chain.jointNames();
    // The execution layer's values by the execution layer's rule: the cell's, T_r at least a slow base's period.
    const rossini_core::SsmParameters ssm =
        rossini_core::ssmForBase(cell.requireSafety("the ground-truth check"), model);
    check_ = std::make_unique<GroundTruthCheck>(std::move(chain), instance.base_pose.isometry(), ssm);
    // The zones the robot may never enter: the cell's human_only areas.
    std::vector<rossini_execution::ForbiddenZone> zones;
    for (const auto& a : cell.areas)
      if (a.access == rossini_core::AreaSpec::Access::HumanOnly) zones.push_back({a.id, a.box.min, a.box.max});
    zone_count_ = zones.size();
    check_->setForbiddenZones(std::move(zones));
    joint_sub_ = nh.subscribe(rossini_ros::topics::kJointStates, 200, &GroundTruthMonitor::onJoints, this);
    human_sub_ = nh.subscribe(rossini_ros::topics::kGroundTruthHuman, 50, &GroundTruthMonitor::onHuman, this);
    scaling_sub_ = nh.subscribe(rossini_ros::topics::kScalingState, 500, &GroundTruthMonitor::onScaling, this);
    timer_ = nh.createWallTimer(ros::WallDuration(2.0), [this](const ros::WallTimerEvent&) { write(); });
    ROS_INFO("ground_truth_monitor: robot %s, eq. 3.14 with the cell's a_max %.2f m/s^2 and T_r %.3f s, tally in %s",
             robot_.c_str(), ssm.max_deceleration, ssm.reaction_time, out_.c_str());
  }
  ~GroundTruthMonitor() { write(); }

 private:
  void onJoints(const sensor_msgs::JointState::ConstPtr& msg) {
    const auto reading = rossini_ros::readJoints(*msg, joint_names_);
    if (!reading.ok()) return;
    joints_.push_back({msg->header.stamp, reading.q});
    while (joints_.size() > 200) joints_.pop_front();
    processPending();
  }

  void onHuman(const rossini_msgs::CapsuleArray::ConstPtr& msg) {
    humans_.push_back(msg);
    while (humans_.size() > 50) humans_.pop_front();
    processPending();
  }

  // The three topics come over separate connections, so a cycle's ScalingState may arrive before its joint
  // state or before the ground truth of its instant: it waits (at most kWait of sim time) until both are here.
  static constexpr double kWait = 0.2;  ///< [s]

  void onScaling(const rossini_msgs::ScalingState::ConstPtr& m) {
    pending_.push_back(m);
    processPending();
  }

  void processPending() {
    while (!pending_.empty()) {
      const auto& m = pending_.front();
      const ros::Time t = m->header.stamp;
      const bool joints_here = std::any_of(joints_.begin(), joints_.end(), [&](const auto& j) { return j.first == t; });
      const bool truth_here = !humans_.empty() && humans_.back()->header.stamp >= t;
      const bool waited = !joints_.empty() && (joints_.back().first - t).toSec() > kWait;
      if (!(joints_here && truth_here) && !waited) return;
      checkCycle(*m);
      pending_.pop_front();
    }
  }

  void checkCycle(const rossini_msgs::ScalingState& m) {
    const ros::Time t = m.header.stamp;
    const Eigen::VectorXd* q = nullptr;
    for (auto it = joints_.rbegin(); it != joints_.rend(); ++it)
      if (it->first == t) {
        q = &it->second;
        break;
      }
    if (!q || humans_.empty() || m.command.size() != joint_names_.size()) {
      ++unchecked_;
      return;
    }
    const rossini_msgs::CapsuleArray* nearest = nullptr;
    for (const auto& h : humans_)
      if (!nearest || std::abs((h->header.stamp - t).toSec()) < std::abs((nearest->header.stamp - t).toSec()))
        nearest = h.get();
    if (!nearest->valid || std::abs((nearest->header.stamp - t).toSec()) > 0.05) {
      ++unchecked_;
      return;
    }
    const double dt = (t - nearest->header.stamp).toSec();
    std::vector<TrueHumanCapsule> human;
    for (const auto& c : nearest->capsules) {
      if (c.owner != rossini_msgs::Capsule::OWNER_HUMAN) continue;
      TrueHumanCapsule h;
      h.capsule = rossini_ros::fromMsg(c);
      h.velocity = rossini_ros::velocityOf(c);
      h.capsule.a += h.velocity * dt;
      h.capsule.b += h.velocity * dt;
      human.push_back(h);
    }
    Eigen::VectorXd q_dot(static_cast<Eigen::Index>(m.command.size()));
    for (std::size_t i = 0; i < m.command.size(); ++i) q_dot[static_cast<Eigen::Index>(i)] = m.command[i];
    try {
      check_->check(t.toSec(), *q, q_dot, human);
    } catch (const std::exception& e) {
      ++unchecked_;
      ROS_WARN_THROTTLE(5.0, "ground_truth_monitor: cycle at %.3f s not checked: %s", t.toSec(), e.what());
    }
  }

  void write() const {
    const auto& T = check_->tally();
    std::ofstream f(out_);
    f << "{\n  \"cycles\": " << T.cycles << ",\n  \"unchecked_cycles\": " << unchecked_
      << ",\n  \"moving_cycles\": " << T.moving << ",\n  \"rows\": " << T.rows
      << ",\n  \"violations\": " << T.violations << ",\n  \"contacts\": " << T.contacts
      << ",\n  \"max_ratio\": " << T.max_ratio << ",\n  \"min_distance_m\": "
      << (std::isfinite(T.min_distance) ? std::to_string(T.min_distance) : std::string("null"))
      << ",\n  \"forbidden_zones\": " << zone_count_ << ",\n  \"zone_intrusions\": " << T.zone_intrusions
      << ",\n  \"min_zone_clearance_m\": "
      << (std::isfinite(T.min_zone_clearance) ? std::to_string(T.min_zone_clearance) : std::string("null"));
    const auto list = [&f](const char* key, const std::vector<std::string>& lines) {
      f << ",\n  \"" << key << "\": [";
      for (std::size_t i = 0; i < lines.size(); ++i) {
        std::string s = lines[i];
        for (auto& ch : s)
          if (ch == '"' || ch == '\\') ch = '\'';
        f << (i ? ", " : "") << "\"" << s << "\"";
      }
      f << "]";
    };
    list("first_violations", T.first_violations);
    list("first_intrusions", T.first_intrusions);
    f << "\n}\n";
  }

  std::string robot_, out_;
  std::vector<std::string> joint_names_;
  std::unique_ptr<GroundTruthCheck> check_;
  std::deque<std::pair<ros::Time, Eigen::VectorXd>> joints_;
  std::deque<rossini_msgs::CapsuleArray::ConstPtr> humans_;
  std::deque<rossini_msgs::ScalingState::ConstPtr> pending_;
  long unchecked_ = 0;
  std::size_t zone_count_ = 0;
  ros::Subscriber joint_sub_, human_sub_, scaling_sub_;
  ros::WallTimer timer_;
};

}  // namespace

int main(int argc, char** argv) {
  return rossini_ros::spinNode<GroundTruthMonitor>(argc, argv, "ground_truth_monitor");
}
