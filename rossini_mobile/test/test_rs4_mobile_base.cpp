// RS4 on the mobile manipulator (issue 18 item 3, issue 17 item 3: the base in the depth cameras and in the
// capsules): the MiR100 + UR10e of cells/mobile_cbf.yaml drives the transport's goals (home, the pick table, the
// place table) under the cell's six simulated depth cameras, in lock step without ROS. The cameras draw the base
// where it is; RS4 explains its voxels by the robot's capsules (no human voxel, no "possibly human" shadow, no stop)
// while it drives; with the operator standing at the pick table he is seen on every frame in which he is within 2 m
// of the robot, and d_min never exceeds the true distance by more than RS4's quantisation margin.
#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_rs4/separation_monitor.h>
#include <rossini_sim/depth_camera_simulator.h>
#include <rossini_sim/human_simulator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

using rossini_core::Capsule;
using rossini_core::Vec3;

const std::string kDescriptionDir = ROSSINI_DESCRIPTION_DIR;
constexpr double kFramePeriod = 1.0 / 24.0;  ///< [s] the cell's cameras
constexpr double kNear = 2.0;                ///< [m] frames with the true operator this close are counted
constexpr double kBaseSpeed = 0.5;           ///< [m/s, rad/s] base and joint speeds of the drive (the thesis' walk)

struct MobileCell {
  rossini_core::CellDescription cell =
      rossini_core::loadCell(kDescriptionDir + "/cells/mobile_cbf.yaml", kDescriptionDir);
  const rossini_core::RobotInstance& arm = cell.robot("arm");
  rossini_core::RobotModel model = rossini_core::loadRobotModel(kDescriptionDir, arm.model);
  rossini_core::KinematicChain chain = model.chain();
  std::vector<rossini_sim::DepthCameraSimulator> cameras;
  MobileCell() {
    for (const auto& spec : cell.cameras)
      cameras.emplace_back(rossini_sim::DepthCameraConfig::fromSpec(spec), cell.static_geometry);
  }
  rossini_rs4::MonitorParams monitorParams() const {
    rossini_rs4::MonitorParams mp;
    mp.bounds = cell.bounds;
    for (const auto& spec : cell.cameras) mp.max_range = std::max(mp.max_range, spec.max_range);
    mp.frozen_frames = 0;  // noise-free cameras repeat the empty cell's frames exactly
    return mp;
  }
  /// The robot's unpadded capsules in `world` at q.
  std::vector<Capsule> robotCapsules(const Eigen::VectorXd& q) const {
    std::vector<Capsule> out;
    const Eigen::Isometry3d base = arm.base_pose.isometry();
    for (const auto& c : chain.capsules(q)) out.push_back({base * c.a, base * c.b, c.radius});
    return out;
  }
  /// The transport's configurations: home, then every goal of the cell's tasks in order.
  std::vector<Eigen::VectorXd> waypoints() const {
    std::vector<Eigen::VectorXd> w{arm.home};
    for (const auto& task : cell.tasks) w.insert(w.end(), task.goals.begin(), task.goals.end());
    return w;
  }
};

/// Position along the straight joint-space segments through `points`, every joint at most kBaseSpeed; the total
/// duration in `*duration`.
class Drive {
 public:
  explicit Drive(std::vector<Eigen::VectorXd> points) : points_(std::move(points)) {
    for (std::size_t i = 0; i + 1 < points_.size(); ++i)
      durations_.push_back(std::max(0.1, (points_[i + 1] - points_[i]).cwiseAbs().maxCoeff() / kBaseSpeed));
  }
  double duration() const {
    double d = 0.0;
    for (double s : durations_) d += s;
    return d;
  }
  Eigen::VectorXd at(double t) const {
    for (std::size_t i = 0; i < durations_.size(); ++i) {
      if (t <= durations_[i]) return points_[i] + (points_[i + 1] - points_[i]) * (t / durations_[i]);
      t -= durations_[i];
    }
    return points_.back();
  }

 private:
  std::vector<Eigen::VectorXd> points_;
  std::vector<double> durations_;
};

/// Robot-labelled voxels of the last update that lie on the base: below 0.4 m and within 0.6 m of its x, y.
int baseVoxels(const rossini_rs4::SeparationMonitor& rs4, const Eigen::VectorXd& q) {
  int n = 0;
  for (const auto& v : rs4.labelledVoxels())
    if (v.label == rossini_rs4::VoxelLabel::Robot && v.centre.z() < 0.4f &&
        std::hypot(v.centre.x() - q[0], v.centre.y() - q[1]) < 0.6)
      ++n;
  return n;
}

}  // namespace

