// RRT-Connect with FCL capsule checks: paths around a human standing in the way, verified densely, and
// clear reasons when planning cannot succeed.
#include "rossini_execution/joint_space_planner.h"

#include "lab_fixture.h"

#include <gtest/gtest.h>

using namespace rossini_execution;

using rossini_execution_test::Lab;

TEST(CollisionChecker, CellGoalsAreFreeAndAHumanOnTheToolCollides) {
  Lab lab;
  for (const auto& t : lab.cell.tasks)
    for (const auto& g : t.goals) {
      std::string why;
      EXPECT_TRUE(lab.checker.isValid(g, &why)) << "task " << t.task << ": " << why;
    }
  const Eigen::VectorXd q = lab.cell.task("4").goals.back();
  const rossini_core::Vec3 tool = lab.arm.base_pose.isometry() * lab.checker.chain().tipPose(q).translation();
  lab.checker.setHumanCapsules({{tool - rossini_core::Vec3(0, 0, 0.2), tool + rossini_core::Vec3(0, 0, 0.2), 0.06}});
  std::string why;
  EXPECT_FALSE(lab.checker.isValid(q, &why));
  EXPECT_NE(why.find("human"), std::string::npos) << why;
  EXPECT_LT(lab.checker.clearance(q), 0.0);
  Eigen::VectorXd bad = q;
  bad(0) = std::nan("");
  EXPECT_FALSE(lab.checker.isValid(bad));
}

TEST(JointSpacePlanner, PlansAroundAHumanInTheWay) {
  Lab lab;
  seedPlanner(42);
  const Eigen::VectorXd a = lab.cell.task("4").goals.back(), b = lab.cell.task("8").goals.back();
  // A human arm across the straight-line motion: put a capsule at the tool position halfway.
  const Eigen::VectorXd mid = (a + b) / 2;
  const rossini_core::Vec3 p = lab.arm.base_pose.isometry() * lab.checker.chain().tipPose(mid).translation();
  lab.checker.setHumanCapsules({{p - rossini_core::Vec3(0.25, 0, 0), p + rossini_core::Vec3(0.25, 0, 0), 0.06}});
  JointSpacePlanner planner(lab.checker, {2.0, 0.005, true});
  ASSERT_FALSE(planner.segmentValid(a, b)) << "the test human does not block the straight line";
  const PlanResult r = planner.plan(a, b);
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_GE(r.waypoints.size(), 2u);
  EXPECT_NEAR((r.waypoints.front() - a).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r.waypoints.back() - b).norm(), 0.0, 1e-6);
  for (std::size_t k = 1; k < r.waypoints.size(); ++k)
    EXPECT_TRUE(planner.segmentValid(r.waypoints[k - 1], r.waypoints[k])) << "segment " << k << " collides";
}

TEST(JointSpacePlanner, ReportsWhyItCannotPlan) {
  Lab lab;
  JointSpacePlanner planner(lab.checker, {0.2, 0.005, true});
  const Eigen::VectorXd a = lab.cell.task("4").goals.back(), b = lab.cell.task("8").goals.back();
  const rossini_core::Vec3 tool = lab.arm.base_pose.isometry() * lab.checker.chain().tipPose(b).translation();
  lab.checker.setHumanCapsules({{tool - rossini_core::Vec3(0, 0, 0.3), tool + rossini_core::Vec3(0, 0, 0.3), 0.15}});
  PlanResult r = planner.plan(a, b);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.reason.find("goal configuration is invalid"), std::string::npos) << r.reason;
  r = planner.plan(b, a);
  EXPECT_NE(r.reason.find("start configuration is invalid"), std::string::npos) << r.reason;
  r = planner.plan(Eigen::VectorXd::Zero(3), a);
  EXPECT_NE(r.reason.find("wrong number of joints"), std::string::npos) << r.reason;
}

namespace {
rossini_execution::KeepOutBox area(const rossini_core::CellDescription& cell, const std::string& id) {
  for (const auto& a : cell.areas)
    if (a.id == id) return {a.id, a.box};
  throw std::out_of_range("no area " + id);
}
}  // namespace

TEST(CollisionChecker, KeepOutAreasRejectConfigurationsThatEnterThem) {
  Lab lab;
  const Eigen::VectorXd place4 = lab.cell.task("4").goals.back(), place8 = lab.cell.task("8").goals.back();
  lab.checker.setKeepOut({area(lab.cell, "2")});
  std::string why;
  EXPECT_FALSE(lab.checker.isValid(place4, &why)) << "task 4 places in area 2";
  EXPECT_NE(why.find("enters area 2"), std::string::npos) << why;
  EXPECT_EQ(lab.checker.keepOutViolations(place4), std::vector<std::string>{"2"});
  EXPECT_TRUE(lab.checker.isValid(place8, &why)) << "task 8 is in area 3: " << why;
  EXPECT_TRUE(lab.checker.keepOutViolations(place8).empty());
  lab.checker.setKeepOut({});
  EXPECT_TRUE(lab.checker.isValid(place4, &why)) << why;
}

TEST(JointSpacePlanner, PathsKeepOutOfTheHumansArea) {
  Lab lab;
  seedPlanner(7);
  // From task 8's grasp (area 3, tool0 0.27 m above the bench) to the other side of the bench (shoulder pan
  // swung over), with area 2 kept out: the direct pan motion sweeps the wrist through area 2 (up to 0.5 m
  // above the bench); the plan must go over or around it.
  const Eigen::VectorXd a = lab.cell.task("8").goals.at(1);
  Eigen::VectorXd b = a;
  b(0) = -1.45;
  lab.checker.setKeepOut({area(lab.cell, "2")});
  std::string why;
  ASSERT_TRUE(lab.checker.isValid(a, &why)) << why;
  ASSERT_TRUE(lab.checker.isValid(b, &why)) << why;
  JointSpacePlanner planner(lab.checker, {2.0, 0.005, true});
  ASSERT_FALSE(planner.segmentValid(a, b)) << "the direct motion does not cross area 2: the test shows nothing";
  const PlanResult r = planner.plan(a, b);
  ASSERT_TRUE(r.success) << r.reason;
  for (std::size_t k = 1; k < r.waypoints.size(); ++k)
    for (int i = 0; i <= 100; ++i) {
      const Eigen::VectorXd q = r.waypoints[k - 1] + (r.waypoints[k] - r.waypoints[k - 1]) * (i / 100.0);
      EXPECT_TRUE(lab.checker.keepOutViolations(q).empty()) << "segment " << k << " enters area 2 at " << i << " %";
    }
}
