/// bench_rs4: timing of the RS4 core (not a test). Lab cell, UR10e at home, a human at task 1's location,
/// the first two cameras at 320x240 with the simulator's default depth noise, 5 cm voxels. Prints a markdown
/// table: full SeparationMonitor::update (both clouds) median / p99 and the map's memory; in the same run the
/// baseline, plain octomap::OcTree::insertPointCloud of the same clouds (into one persistent tree, as
/// octomap_server does). Usage: bench_rs4 [frames]
#include "rossini_rs4/separation_monitor.h"

#include <rossini_core/description.h>
#include <rossini_core/statistics.h>
#include <rossini_sim/depth_camera_simulator.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

using rossini_core::percentile;

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 200;
  const std::string description_dir = ROSSINI_DESCRIPTION_DIR;
  const std::string cell_file = description_dir + "/cells/lab.yaml";
  try {
    const rossini_core::CellDescription cell = rossini_core::loadCell(cell_file, description_dir);
    const rossini_core::RobotInstance& robot = cell.robots.front();
    const rossini_core::KinematicChain chain = rossini_core::loadRobotModel(description_dir, robot.model).chain();
    std::vector<rossini_core::Capsule> robot_caps;
    for (const auto& c : chain.capsules(robot.home))
      robot_caps.push_back({robot.base_pose.isometry() * c.a, robot.base_pose.isometry() * c.b, c.radius});
    const rossini_core::HumanModel human = rossini_core::loadHumanModel(description_dir + "/human/human.yaml");
    Eigen::Isometry3d human_pose = Eigen::Isometry3d::Identity();
    human_pose.translation() = cell.tasks.front().human_location;
    human_pose.linear() = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const std::vector<rossini_core::Capsule> human_caps = human.capsulesAt(human.neutralPositions(human_pose));

    std::vector<rossini_sim::DepthCameraSimulator> cams;
    for (std::size_t k = 0; k < 2; ++k) {
      rossini_sim::DepthCameraConfig config = rossini_sim::DepthCameraConfig::fromSpec(cell.cameras[k]);
      config.width = 320;
      config.height = 240;
      config.noise_stddev = 0.002;  // rossini_sim/config/depth_camera.yaml
      config.noise_quadratic = 0.0025;
      config.seed = static_cast<std::uint32_t>(k + 1);
      cams.emplace_back(config, cell.static_geometry);
    }
    const auto renderPair = [&](bool with_human, double stamp) {
      std::vector<rossini_rs4::CameraCloud> out;
      for (std::size_t k = 0; k < cams.size(); ++k) {
        cams[k].setCapsules(robot_caps);
        if (with_human)
          for (const auto& c : human_caps) cams[k].addCapsule(c);
        std::vector<float> raw(static_cast<std::size_t>(cams[k].width() * cams[k].height()) * 3);
        cams[k].render(reinterpret_cast<std::uint8_t*>(raw.data()), 3 * sizeof(float));
        rossini_rs4::CameraCloud c;
        c.camera = cell.cameras[k].name;
        const Eigen::Isometry3d& pose = cams[k].config().optical_pose;
        c.origin = pose.translation();
        c.stamp = stamp;
        for (std::size_t i = 0; i + 2 < raw.size(); i += 3)
          c.points.push_back((pose * Eigen::Vector3d(raw[i], raw[i + 1], raw[i + 2])).cast<float>());
        out.push_back(std::move(c));
      }
      return out;
    };

    rossini_rs4::MonitorParams p;
    p.bounds = cell.bounds;
    p.max_range = cell.cameras.front().max_range;
    rossini_rs4::SeparationMonitor monitor(p);
    double t = 0.0;
    for (int i = 0; i < p.background_frames; ++i, t += 1.0 / 24.0) monitor.update(renderPair(false, t), robot_caps, t);
    constexpr int kDistinct = 20;
    std::vector<std::vector<rossini_rs4::CameraCloud>> data;
    for (int i = 0; i < kDistinct; ++i) data.push_back(renderPair(true, 0.0));

    std::vector<double> update_ms;
    rossini_rs4::SeparationResult last;
    for (int i = 0; i < frames; ++i, t += 1.0 / 24.0) {
      auto& clouds = data[static_cast<std::size_t>(i % kDistinct)];
      for (auto& c : clouds) c.stamp = t;
      const auto a = Clock::now();
      last = monitor.update(clouds, robot_caps, t);
      update_ms.push_back(ms(a, Clock::now()));
    }

    // Baseline: plain insertPointCloud (ray casting every point, no discretization) of the same clouds.
    const auto baseline = [&](bool discretize, int reps, std::size_t& memory) {
      octomap::OcTree tree(p.resolution);
      std::vector<double> times;
      for (int i = 0; i < reps; ++i) {
        const auto& clouds = data[static_cast<std::size_t>(i % kDistinct)];
        const auto a = Clock::now();
        for (const auto& c : clouds) {
          octomap::Pointcloud pc;
          pc.reserve(c.points.size());
          for (const auto& q : c.points)
            if (q.allFinite()) pc.push_back(q.x(), q.y(), q.z());
          tree.insertPointCloud(pc, octomap::point3d(c.origin.x(), c.origin.y(), c.origin.z()), p.max_range, false,
                                discretize);
        }
        times.push_back(ms(a, Clock::now()));
      }
      memory = tree.memoryUsage();
      return times;
    };
    const int reps = std::max(5, frames / 10);
    std::size_t plain_mem = 0, disc_mem = 0;
    const std::vector<double> plain = baseline(false, reps, plain_mem);
    const std::vector<double> disc = baseline(true, reps, disc_mem);

    std::size_t valid_points = 0;
    for (const auto& c : data.front())
      for (const auto& q : c.points) valid_points += q.allFinite();
    const Eigen::Vector3i g = monitor.gridSize();
    std::printf(
        "lab cell, cameras %s + %s (320x240, %zu valid points per pair), %.2f m voxels (%dx%dx%d grid), "
        "%d frames (%d for the baselines)\n",
        cell.cameras[0].name.c_str(), cell.cameras[1].name.c_str(), valid_points, p.resolution, g.x(), g.y(), g.z(),
        frames, reps);
    std::printf(
        "last update: valid %d, stop %d, d_min %.3f m, voxels occupied %u occluded %u human %u robot %u; "
        "memory: OcTree %.3f MB + dense grids %.3f MB\n\n",
        last.valid, last.stop, last.min_distance, last.occupied_voxels, last.occluded_voxels, last.human_voxels,
        last.robot_voxels, monitor.octree().memoryUsage() / 1e6,
        (monitor.memoryUsage() - monitor.octree().memoryUsage()) / 1e6);
    std::printf("| %-58s | %10s | %10s | %12s |\n", "two clouds, 5 cm voxels", "median ms", "p99 ms", "memory");
    std::printf("|%s|%s|%s|%s|\n", std::string(60, '-').c_str(), std::string(12, '-').c_str(),
                std::string(12, '-').c_str(), std::string(14, '-').c_str());
    std::printf("| %-58s | %10.2f | %10.2f | %9.2f MB |\n", "SeparationMonitor::update (fuse, label, cluster, d_min)",
                percentile(update_ms, 0.5), percentile(update_ms, 0.99), monitor.memoryUsage() / 1e6);
    std::printf("| %-58s | %10.2f | %10.2f | %9.2f MB |\n", "baseline: OcTree::insertPointCloud (plain)",
                percentile(plain, 0.5), percentile(plain, 0.99), plain_mem / 1e6);
    std::printf("| %-58s | %10.2f | %10.2f | %9.2f MB |\n", "reference: OcTree::insertPointCloud (discretize=true)",
                percentile(disc, 0.5), percentile(disc, 0.99), disc_mem / 1e6);
    std::printf("\nspeed-up over the plain baseline (median): %.1fx\n",
                percentile(plain, 0.5) / percentile(update_ms, 0.5));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_rs4: %s\n", e.what());
    return 1;
  }
  return 0;
}