TEST(Rs4MobileBase, TheDrivingBaseIsRobotAndTheOperatorIsSeen) {
  MobileCell m;
  ASSERT_EQ(m.cell.cameras.size(), 6u);
  const Drive drive(m.waypoints());
  const rossini_core::HumanModel human_model = rossini_core::loadHumanModel(kDescriptionDir + "/human/human.yaml");
  const double margin = std::sqrt(3.0) * m.monitorParams().resolution;  // what the RS4 rows subtract

  for (const bool with_operator : {false, true}) {
    SCOPED_TRACE(with_operator ? "with the operator" : "nobody in the cell");
    rossini_rs4::SeparationMonitor rs4(m.monitorParams());
    // The operator walks in from the cell's north wall, past the pick table's east end, to beside the load's end
    // (near task 1's human_location) and stays there while the robot picks and drives off to the place table.
    rossini_sim::HumanScript script;
    script.start_position = Vec3(4.2, 3.0, 0.0);
    script.start_yaw = -M_PI / 2;
    rossini_sim::HumanSegment walk;
    walk.type = rossini_sim::HumanSegment::Type::WalkTo;
    walk.point = Vec3(4.0, 1.3, 0.0);
    walk.speed = 0.8;
    rossini_sim::HumanSegment stand;
    stand.type = rossini_sim::HumanSegment::Type::Stand;
    stand.duration = 1e9;
    script.segments = {walk, stand};
    rossini_sim::HumanSimulator human(human_model, script, {});
    const auto no_links = [](const std::string&) { return std::optional<Vec3>(); };

    double t = 0.0;
    Eigen::VectorXd q = m.arm.home;
    auto frame = [&](const std::vector<Capsule>& people) {
      const std::vector<Capsule> robot = m.robotCapsules(q);
      std::vector<Capsule> all = robot;
      all.insert(all.end(), people.begin(), people.end());
      std::vector<rossini_rs4::CameraCloud> clouds;
      for (std::size_t c = 0; c < m.cameras.size(); ++c) {
        m.cameras[c].setCapsules(all);
        clouds.push_back(
            {m.cell.cameras[c].name, m.cameras[c].config().optical_pose.translation(), t, m.cameras[c].renderWorld()});
      }
      return rs4.update(clouds, robot, t);
    };
    for (int i = 0; i < m.monitorParams().background_frames; ++i, t += kFramePeriod) frame({});
    ASSERT_TRUE(rs4.backgroundReady());

    long frames = 0, flagged = 0, near = 0, seen = 0, base_unseen = 0;
    double worst_over = -1e9;
    std::string first_flag, first_miss;
    const double start = t;
    while (t - start <= drive.duration() + 1.0) {
      q = drive.at(t - start);
      std::vector<Capsule> people;
      if (with_operator) {
        human.step(kFramePeriod, no_links);
        people = human.capsules();
      }
      const rossini_rs4::SeparationResult& r = frame(people);
      ++frames;
      if (baseVoxels(rs4, q) == 0) ++base_unseen;
      char line[240];
      if (!with_operator) {
        if (!r.valid || r.stop || r.human_voxels > 0) {
          std::snprintf(line, sizeof line, "t %.2f s, base at (%.2f, %.2f): valid %d, stop %d, %u human voxels, %s",
                        t - start, q[0], q[1], r.valid, r.stop, r.human_voxels, r.reason.c_str());
          if (flagged++ == 0) first_flag = line;
        }
      } else {
        const double d = std::max(0.0, rossini_core::minimumDistance(m.robotCapsules(q), people).closest.distance);
        if (d <= kNear) {
          ++near;
          if (r.valid && std::isfinite(r.min_distance)) {
            ++seen;
            worst_over = std::max(worst_over, r.min_distance - d);
          } else if (first_miss.empty()) {
            std::snprintf(line, sizeof line, "t %.2f s: true distance %.3f m, valid %d, %s", t - start, d, r.valid,
                          r.reason.c_str());
            first_miss = line;
          }
        }
      }
      t += kFramePeriod;
    }
    std::printf("[rs4_mobile_base] %s: %ld frames over %.1f s of driving, %ld without a robot voxel on the base; %s\n",
                with_operator ? "operator" : "no human", frames, drive.duration(), base_unseen,
                with_operator
                    ? ("operator within 2 m on " + std::to_string(near) + ", seen on " + std::to_string(seen) +
                       ", largest over-estimate of d_min " + std::to_string(worst_over) + " m")
                          .c_str()
                    : (std::to_string(flagged) + " with a human voxel, a stop or invalid").c_str());
    EXPECT_EQ(base_unseen, 0) << "the cameras must draw the base wherever it drives";
    if (!with_operator) {
      EXPECT_EQ(flagged, 0) << first_flag;
    } else {
      ASSERT_GT(near, 50) << "the operator was hardly near the robot: the test does not test detection";
      EXPECT_GE(static_cast<double>(seen), 0.995 * static_cast<double>(near)) << first_miss;
      EXPECT_LE(worst_over, margin);
    }
  }
}
