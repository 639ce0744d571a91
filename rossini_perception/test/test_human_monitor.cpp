// Area detection (isHA_i of eq. 4.2) exactly at the area boundaries, the hysteresis, reference files and
// the task-progress bookkeeping (start rule, t_res, task switches).
#include "rossini_perception/human_monitor.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

using namespace rossini_perception;
using rossini_core::Vec3;

namespace {
rossini_core::CellDescription labCell() {
  const std::string dir = ROSSINI_DESCRIPTION_DIR;
  return rossini_core::loadCell(dir + "/cells/lab.yaml", dir);
}
JointMap at(const std::string& joint, const Vec3& p) {
  JointMap j{{"pelvis", Vec3(0, -1.5, 1.0)},
             {"neck", Vec3(0, -1.5, 1.5)},
             {"l_wrist", Vec3(0, -1.5, 0.8)},
             {"r_wrist", Vec3(0, -1.5, 0.8)}};
  j[joint] = p;
  return j;
}
}  // namespace

TEST(AreaMonitor, ExactAtTheBoundaries) {
  const auto cell = labCell();
  const auto& box = cell.area("1").box;  // [-1.00, -0.42, 0.90] .. [-0.60, 0.05, 1.40]
  const Vec3 c = 0.5 * (box.min + box.max);
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      Vec3 on = c;
      on[axis] = side ? box.max[axis] : box.min[axis];
      Vec3 out = on;
      out[axis] = side ? std::nextafter(on[axis], 10.0) : std::nextafter(on[axis], -10.0);
      AreaMonitor m(cell.areas, AreaMonitor::Params{});
      EXPECT_TRUE(m.update(at("r_wrist", out)).empty()) << "axis " << axis << " side " << side;
      EXPECT_EQ(m.update(at("r_wrist", on)), std::vector<std::string>{"1"}) << "on the face, axis " << axis;
    }
  // Corners are inside, and every monitored point counts (l_wrist, neck, pelvis).
  for (const char* joint : {"l_wrist", "r_wrist", "neck", "pelvis"}) {
    AreaMonitor m(cell.areas, AreaMonitor::Params{});
    EXPECT_EQ(m.update(at(joint, box.min)), std::vector<std::string>{"1"}) << joint;
    AreaMonitor m2(cell.areas, AreaMonitor::Params{});
    EXPECT_EQ(m2.update(at(joint, box.max)), std::vector<std::string>{"1"}) << joint;
  }
  // A joint that is not monitored (the hand) does not occupy the area.
  AreaMonitor m(cell.areas, AreaMonitor::Params{});
  auto j = at("r_wrist", Vec3(0, -1.5, 0.8));
  j["r_hand"] = c;
  EXPECT_TRUE(m.update(j).empty());
}

TEST(AreaMonitor, HysteresisOnExit) {
  const auto cell = labCell();
  const auto& box = cell.area("2").box;  // x in [-0.30, 0.30]
  const Vec3 c = 0.5 * (box.min + box.max);
  AreaMonitor::Params p;
  p.exit_hysteresis = 0.02;
  AreaMonitor m(cell.areas, p);
  Vec3 q = c;
  q.x() = box.max.x() + 0.01;
  EXPECT_TRUE(m.update(at("l_wrist", q)).empty()) << "not entered: outside the closed box";
  q.x() = box.max.x();
  EXPECT_EQ(m.update(at("l_wrist", q)), std::vector<std::string>{"2"});
  q.x() = box.max.x() + 0.01;
  EXPECT_EQ(m.update(at("l_wrist", q)), std::vector<std::string>{"2"}) << "within the hysteresis";
  q.x() = box.max.x() + 0.02;
  EXPECT_EQ(m.update(at("l_wrist", q)), std::vector<std::string>{"2"}) << "exactly at the hysteresis: still inside";
  q.x() = box.max.x() + 0.0201;
  EXPECT_TRUE(m.update(at("l_wrist", q)).empty()) << "beyond the hysteresis: left";
  // Two areas at once (wrists in 1 and 3), reported in cell order.
  AreaMonitor m2(cell.areas, p);
  auto j = at("l_wrist", 0.5 * (cell.area("3").box.min + cell.area("3").box.max));
  j["r_wrist"] = 0.5 * (cell.area("1").box.min + cell.area("1").box.max);
  EXPECT_EQ(m2.update(j), (std::vector<std::string>{"1", "3"}));
  m2.reset();
  EXPECT_TRUE(m2.occupied().empty());
  p.exit_hysteresis = -1.0;
  EXPECT_THROW(AreaMonitor(cell.areas, p), std::invalid_argument);
}

