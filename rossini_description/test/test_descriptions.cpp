// Every robot model, the human model and every cell of rossini_description load and validate; every URDF
// passes check_urdf; every chain's jacobians match finite differences.
#include "rossini_core/description.h"

#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <set>

namespace fs = std::filesystem;
using rossini_core::Vec3;

namespace {

const std::string kDir = ROSSINI_DESCRIPTION_DIR;

std::vector<std::string> stems(const std::string& sub, const std::string& ext) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(kDir) / sub))
    if (e.path().extension() == ext) out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(RobotModels, TheSixModelsExist) {
  const std::set<std::string> expected{"ur10e", "prbt", "panda", "cr35ia", "mir100_ur10e", "mpo500_ur10e"};
  const auto names = rossini_core::robotModelNames(kDir);
  for (const auto& e : expected) EXPECT_TRUE(std::count(names.begin(), names.end(), e)) << e << " is missing";
  // One metadata file per URDF and vice versa.
  EXPECT_EQ(stems("urdf", ".urdf"), names);
}

TEST(RobotModels, CheckUrdfPasses) {
  for (const auto& urdf : stems("urdf", ".urdf")) {
    const std::string cmd = std::string(CHECK_URDF) + " " + kDir + "/urdf/" + urdf + ".urdf > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "check_urdf failed on " << urdf << ".urdf";
  }
}

TEST(RobotModels, LoadWithLimitsAndCapsules) {
  for (const auto& name : rossini_core::robotModelNames(kDir)) {
    SCOPED_TRACE(name);
    const auto model = rossini_core::loadRobotModel(kDir, name);
    const auto chain = model.chain();
    const std::size_t expected_dof = name == "panda" ? 7 : (model.kind == rossini_core::RobotKind::Arm ? 6 : 9);
    EXPECT_EQ(chain.dof(), expected_dof);
    EXPECT_TRUE(chain.withinLimits(model.home));
    EXPECT_TRUE((chain.velocityLimits().array() > 0).all());
    EXPECT_TRUE((model.accelerationLimits().array() > 0).all());
    EXPECT_FALSE(model.sources.empty()) << "cite the public source of the parameters";
    // Every moving link of an arm is covered by a capsule (eq. 3.17 needs a control point per link).
    std::set<std::size_t> covered;
    for (const auto& c : chain.linkCapsules()) {
      covered.insert(c.segment);
      EXPECT_GT(c.radius, 0.0) << "link " << c.link;
    }
    EXPECT_GE(covered.size(), 6u);
    if (model.kind != rossini_core::RobotKind::Arm) {
      EXPECT_TRUE(model.base.has_value());
    }
  }
}

TEST(RobotModels, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(11);
  for (const auto& name : rossini_core::robotModelNames(kDir)) {
    SCOPED_TRACE(name);
    const auto chain = rossini_core::loadRobotModel(kDir, name).chain();
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q(static_cast<Eigen::Index>(chain.dof()));
      for (Eigen::Index k = 0; k < q.size(); ++k) {
        const double lo = std::max(chain.lowerLimits()(k), -3.0), hi = std::min(chain.upperLimits()(k), 3.0);
        q(k) = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      const std::size_t tip = chain.linkNames().size() - 1;
      const Vec3 p(0.01, 0.02, 0.05);
      const auto analytic = chain.pointJacobian(q, tip, p);
      const double h = 1e-6;
      for (Eigen::Index k = 0; k < q.size(); ++k) {
        Eigen::VectorXd qp = q, qm = q;
        qp(k) += h;
        qm(k) -= h;
        const Vec3 fd = (chain.linkPoses(qp)[tip] * p - chain.linkPoses(qm)[tip] * p) / (2 * h);
        EXPECT_NEAR((analytic.block<3, 1>(0, k) - fd).norm(), 0.0, 1e-5) << "joint " << chain.jointNames()[k];
      }
    }
  }
}

