/// bench_sim: timing of the simulator cores (not a test). Prints, for the lab cell, the depth camera
/// simulator's time per 320x240 frame (median, p99 over the frames) for the first two cameras with the
/// robot at home and a human standing at a task location, and the cost of one robot simulator step.
/// Usage: bench_sim [cell_file] [frames]
#include "rossini_sim/depth_camera_simulator.h"
#include "rossini_sim/human_simulator.h"
#include "rossini_sim/robot_simulator.h"

#include <rossini_core/description.h>
#include <rossini_core/statistics.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

using rossini_core::percentile;

}  // namespace

int main(int argc, char** argv) {
  const std::string description_dir = ROSSINI_DESCRIPTION_DIR;
  const std::string cell_file = argc > 1 ? argv[1] : description_dir + "/cells/lab.yaml";
  const int frames = argc > 2 ? std::atoi(argv[2]) : 200;
  try {
    const rossini_core::CellDescription cell = rossini_core::loadCell(cell_file, description_dir);
    const rossini_core::RobotInstance& robot = cell.robots.front();
    const rossini_core::RobotModel model = rossini_core::loadRobotModel(description_dir, robot.model);
    const rossini_core::KinematicChain chain = model.chain();

    std::vector<rossini_core::Capsule> scene;
    for (const auto& c : chain.capsules(robot.home))
      scene.push_back({robot.base_pose.isometry() * c.a, robot.base_pose.isometry() * c.b, c.radius});
    const rossini_core::HumanModel human = rossini_core::loadHumanModel(description_dir + "/human/human.yaml");
    Eigen::Isometry3d human_pose = Eigen::Isometry3d::Identity();
    if (!cell.tasks.empty()) human_pose.translation() = cell.tasks.front().human_location;
    human_pose.linear() = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (const auto& c : human.capsulesAt(human.neutralPositions(human_pose))) scene.push_back(c);

    std::printf("cell %s (%s), %zu static primitives, %zu capsules, %d frames\n\n", cell.name.c_str(),
                cell_file.c_str(), cell.static_geometry.size(), scene.size(), frames);
    std::printf("| %-34s | %10s | %10s | %12s |\n", "measurement", "median", "p99", "valid points");
    std::printf("|%s|%s|%s|%s|\n", std::string(36, '-').c_str(), std::string(12, '-').c_str(),
                std::string(12, '-').c_str(), std::string(14, '-').c_str());
    for (std::size_t k = 0; k < std::min<std::size_t>(2, cell.cameras.size()); ++k) {
      rossini_sim::DepthCameraConfig config = rossini_sim::DepthCameraConfig::fromSpec(cell.cameras[k]);
      config.width = 320;
      config.height = 240;
      config.noise_stddev = 0.005;
      rossini_sim::DepthCameraSimulator camera(config, cell.static_geometry);
      std::vector<float> cloud(static_cast<std::size_t>(config.width * config.height) * 4);
      std::vector<double> ms;
      for (int f = 0; f < frames; ++f) {
        const auto t0 = Clock::now();
        camera.setCapsules(scene);
        camera.render(reinterpret_cast<std::uint8_t*>(cloud.data()), 16);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
      std::size_t valid = 0;
      for (std::size_t i = 0; i < cloud.size(); i += 4) valid += std::isfinite(cloud[i + 2]) ? 1 : 0;
      std::printf("| %-34s | %7.3f ms | %7.3f ms | %12zu |\n", ("camera " + cell.cameras[k].name + " 320x240").c_str(),
                  percentile(ms, 0.5), percentile(ms, 0.99), valid);
    }

    rossini_sim::RobotSimulator sim(rossini_sim::RobotSimulatorConfig::fromModel(model, chain, 500.0, 25), robot.home);
    const std::vector<double> command(sim.dof(), 0.3);
    const int steps = 200000;
    std::vector<double> us;
    for (int batch = 0; batch < 20; ++batch) {
      const auto t0 = Clock::now();
      for (int i = 0; i < steps / 20; ++i) {
        if (i % 10 == 0) sim.commandVelocity(command);
        sim.step();
      }
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / (steps / 20));
    }
    std::printf("| %-34s | %7.3f us | %7.3f us | %12s |\n", ("robot step " + model.model + " at 500 Hz").c_str(),
                percentile(us, 0.5), percentile(us, 0.99), "-");
    std::vector<double> caps_us;
    std::size_t capsule_count = 0;
    for (int i = 0; i < 2000; ++i) {
      const auto t0 = Clock::now();
      capsule_count = chain.capsules(sim.position()).size();
      caps_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    std::printf("| %-34s | %7.3f us | %7.3f us | %9zu cap |\n", "robot link capsules (FK)", percentile(caps_us, 0.5),
                percentile(caps_us, 0.99), capsule_count);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