TEST(WristFeatures, BodyFrameInvariant) {
  JointMap j{{"pelvis", Vec3(1, 2, 1)},
             {"l_shoulder", Vec3(1, 2.2, 1.4)},
             {"r_shoulder", Vec3(1, 1.8, 1.4)},
             {"l_wrist", Vec3(1.3, 2.1, 1.0)},
             {"r_wrist", Vec3(1.3, 1.9, 1.1)}};
  const auto f = wristFeatures(j);
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->isApprox((Eigen::VectorXd(6) << 0.3, 0.1, 0.0, 0.3, -0.1, 0.1).finished(), 1e-12));
  // The same posture turned by 90 deg and moved gives the same features.
  JointMap k;
  for (const auto& [n, p] : j) k[n] = Vec3(5 - (p.y() - 2), 3 + (p.x() - 1), p.z());
  EXPECT_TRUE(wristFeatures(k)->isApprox(*f, 1e-12));
  j.erase("pelvis");
  EXPECT_FALSE(wristFeatures(j));
}

TEST(TaskReference, RoundTripAndErrors) {
  TaskReference r;
  r.task = "7";
  r.area = "2";
  r.nominal_duration = 15;
  r.source = "test";
  r.trajectory.period = 0.02;
  r.trajectory.samples = Eigen::MatrixXd::Random(6, 20);
  const std::string path = ::testing::TempDir() + "/task_7.txt";
  saveTaskReference(r, path);
  const auto back = loadTaskReference(path);
  EXPECT_EQ(back.task, "7");
  EXPECT_EQ(back.area, "2");
  EXPECT_DOUBLE_EQ(back.nominal_duration, 15);
  EXPECT_TRUE(back.trajectory.samples.isApprox(r.trajectory.samples, 1e-4));
  std::ofstream(path, std::ios::app) << "1 2 3\n";
  try {
    loadTaskReference(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("task_7.txt:30: expected 6 values"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadTaskReferences("/nonexistent"), std::runtime_error);
}

TEST(TaskProgressEstimator, StartsInTheAreaAndReportsRemainingTime) {
  TaskReference r;
  r.task = "4";
  r.area = "2";
  r.nominal_duration = 10.0;
  r.trajectory.period = 0.1;
  r.trajectory.samples.resize(6, 100);
  for (int i = 0; i < 100; ++i) r.trajectory.samples.col(i).setConstant(0.01 * i);
  TaskProgressEstimator est({{"4", r}});
  EXPECT_TRUE(est.estimates().empty());
  est.setActiveTask("4", 1.0);
  ASSERT_EQ(est.estimates().size(), 1u);
  EXPECT_DOUBLE_EQ(est.estimates()[0].remaining_time, 10.0);
  // Posture whose features are all equal to v: l_wrist = pelvis + (v, v, v), r_wrist the same.
  const auto posture = [](double v) {
    return JointMap{{"pelvis", Vec3(0, 0, 1)},
                    {"l_shoulder", Vec3(0, 0.2, 1.4)},
                    {"r_shoulder", Vec3(0, -0.2, 1.4)},
                    {"l_wrist", Vec3(v, v, 1 + v)},
                    {"r_wrist", Vec3(v, v, 1 + v)}};
  };
  est.update(2.0, posture(0.0), {"1"});  // not in the task's area: not started
  EXPECT_FALSE(est.estimates()[0].started);
  for (int i = 0; i <= 50; ++i) est.update(3.0 + 0.1 * i, posture(0.01 * i), {"2"});
  const auto e = est.estimates()[0];
  EXPECT_TRUE(e.started && e.active);
  EXPECT_NEAR(e.elapsed, 5.0, 1e-9);
  EXPECT_NEAR(e.completion, 0.50, 0.02);
  EXPECT_DOUBLE_EQ(e.remaining_time, (1.0 - e.completion) * 10.0);
  // A step backwards in the motion does not decrease the completion.
  est.update(8.1, posture(0.0), {"2"});
  est.update(8.2, posture(0.0), {"2"});
  EXPECT_GE(est.estimates()[0].completion, e.completion);
  // Switching to "" finishes the task.
  est.setActiveTask("", 9.0);
  ASSERT_EQ(est.estimates().size(), 1u);
  EXPECT_FALSE(est.estimates()[0].active);
  EXPECT_EQ(est.estimates()[0].task, "4");
  // An unknown task is reported with t_H = 0 and completion 0.
  est.setActiveTask("99", 10.0);
  est.update(10.5, posture(0.0), {"2"});
  EXPECT_EQ(est.estimates()[0].task, "99");
  EXPECT_EQ(est.estimates()[0].completion, 0.0);
}
