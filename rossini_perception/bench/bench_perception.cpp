// bench_perception: timing of the perception cores (not a test; ./rossini bench runs it).
//  - shell update: HumanShells::update of the 12-capsule human (with the voxel enlargement of a fused
//    cloud) — it runs on every skeleton, 240 Hz; target <= 50 us.
//  - fuseVoxels of a 400-voxel cloud (24 Hz, per camera frame).
//  - robot shell update of the lab's UR10e with joint velocities (jacobian-based padding).
//  - one OE-DTW step against a 10 s reference sampled at 50 Hz (500 samples, 6 features), and against the longest
//    reference the compositions use (data/references/lab/task_1.txt); target <= 0.5 ms.
// Prints a markdown table (median and p99 of single-call times).
#include "rossini_perception/human_monitor.h"
#include "rossini_perception/oe_dtw.h"
#include "rossini_perception/safety_shells.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace rossini_perception;
using Clock = std::chrono::steady_clock;

struct Row {
  std::string name;
  double median_us, p99_us, target_us;
};

static Row timeIt(const std::string& name, int reps, double target_us, const std::function<void(int)>& f) {
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(reps));
  for (int i = 0; i < reps; ++i) {
    const auto a = Clock::now();
    f(i);
    const auto b = Clock::now();
    t.push_back(std::chrono::duration<double, std::micro>(b - a).count());
  }
  std::sort(t.begin(), t.end());
  return {name, t[t.size() / 2], t[static_cast<std::size_t>(0.99 * (t.size() - 1))], target_us};
}

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ROSSINI_DESCRIPTION_DIR;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  const auto model = rossini_core::loadHumanModel(dir + "/human/human.yaml");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vec3(0.0, -0.85, 0.0);
  const auto p0 = model.neutralPositions(pose);
  std::vector<Vec3> v0(p0.size(), Vec3(0.3, 0.1, 0.0));
  HumanShells human(model, HumanShells::Params{});
  // 400 voxel centres near the limbs (jittered capsule surface points) and 20 orphans in one cluster.
  std::vector<Vec3> voxels;
  const auto caps = model.capsulesAt(p0);
  for (int k = 0; k < 400; ++k) {
    const auto& c = caps[static_cast<std::size_t>(k) % caps.size()];
    const double t = (k % 7) / 6.0;
    Vec3 dir3(noise(rng), noise(rng), noise(rng));
    dir3.normalize();
    voxels.push_back(c.a + t * (c.b - c.a) + (c.radius + 0.03) * dir3);
  }
  for (int k = 0; k < 20; ++k) voxels.push_back(Vec3(0.8 + 0.02 * (k % 5), 0.3, 1.0 + 0.02 * (k / 5)));

  std::vector<Row> rows;
  std::vector<Vec3> p = p0;
  double sink = 0.0;
  human.fuseVoxels(voxels, p0, v0);
  rows.push_back(timeIt("human shell update (12 capsules + fused enlargement), 240 Hz", 20000, 50.0, [&](int i) {
    p[5].x() = p0[5].x() + 1e-6 * (i % 10);
    sink += human.update(p, v0)[0].capsule.radius;
  }));
  rows.push_back(timeIt("fuse 420 RS4 voxels with the skeleton (per cloud)", 2000, 0.0, [&](int) {
    human.fuseVoxels(voxels, p0, v0);
    sink += human.enlargement()[0];
  }));
  rows.push_back(
      timeIt("stale envelope of 420 voxels", 2000, 0.0, [&](int) { sink += human.staleEnvelope(voxels, 0.1).size(); }));

  const auto cell = rossini_core::loadCell(dir + "/cells/lab.yaml", dir);
  const auto& inst = cell.robot("arm");
  const auto robot_model = rossini_core::loadRobotModel(dir, inst.model);
  RobotShells robot("arm", robot_model.chain(), inst.base_pose.isometry(), RobotShells::Params{});
  Eigen::VectorXd qd = Eigen::VectorXd::Constant(inst.home.size(), 0.5);
  rows.push_back(timeIt("robot shell update (UR10e, jacobian padding)", 5000, 0.0,
                        [&](int) { sink += robot.update(inst.home, qd)[0].capsule.radius; }));

  Trajectory ref;
  ref.period = 0.02;
  ref.samples.resize(6, 500);
  for (int j = 0; j < 500; ++j)
    for (int f = 0; f < 6; ++f) ref.samples(f, j) = 0.1 * std::sin(0.05 * j * (f + 1) + f);
  OpenEndDtw dtw(ref);
  Eigen::VectorXd x(6);
  rows.push_back(
      timeIt("one OE-DTW step (10 s reference at 50 Hz = 500 samples, 6 features)", 20000, 500.0, [&](int i) {
        if (i % 1000 == 0) dtw.reset();
        for (int f = 0; f < 6; ++f) x[f] = ref.samples(f, (i % 1000) / 2) + noise(rng) * 0.1;
        dtw.step(x);
        sink += dtw.completion();
      }));
  // The longest reference the compositions use (lab task 1 and the work shift's T7-T9: t_H 25 s at 50 Hz).
  const TaskReference longest = loadTaskReference(std::string(PERCEPTION_DIR) + "/data/references/lab/task_1.txt");
  const Eigen::Index m = longest.trajectory.samples.cols();
  OpenEndDtw lab_dtw(longest.trajectory);
  rows.push_back(timeIt("one OE-DTW step against lab task 1's reference (" + std::to_string(m) + " samples, 25 s)",
                        20000, 500.0, [&](int i) {
                          const Eigen::Index j = static_cast<Eigen::Index>(i) % (2 * m);
                          if (j == 0) lab_dtw.reset();
                          for (int f = 0; f < 6; ++f) x[f] = longest.trajectory.samples(f, j / 2) + noise(rng) * 0.005;
                          lab_dtw.step(x);
                          sink += lab_dtw.completion();
                        }));

  std::printf("\n### bench_perception\n\n| operation | median [us] | p99 [us] | target [us] |\n|---|---:|---:|---:|\n");
  for (const auto& r : rows) {
    if (r.target_us > 0)
      std::printf("| %s | %.2f | %.2f | <= %.0f |\n", r.name.c_str(), r.median_us, r.p99_us, r.target_us);
    else
      std::printf("| %s | %.2f | %.2f | - |\n", r.name.c_str(), r.median_us, r.p99_us);
  }
  std::printf("\n(checksum %.3f)\n", sink);
  return 0;
}
