/// rossini_perception/SafetyShellsNodelet: the dynamic safety shells of section 4.2.2 (parameters and
/// topics in README.md). Human shells on every skeleton (240 Hz), robot shells on every joint state;
/// a timer marks the human shells invalid and publishes the RS4 voxel envelope when the skeleton is stale.
#include "rossini_perception/ros_conversions.h"
#include "rossini_perception/safety_shells.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rossini_core/input_guards.h>
#include <rossini_msgs/HumanSkeleton.h>
#include <rossini_ros/robot_bases.h>
#include <rossini_ros/robot_model.h>
#include <rossini_ros/topics.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <pluginlib/class_list_macros.hpp>

#include <boost/make_shared.hpp>

#include <deque>
#include <memory>
#include <mutex>

namespace rossini_perception {

namespace topics = rossini_ros::topics;

class SafetyShellsNodelet : public nodelet::Nodelet {
 public:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      readParameters(pnh);
    } catch (const std::exception& e) {
      NODELET_FATAL("safety shells: %s", e.what());
      throw;
    }
    human_pub_ = nh.advertise<rossini_msgs::CapsuleArray>(topics::kHumanShells, 10);
    robot_pub_ = nh.advertise<rossini_msgs::CapsuleArray>(topics::kRobotShells, 10);
    marker_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 2);
    skeleton_sub_ = nh.subscribe(topics::kHumanSkeleton, 10, &SafetyShellsNodelet::onSkeleton, this,
                                 ros::TransportHints().tcpNoDelay());
    voxel_sub_ = nh.subscribe(topics::kHumanVoxels, 2, &SafetyShellsNodelet::onVoxels, this);
    joint_sub_ = nh.subscribe(topics::kJointStates, 20, &SafetyShellsNodelet::onJoints, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / check_rate_), &SafetyShellsNodelet::onTimer, this);
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    updater_->setHardwareID("perception");
    updater_->add("safety shells", this, &SafetyShellsNodelet::diagnose);
    // Wall time: a stopped /clock must not silence the diagnostics.
    diagnostics_timer_ =
        nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { updater_->force_update(); });
  }

 private:
  struct SkeletonSample {
    ros::Time stamp;
    std::vector<Vec3> p, v;
  };

  void readParameters(ros::NodeHandle& pnh) {
    const std::string cell_file = requiredParam<std::string>(pnh, "cell_file");
    const std::string description_dir = packagePathParam(pnh, "description_dir", "rossini_description", "");
    const std::string model_file =
        optionalParam<std::string>(pnh, "human_model", description_dir + "/human/human.yaml");
    HumanShells::Params hp;
    hp.latency = optionalParam(pnh, "latency", hp.latency);
    hp.reaction_time = optionalParam(pnh, "reaction_time", hp.reaction_time);
    hp.padding = optionalParam(pnh, "padding", hp.padding);
    hp.voxel_margin = optionalParam(pnh, "voxel_margin", hp.voxel_margin);
    hp.fusion_distance = optionalParam(pnh, "fusion_distance", hp.fusion_distance);
    hp.cluster_distance = optionalParam(pnh, "cluster_distance", hp.cluster_distance);
    hp.max_human_speed = optionalParam(pnh, "max_human_speed", hp.max_human_speed);
    skeleton_timeout_ = optionalParam(pnh, "skeleton_timeout", 0.1);
    voxel_timeout_ = optionalParam(pnh, "voxel_timeout", 0.5);
    check_rate_ = optionalParam(pnh, "check_rate", 50.0);
    if (!(skeleton_timeout_ > 0 && voxel_timeout_ > 0 && check_rate_ > 0))
      throw std::runtime_error("skeleton_timeout, voxel_timeout and check_rate must be > 0");
    skeleton_frozen_ = rossini_core::FrozenInputDetector(optionalParam(pnh, "frozen_samples", 3));
    human_ = std::make_unique<HumanShells>(rossini_core::loadHumanModel(model_file), hp);
    RobotShells::Params rp;
    rp.latency = optionalParam(pnh, "robot_latency", rp.latency);
    rp.reaction_time = optionalParam(pnh, "robot_reaction_time", rp.reaction_time);
    rp.padding = optionalParam(pnh, "robot_padding", rp.padding);
    auto cell = rossini_core::loadCell(cell_file, description_dir);
    for (const auto& line : rossini_ros::applyRobotBasesFromTf(cell, pnh, description_dir))
      NODELET_INFO("safety shells: %s", line.c_str());
    frame_ = cell.frame;
    // ~robot_description (rossini_ros/robot_model.h) is the URDF of one robot: ~robot, or the cell's only one.
    const std::string users_robot =
        optionalParam<std::string>(pnh, "robot", cell.robots.size() == 1 ? cell.robots.front().name : "");
    if (pnh.hasParam("robot_description") && users_robot.empty())
      throw std::runtime_error("parameter " + pnh.resolveName("robot_description") + ": the cell has " +
                               std::to_string(cell.robots.size()) + " robots; say whose URDF it is with " +
                               pnh.resolveName("robot"));
    for (const auto& r : cell.robots) {
      std::string said;
      const auto model = rossini_ros::robotModelFor(pnh, description_dir, r.model, r.name == users_robot, &said);
      NODELET_INFO("safety shells: %s: %s", r.name.c_str(), said.c_str());
      robots_.emplace_back(r.name, model.chain(), r.base_pose.isometry(), rp);
    }
    robot_q_.resize(robots_.size());
    robot_qdot_.resize(robots_.size());
    robot_seen_.assign(robots_.size(), false);
  }

  bool mapSkeleton(const rossini_msgs::HumanSkeleton& msg, SkeletonSample& s) {
    const auto& joints = human_->model().joints;
    if (msg.names != last_names_) {
      index_.assign(joints.size(), static_cast<std::size_t>(-1));
      for (std::size_t i = 0; i < msg.names.size(); ++i)
        for (std::size_t j = 0; j < joints.size(); ++j)
          if (msg.names[i] == joints[j]) index_[j] = i;
      last_names_ = msg.names;
    }
    if (msg.positions.size() != msg.names.size()) return false;
    const bool have_v = msg.velocities.size() == msg.names.size();
    s.stamp = msg.header.stamp;
    s.p.resize(joints.size());
    s.v.resize(have_v ? joints.size() : 0);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (index_[j] == static_cast<std::size_t>(-1)) return false;
      const auto& p = msg.positions[index_[j]];
      s.p[j] = Vec3(p.x, p.y, p.z);
      if (!s.p[j].allFinite()) return false;
      if (have_v) {
        const auto& v = msg.velocities[index_[j]];
        s.v[j] = Vec3(v.x, v.y, v.z);
        if (!s.v[j].allFinite()) return false;
      }
    }
    return true;
  }

  void onSkeleton(const rossini_msgs::HumanSkeleton::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    SkeletonSample s;
    if (!mapSkeleton(*msg, s)) {
      NODELET_WARN_THROTTLE(5.0, "safety shells: skeleton on %s lacks joints of the human model or has NaN; ignored",
                            skeleton_sub_.getTopic().c_str());
      return;
    }
    if (msg->header.frame_id != frame_) {
      // Refused, not relabelled: a skeleton in another frame is somewhere else. The shells go stale and say why.
      frame_error_ = "skeleton in frame '" + msg->header.frame_id + "', expected the cell frame '" + frame_ + "'";
      NODELET_ERROR_THROTTLE(5.0, "safety shells: %s; ignored", frame_error_.c_str());
      return;
    }
    frame_error_.clear();
    // A tracker re-stamping its last sample: not fresh, whatever its stamp says (the timer reports it).
    if (skeleton_frozen_.observe(
            s.stamp.toSec(), rossini_core::FrozenInputDetector::fingerprint(s.p.data(), s.p.size() * sizeof(Vec3)))) {
      NODELET_WARN_THROTTLE(5.0, "safety shells: skeleton on %s frozen (%d identical samples with new stamps)",
                            skeleton_sub_.getTopic().c_str(), skeleton_frozen_.repeats());
      return;
    }
    history_.push_back(s);
    while (history_.size() > 2 && (history_.back().stamp - history_.front().stamp).toSec() > 1.0) history_.pop_front();
    last_skeleton_ = s.stamp;
    if ((ros::Time::now() - s.stamp).toSec() > skeleton_timeout_) return;  // the timer publishes the envelope
    auto out = boost::make_shared<rossini_msgs::CapsuleArray>();
    out->header.stamp = s.stamp;
    out->header.frame_id = frame_;
    out->valid = true;
    toMsg(human_->update(s.p, s.v), rossini_msgs::Capsule::OWNER_HUMAN, *out);
    publishHuman(out);
  }

  void onVoxels(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    std::vector<Vec3> pts;
    pts.reserve(static_cast<std::size_t>(msg->width) * msg->height);
    try {
      sensor_msgs::PointCloud2ConstIterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z");
      for (; x != x.end(); ++x, ++y, ++z)
        if (std::isfinite(*x) && std::isfinite(*y) && std::isfinite(*z)) pts.emplace_back(*x, *y, *z);
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "safety shells: bad cloud on %s: %s", voxel_sub_.getTopic().c_str(), e.what());
      return;
    }
    if (msg->header.frame_id != frame_) {
      NODELET_ERROR_THROTTLE(5.0,
                             "safety shells: voxel cloud on %s in frame '%s', expected the cell frame '%s'; ignored",
                             voxel_sub_.getTopic().c_str(), msg->header.frame_id.c_str(), frame_.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    voxels_ = pts;
    voxel_stamp_ = msg->header.stamp;
    // Fuse with the skeleton measured closest to the cloud's time.
    const SkeletonSample* best = nullptr;
    for (const auto& s : history_)
      if (!best || std::abs((s.stamp - voxel_stamp_).toSec()) < std::abs((best->stamp - voxel_stamp_).toSec()))
        best = &s;
    if (best && std::abs((best->stamp - voxel_stamp_).toSec()) <= skeleton_timeout_)
      human_->fuseVoxels(pts, best->p, best->v);
  }

  /// rossini_ros::readJoints' rule: a malformed joint state of a robot makes this cycle's robot shells invalid,
  /// naming what is wrong; without velocities the shells grow from joint speeds of zero.
  void onJoints(const sensor_msgs::JointState::ConstPtr& msg) {
    bool any = false;
    std::string malformed;
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      const rossini_ros::JointReading joints = rossini_ros::readJoints(*msg, robots_[r].chain().jointNames());
      if (joints.status == rossini_ros::JointReading::Status::OtherRobot) continue;
      any = true;
      if (!joints.ok()) {
        malformed += robots_[r].name() + ": " + joints.error + "; ";
        continue;
      }
      robot_q_[r] = joints.q;
      robot_qdot_[r] = joints.q_dot.size() > 0 ? joints.q_dot : Eigen::VectorXd::Zero(joints.q.size());
      robot_seen_[r] = true;
    }
    if (!any) return;
    auto out = boost::make_shared<rossini_msgs::CapsuleArray>();
    out->header.stamp = msg->header.stamp;
    out->header.frame_id = frame_;
    out->valid = malformed.empty();
    out->reason = malformed;
    std::vector<Shell> all;
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      if (!robot_seen_[r]) {
        out->valid = false;
        out->reason += "no joint state of robot " + robots_[r].name() + "; ";
        continue;
      }
      try {
        const auto s = robots_[r].update(robot_q_[r], robot_qdot_[r]);
        all.insert(all.end(), s.begin(), s.end());
      } catch (const std::exception& e) {
        out->valid = false;
        out->reason += robots_[r].name() + ": " + e.what() + "; ";
      }
    }
    toMsg(all, rossini_msgs::Capsule::OWNER_ROBOT, *out);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      robot_health_.record(*out);
    }
    robot_pub_.publish(out);
    if (marker_pub_.getNumSubscribers() > 0) {
      auto m = boost::make_shared<visualization_msgs::MarkerArray>();
      *m = rossini_ros::capsuleMarkers(*out, "robot_shells", rossini_ros::Rgba{0.2f, 0.4f, 1.0f, 0.4f});
      marker_pub_.publish(m);
    }
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    if (now.isZero()) return;
    const double age = last_skeleton_.isZero() ? -1.0 : (now - last_skeleton_).toSec();
    const bool frozen = skeleton_frozen_.frozen();
    if (!frozen && age >= 0.0 && age <= skeleton_timeout_) return;  // fresh: onSkeleton publishes
    auto out = boost::make_shared<rossini_msgs::CapsuleArray>();
    out->header.stamp = now;
    out->header.frame_id = frame_;
    out->valid = false;
    char buf[200];
    if (frozen)
      std::snprintf(buf, sizeof buf,
                    "skeleton frozen: %d samples in a row with new stamps and identical joints (frozen_samples %d)",
                    skeleton_frozen_.repeats(), skeleton_frozen_.frozenAfter());
    else if (age < 0.0)
      std::snprintf(buf, sizeof buf, "no skeleton received on %s", skeleton_sub_.getTopic().c_str());
    else
      std::snprintf(buf, sizeof buf, "skeleton stale (%.3f s > %.3f s)", age, skeleton_timeout_);
    out->reason = buf;
    if (!frame_error_.empty()) out->reason += "; " + frame_error_;
    const double voxel_age = voxel_stamp_.isZero() ? -1.0 : (now - voxel_stamp_).toSec();
    if (voxel_age >= 0.0 && voxel_age <= voxel_timeout_) {
      out->reason += "; shells = envelope of the RS4 human voxels";
      toMsg(human_->staleEnvelope(voxels_, voxel_age), rossini_msgs::Capsule::OWNER_HUMAN, *out);
    } else {
      out->reason += "; no recent RS4 human voxels";
    }
    publishHuman(out);
  }

  /// /diagnostics: ERROR while the human or the robot shells published last are invalid (their reason), or none has
  /// been published; the counts of valid and invalid messages since the start.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    std::lock_guard<std::mutex> lock(mutex_);
    using diagnostic_msgs::DiagnosticStatus;
    std::string problem;
    for (const auto* h : {&human_health_, &robot_health_}) {
      stat.add(h->what + " shells valid / invalid", std::to_string(h->valid) + " / " + std::to_string(h->invalid));
      if (h->valid + h->invalid == 0)
        problem += (problem.empty() ? "" : "; ") + ("no " + h->what + " shells published yet");
      else if (!h->last_valid)
        problem += (problem.empty() ? "" : "; ") + (h->what + " shells invalid: " + h->last_reason);
    }
    if (problem.empty())
      stat.summary(DiagnosticStatus::OK, "human and robot shells valid");
    else
      stat.summary(DiagnosticStatus::ERROR, problem);
  }

  void publishHuman(const boost::shared_ptr<rossini_msgs::CapsuleArray>& out) {
    human_health_.record(*out);
    human_pub_.publish(out);
    if (marker_pub_.getNumSubscribers() > 0) {
      auto m = boost::make_shared<visualization_msgs::MarkerArray>();
      *m = rossini_ros::capsuleMarkers(*out, "human_shells", rossini_ros::Rgba{1.0f, 0.5f, 0.1f, 0.4f});
      marker_pub_.publish(m);
    }
  }

  /// What the diagnostics say about one output (under mutex_).
  struct OutputHealth {
    std::string what;
    std::uint64_t valid = 0, invalid = 0;
    bool last_valid = false;
    std::string last_reason;
    void record(const rossini_msgs::CapsuleArray& m) {
      ++(m.valid ? valid : invalid);
      last_valid = m.valid;
      last_reason = m.reason;
    }
  };

  std::mutex mutex_;
  OutputHealth human_health_{"human", 0, 0, false, ""}, robot_health_{"robot", 0, 0, false, ""};
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::WallTimer diagnostics_timer_;
  std::unique_ptr<HumanShells> human_;
  std::vector<RobotShells> robots_;
  std::vector<Eigen::VectorXd> robot_q_, robot_qdot_;
  std::vector<bool> robot_seen_;
  double skeleton_timeout_ = 0.1, voxel_timeout_ = 0.5, check_rate_ = 50.0;
  rossini_core::FrozenInputDetector skeleton_frozen_;
  std::string frame_error_;      ///< why the last skeleton was refused for its frame; empty when it was not
  std::string frame_ = "world";  ///< the cell frame: every input and output of the shells is in it
  std::vector<std::string> last_names_;
  std::vector<std::size_t> index_;
  std::deque<SkeletonSample> history_;
  ros::Time last_skeleton_, voxel_stamp_;
  std::vector<Vec3> voxels_;
  ros::Publisher human_pub_, robot_pub_, marker_pub_;
  ros::Subscriber skeleton_sub_, voxel_sub_, joint_sub_;
  ros::Timer timer_;
};

}  // namespace rossini_perception

PLUGINLIB_EXPORT_CLASS(rossini_perception::SafetyShellsNodelet, nodelet::Nodelet)
