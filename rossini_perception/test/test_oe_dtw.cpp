// OE-DTW (Tormene et al. 2009) on synthetic time-warped and slowed trajectories, and on the human
// simulator's work_at template against the stored references. Every case is seeded; the completion error
// |estimate - truth| is collected per 50 Hz step and its distribution (median, p95, max) printed.
#include "rossini_perception/human_monitor.h"
#include "rossini_perception/oe_dtw.h"

#ifdef HAVE_ROSSINI_SIM
#include <rossini_sim/human_simulator.h>
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace rossini_perception;

namespace {

/// A smooth, non-periodic 6-D curve [m] (incommensurate frequencies), tau in [0, T] [s].
Eigen::VectorXd curve(double tau) {
  Eigen::VectorXd v(6);
  for (int f = 0; f < 6; ++f)
    v[f] = 0.08 * std::sin(2.0 * M_PI * (0.11 + 0.07 * f) * tau + f) +
           0.04 * std::sin(2.0 * M_PI * (0.37 + 0.05 * f) * tau);
  return v;
}

struct ErrorStats {
  std::vector<double> e;
  void add(double x) { e.push_back(x); }
  double quantile(double q) {
    std::sort(e.begin(), e.end());
    return e.empty() ? 0.0 : e[static_cast<std::size_t>(q * (e.size() - 1))];
  }
  void print(const char* what) {
    std::printf("[ OE-DTW   ] %s: %zu estimates, error median %.4f, p95 %.4f, max %.4f\n", what, e.size(),
                quantile(0.5), quantile(0.95), quantile(1.0));
  }
};

}  // namespace