// The box limits every planner and controller of a model uses: an omnidirectional base's x and y at its norm
// bounds / sqrt 2 (a diagonal stays within the norm), every other joint and every other model at its own limits.
TEST(RobotModels, BoxLimitsKeepAnOmniBaseWithinItsNormBounds) {
  for (const std::string name : {"mpo500_ur10e", "mir100_ur10e", "ur10e"}) {
    SCOPED_TRACE(name);
    const auto model = rossini_core::loadRobotModel(kDir, name);
    const auto chain = model.chain();
    const rossini_core::BoxLimits box = rossini_core::boxLimits(model, chain);
    const auto n = static_cast<Eigen::Index>(chain.dof());
    ASSERT_EQ(box.velocity.size(), n);
    ASSERT_EQ(box.acceleration.size(), n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const bool planar = model.kind == rossini_core::RobotKind::Omni && j < 2;
      EXPECT_DOUBLE_EQ(box.velocity(j),
                       planar ? std::min(chain.velocityLimits()(j), model.base->max_linear_velocity / std::sqrt(2.0))
                              : chain.velocityLimits()(j));
      EXPECT_DOUBLE_EQ(box.acceleration(j), planar ? std::min(model.accelerationLimits()(j),
                                                              model.base->max_linear_acceleration / std::sqrt(2.0))
                                                   : model.accelerationLimits()(j));
    }
    if (model.kind == rossini_core::RobotKind::Omni) {  // the diagonal of the box is within the norm bound
      EXPECT_LE(std::hypot(box.velocity(0), box.velocity(1)), model.base->max_linear_velocity + 1e-12);
    }
  }
}

// The MPO-500 takes base commands at 50 Hz (thesis 6.1.4): the ISO rows of a nodelet driving it use T_r >= 20 ms;
// models whose base follows every control cycle, and arms, keep the preset's T_r.
TEST(RobotModels, AnOmniBaseAt50HzRaisesTheIsoReactionTime) {
  const rossini_core::SsmParameters preset = rossini_core::ssmPreset("table4_3");
  const auto mpo = rossini_core::loadRobotModel(kDir, "mpo500_ur10e");
  ASSERT_TRUE(mpo.base);
  EXPECT_DOUBLE_EQ(mpo.base->command_rate, 50.0);
  EXPECT_DOUBLE_EQ(rossini_core::ssmForBase(preset, mpo).reaction_time, 0.02);
  for (const std::string name : {"mir100_ur10e", "ur10e"}) {
    SCOPED_TRACE(name);
    const auto model = rossini_core::loadRobotModel(kDir, name);
    EXPECT_DOUBLE_EQ(rossini_core::ssmForBase(preset, model).reaction_time, preset.reaction_time);
  }
}

TEST(HumanModel, LoadsWithAllLimbs) {
  const auto h = rossini_core::loadHumanModel(kDir + "/human/human.yaml");
  std::set<std::string> limbs;
  for (const auto& c : h.capsules) limbs.insert(c.name);
  for (const char* l : {"head", "torso", "l_upper_arm", "l_forearm", "l_hand", "r_upper_arm", "r_forearm", "r_hand",
                        "l_thigh", "l_shin", "r_thigh", "r_shin"})
    EXPECT_TRUE(limbs.count(l)) << l;
  const auto caps = h.capsulesAt(h.neutralPositions());
  double top = 0.0;
  for (const auto& c : caps) top = std::max({top, c.a.z() + c.radius, c.b.z() + c.radius});
  EXPECT_GT(top, 1.5);
  EXPECT_LT(top, 2.1);
}

TEST(Cells, EveryCellLoads) {
  const auto cells = stems("cells", ".yaml");
  for (const char* expected : {"lab", "prbt_bench", "datalogic", "whirlpool", "schindler", "ima"})
    EXPECT_TRUE(std::count(cells.begin(), cells.end(), expected)) << expected << ".yaml is missing";
  for (const auto& name : cells) {
    SCOPED_TRACE(name);
    try {
      const auto c = rossini_core::loadCell(kDir + "/cells/" + name + ".yaml", kDir);
      EXPECT_GE(c.cameras.size(), 2u);
      EXPECT_FALSE(c.areas.empty());
      EXPECT_FALSE(c.tasks.empty());
      EXPECT_TRUE(c.safety.has_value()) << "every cell here runs with RS4 or the execution layer";
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// The ISO/TS 15066 values of each cell (its safety section, the one source for RS4, execution and the checks): the
// thesis' Table 4.3 where it gives them; the presets they replaced elsewhere, T_r raised to the set-point period of
// the position-controlled arms of section 4.3.3 (20 ms Schindler, 100 ms Whirlpool).
TEST(Cells, SafetyValuesAreTable43OrTheRobotsOwn) {
  const auto table4_3 = rossini_core::ssmPreset("table4_3"), prbt = rossini_core::ssmPreset("prbt_sec3_5");
  const std::map<std::string, std::pair<rossini_core::SsmParameters, double>> expected = {
      {"lab", {table4_3, 0.002}},     {"lab_ch2", {table4_3, 0.002}},    {"datalogic", {table4_3, 0.002}},
      {"ima", {table4_3, 0.002}},     {"mobile_cbf", {table4_3, 0.002}}, {"mobile_predictable", {table4_3, 0.002}},
      {"whirlpool", {table4_3, 0.1}}, {"schindler", {table4_3, 0.02}},   {"prbt_bench", {prbt, 0.05}}};
  for (const auto& name : stems("cells", ".yaml")) {
    SCOPED_TRACE(name);
    const auto it = expected.find(name);
    ASSERT_NE(it, expected.end()) << "a new cell: give its expected safety values here";
    const auto c = rossini_core::loadCell(kDir + "/cells/" + name + ".yaml", kDir);
    const rossini_core::SsmParameters& s = c.requireSafety("the test");
    EXPECT_DOUBLE_EQ(s.max_deceleration, it->second.first.max_deceleration);
    EXPECT_DOUBLE_EQ(s.reaction_time, it->second.second);
    EXPECT_DOUBLE_EQ(s.intrusion_distance, it->second.first.intrusion_distance);
    EXPECT_DOUBLE_EQ(s.human_position_uncertainty, it->second.first.human_position_uncertainty);
    EXPECT_DOUBLE_EQ(s.robot_position_uncertainty, it->second.first.robot_position_uncertainty);
  }
}

TEST(Cells, LabCellMatchesSection431) {
  const auto c = rossini_core::loadCell(kDir + "/cells/lab.yaml", kDir);
  EXPECT_EQ(c.areas.size(), 3u);
  for (int t = 1; t <= 9; ++t) EXPECT_NO_THROW(c.task(std::to_string(t))) << "T" << t;
  for (int t = 1; t <= 3; ++t) EXPECT_FALSE(c.task(std::to_string(t)).robot_capable) << "T" << t << " (w_R = 1000)";
  // Each robot task's last goal puts the tool inside (or within 0.25 m of) the task's area.
  const auto& robot = c.robots.at(0);
  const auto chain = rossini_core::loadRobotModel(kDir, robot.model).chain();
  for (const auto& t : c.tasks) {
    if (!t.robot_capable) continue;
    const Vec3 tool = robot.base_pose.isometry() * chain.tipPose(t.goals.back()).translation();
    EXPECT_TRUE(c.area(t.area).box.contains(tool, 0.25))
        << "task " << t.task << ": tool at " << tool.transpose() << " is far from area " << t.area;
  }
}

TEST(Cells, PrbtBenchHasTheSection35Configurations) {
  const auto c = rossini_core::loadCell(kDir + "/cells/prbt_bench.yaml", kDir);
  Eigen::VectorXd qi(6), qf(6);
  qi << 1.57, -0.4, 1.17, 0.0, 1.57, 0.0;
  qf << -1.57, -0.4, 1.17, 0.0, 1.57, 0.0;
  bool has_qi = false, has_qf = false;
  for (const auto& t : c.tasks)
    for (const auto& g : t.goals) {
      has_qi |= (g - qi).norm() < 1e-9;
      has_qf |= (g - qf).norm() < 1e-9;
    }
  EXPECT_TRUE(has_qi && has_qf);
}