TEST(OpenEndDtw, ExactPrefixMatchesItself) {
  Trajectory ref;
  ref.period = 0.02;
  ref.samples.resize(6, 500);
  for (int j = 0; j < 500; ++j) ref.samples.col(j) = curve(j * 0.02);
  OpenEndDtw dtw(ref);
  EXPECT_EQ(dtw.completion(), 0.0);
  for (int i = 0; i < 500; ++i) {
    dtw.step(ref.samples.col(i));
    ASSERT_EQ(dtw.matchIndex(), static_cast<std::size_t>(i));
  }
  EXPECT_DOUBLE_EQ(dtw.completion(), 1.0);
  EXPECT_NEAR(dtw.cost(), 0.0, 1e-12);
  EXPECT_THROW(dtw.step(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(OpenEndDtw(Trajectory{}), std::invalid_argument);
}

TEST(OpenEndDtw, TimeWarpedAndSlowedWithin5Percent) {
  const double T = 10.0, period = 0.02;
  Trajectory ref;
  ref.period = period;
  const int m = static_cast<int>(T / period) + 1;
  ref.samples.resize(6, m);
  for (int j = 0; j < m; ++j) ref.samples.col(j) = curve(j * period);
  ErrorStats all;
  // slowdown s: the human takes s T; warp a: tau(t) = t / s + a sin(2 pi t / (s T)) (monotone for a < T / (2 pi)).
  for (double s : {0.8, 1.0, 1.25, 1.5, 2.0})
    for (double a : {0.0, 0.4, -0.4})
      for (unsigned seed : {1u, 2u, 3u}) {
        std::mt19937 rng(seed);
        std::normal_distribution<double> noise(0.0,
                                               0.005 / std::sqrt(4.8));  // human_sim noise averaged over a 50 Hz bin
        OpenEndDtw dtw(ref);
        ErrorStats one;
        for (int i = 0;; ++i) {
          const double t = i * period;
          const double tau = t / s + a * std::sin(2.0 * M_PI * t / (s * T));
          if (tau > T) break;
          Eigen::VectorXd x = curve(tau);
          for (int f = 0; f < 6; ++f) x[f] += noise(rng);
          dtw.step(x);
          const double err = std::abs(dtw.completion() - tau / T);
          one.add(err);
          all.add(err);
        }
        EXPECT_LE(one.quantile(1.0), 0.05) << "slowdown " << s << " warp " << a << " seed " << seed;
      }
  all.print("synthetic, slowdown 0.8-2.0, warp +-0.4 s, 3 seeds");
  EXPECT_LE(all.quantile(1.0), 0.05);
}

TEST(TaskReferences, StoredLabReferencesLoad) {
  const auto refs = loadTaskReferences(std::string(PERCEPTION_DIR) + "/data/references/lab");
  ASSERT_EQ(refs.size(), 9u);
  EXPECT_DOUBLE_EQ(refs.at("1").nominal_duration, 25.0);
  EXPECT_EQ(refs.at("4").area, "2");
  EXPECT_DOUBLE_EQ(refs.at("8").trajectory.period, 0.02);
  EXPECT_GT(refs.at("8").trajectory.size(), 450u);  // 10 s at 50 Hz from the first sample in the area
  EXPECT_LE(refs.at("8").trajectory.size(), 501u);
}

#ifdef HAVE_ROSSINI_SIM
// The simulated human does lab tasks 1 (area 1, t_H 25 s), 4 (area 2, 15 s) and 8 (area 3, 10 s) with the task's
// own wrist path (rossini_sim::TaskMotion at human_sim's amplitude), slower or faster than t_H and varied per
// execution as human_sim varies it (stroke speeds and amplitude +-25 %, up to two stops), with human_sim's 5 mm
// tracking noise at 240 Hz. TaskProgressEstimator (OE-DTW against data/references/lab) is compared with the path's true
// progress (HumanSimulator::taskProgress) every 5th sample after the first 0.5 s. Measured (27 cases, 22 749
// estimates): error median 0.028, p95 0.104, max 0.207; the worst cases are executions with stops, where the
// alignment runs ahead along the slow end of a stroke. Bounds: per case p95 <= 0.17 and max <= 0.25, overall
// median <= 0.035.
TEST(TaskProgressEstimator, SimulatedWorkerAgainstStoredReference) {
  const std::string dir = ROSSINI_DESCRIPTION_DIR;
  const auto cell = rossini_core::loadCell(dir + "/cells/lab.yaml", dir);
  const auto model = rossini_core::loadHumanModel(dir + "/human/human.yaml");
  std::map<std::string, rossini_core::Aabb> boxes;
  for (const auto& a : cell.areas) boxes[a.id] = a.box;
  const auto refs = loadTaskReferences(std::string(PERCEPTION_DIR) + "/data/references/lab");
  ErrorStats all;
  for (const std::string task : {"1", "4", "8"})
    for (double slowdown : {0.85, 1.0, 1.4})
      for (unsigned seed : {1u, 2u, 3u}) {
        TaskProgressEstimator est(refs);
        AreaMonitor areas(cell.areas, AreaMonitor::Params{});
        const auto& goals = cell.task(task);
        const rossini_core::Aabb& box = boxes.at(goals.area);
        const rossini_core::Vec3 centre = 0.5 * (box.min + box.max);
        rossini_sim::HumanScript script;
        script.start_position = rossini_core::Vec3(goals.human_location.x(), goals.human_location.y(), 0.0);
        script.start_yaw = std::atan2(centre.y() - script.start_position.y(), centre.x() - script.start_position.x());
        rossini_sim::HumanSegment w;
        w.type = rossini_sim::HumanSegment::Type::WorkAt;
        w.area = goals.area;
        w.duration = refs.at(task).nominal_duration * slowdown;
        w.motion.task = task;
        w.motion.amplitude = 0.12;
        w.motion.variation.speed = 0.25;
        w.motion.variation.amplitude = 0.25;
        w.motion.variation.pauses = 2;
        w.motion.variation.seed = seed;
        script.segments.push_back(w);
        rossini_sim::HumanSimulator sim(model, script, boxes);
        std::mt19937 rng(seed);
        std::normal_distribution<double> noise(0.0, 0.005);
        est.setActiveTask(task, 0.0);
        const double dt = 1.0 / 240.0;
        ErrorStats one;
        for (long k = 0; !sim.finished(); ++k) {
          const double t = k * dt;
          JointMap joints;
          const auto p = sim.jointPositions();
          for (std::size_t j = 0; j < p.size(); ++j)
            joints[model.joints[j]] = p[j] + rossini_core::Vec3(noise(rng), noise(rng), noise(rng));
          est.update(t, joints, areas.update(joints));
          const auto truth = sim.taskProgress();
          if (k % 5 == 0 && t > 0.5 && truth) {  // skip the first 0.5 s (the wrists reach the area)
            const double c = est.estimates().at(0).completion;
            const double err = std::abs(c - *truth);
            one.add(err);
            all.add(err);
            ASSERT_NEAR(est.estimates().at(0).remaining_time, (1.0 - c) * refs.at(task).nominal_duration, 1e-9);
          }
          sim.step(dt, [](const std::string&) { return std::optional<rossini_core::Vec3>(); });
        }
        char what[96];
        std::snprintf(what, sizeof what, "task %s, slowdown %.2f, variation seed %u", task.c_str(), slowdown, seed);
        one.print(what);
        EXPECT_LE(one.quantile(0.95), 0.17) << what;
        EXPECT_LE(one.quantile(1.0), 0.25) << what;
      }
  all.print("simulated worker vs stored reference, all cases");
  EXPECT_LE(all.quantile(0.5), 0.035);
}
#endif
