// Loaders on a synthetic description directory written by the test: valid files load, and every kind
// of bad input is rejected with an error that names the file, the key and the reason.
#include "rossini_core/description.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

namespace fs = std::filesystem;
using rossini_core::DescriptionError;

namespace {

const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="two_link">
  <link name="base_link"/>
  <link name="link1"><collision name="capsule"><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="link1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="tool0"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="1"/></joint>
</robot>)";

const char* kRobot = R"(model: two_link
description: "test arm"
urdf: urdf/two_link.urdf
root_link: base_link
tip_link: tool0
kind: arm
control: {rate: 500, interface: velocity}
home: [0.0, 0.5]
joints:
  - {name: j1, max_acceleration: 6.28}
  - {name: j2, max_acceleration: 6.28}
)";

const char* kCell = R"(cell:
  name: CELLNAME
  description: "test cell"
  frame: world
  bounds: {min: [-2, -2, 0], max: [2, 2, 2]}
safety:
  max_deceleration: 3.71
  reaction_time: 0.002
  intrusion_distance: 0.21
  human_position_uncertainty: 0.0
  robot_position_uncertainty: 0.01
robots:
  - {name: arm, model: two_link, base_pose: {xyz: [0, 0, 0.8], rpy: [0, 0, 0]}}
static_geometry:
  - {id: table, type: box, size: [1.0, 0.8, 0.05], pose: {xyz: [0.5, 0, 0.775]}}
  - {id: bin, type: cylinder, radius: 0.1, length: 0.3, pose: {xyz: [0.5, 0.3, 0.95]}}
areas:
  - {id: 1, name: left, access: shared, min: [0, 0, 0.8], max: [1, 1, 1.5]}
  - {id: 2, name: right, access: robot_only, min: [0, -1, 0.8], max: [1, 0, 1.5]}
cameras:
  - {name: cam_a, position: [1.5, 1.5, 1.9], look_at: [0, 0, 0.8], width: 320, height: 240, horizontal_fov: 1.2, rate: 24, min_range: 0.3, max_range: 6}
objects:
  - {id: part, type: box, size: [0.1, 0.1, 0.1], pose: {xyz: [0.5, 0.5, 0.85]}, area: 1}
tasks:
  - {task: 1, robot: arm, area: 1, goals: [[0.5, 0.2], [0.6, 0.1]], human_location: [0.5, 1.5, 0]}
  - {task: 2, robot: arm, area: 2, robot_capable: false, goals: [], human_location: [0.5, -1.5, 0]}
)";

class DescriptionLoaders : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rossini_desc_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "urdf");
    fs::create_directories(dir_ / "robots");
    fs::create_directories(dir_ / "cells");
    write("urdf/two_link.urdf", kUrdf);
    write("robots/two_link.yaml", kRobot);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& rel, const std::string& text) {
    const fs::path p = dir_ / rel;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string cell(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = std::regex_replace(std::string(kCell), std::regex("CELLNAME"), name);
    if (!from.empty()) {
      const auto pos = text.find(from);
      EXPECT_NE(pos, std::string::npos) << "test bug: '" << from << "' not in the template";
      text.replace(pos, from.size(), to);
    }
    return write("cells/" + name + ".yaml", text);
  }
  /// Loads a mutated cell and returns the error; fails the test if it loads.
  DescriptionError cellError(const std::string& from, const std::string& to) {
    const std::string path = cell("bad", from, to);
    try {
      rossini_core::loadCell(path, dir_.string());
    } catch (const DescriptionError& e) {
      EXPECT_EQ(e.file(), path);
      return e;
    }
    ADD_FAILURE() << "the cell loaded although '" << from << "' was replaced by '" << to << "'";
    return DescriptionError(path, "", "");
  }

  fs::path dir_;
};

}  // namespace

TEST_F(DescriptionLoaders, ValidFilesLoad) {
  const auto model = rossini_core::loadRobotModel(dir_.string(), "two_link");
  EXPECT_EQ(model.joints.size(), 2u);
  EXPECT_DOUBLE_EQ(model.accelerationLimits()(1), 6.28);
  EXPECT_EQ(rossini_core::robotModelNames(dir_.string()), std::vector<std::string>{"two_link"});

  const auto c = rossini_core::loadCell(cell("good", "", ""), dir_.string());
  EXPECT_EQ(c.name, "good");
  ASSERT_EQ(c.robots.size(), 1u);
  EXPECT_DOUBLE_EQ(c.robots[0].home(1), 0.5);  // the model's home
  EXPECT_EQ(c.areas[0].id, "1");
  EXPECT_EQ(c.task("1").goals.size(), 2u);
  EXPECT_FALSE(c.task("2").robot_capable);
  EXPECT_EQ(c.areasContaining(rossini_core::Vec3(0.5, 0.5, 1.0)), std::vector<std::string>{"1"});
  EXPECT_EQ(c.static_geometry[1].type, rossini_core::GeometrySpec::Type::Cylinder);
  EXPECT_THROW(c.task("9"), std::out_of_range);
  const rossini_core::SsmParameters table4_3 = rossini_core::ssmPreset("table4_3");
  ASSERT_TRUE(c.safety.has_value());
  EXPECT_DOUBLE_EQ(c.requireSafety("the test").max_deceleration, table4_3.max_deceleration);
  EXPECT_DOUBLE_EQ(c.safety->reaction_time, table4_3.reaction_time);
  EXPECT_DOUBLE_EQ(c.safety->constantTerms(), table4_3.constantTerms());
  // Removing static geometry by id (Table 6.1 without section 6.1.4's obstacles): unknown or repeated ids refuse.
  const std::string first = c.static_geometry[0].id, second = c.static_geometry[1].id;
  const auto open = rossini_core::withoutStaticGeometry(c, {first});
  ASSERT_EQ(open.static_geometry.size(), c.static_geometry.size() - 1);
  EXPECT_EQ(open.static_geometry[0].id, second);
  EXPECT_EQ(rossini_core::withoutStaticGeometry(c, {}).static_geometry.size(), c.static_geometry.size());
  EXPECT_THROW(rossini_core::withoutStaticGeometry(c, {"no_such_box"}), std::invalid_argument);
  EXPECT_THROW(rossini_core::withoutStaticGeometry(c, {first, first}), std::invalid_argument);
  // The optical frame looks at look_at with z, and its x axis is horizontal.
  const auto pose = c.cameras[0].opticalPose();
  const rossini_core::Vec3 dir = (c.cameras[0].look_at - c.cameras[0].position).normalized();
  EXPECT_NEAR((pose.linear().col(2) - dir).norm(), 0.0, 1e-12);
  EXPECT_NEAR(pose.linear().col(0).z(), 0.0, 1e-12);
  EXPECT_GT(pose.linear().col(1).dot(-rossini_core::Vec3::UnitZ()), 0.0);  // image y points down
}

TEST_F(DescriptionLoaders, CellErrorsNameTheKeyAndReason) {
  struct Case {
    std::string from, to, key, reason;
  };
  const std::vector<Case> cases = {
      {"frame: world", "frame: world\n  colour: red", "cell.colour", "unknown key"},
      {"  description: \"test cell\"\n", "", "cell.description", "missing required key"},
      {"max: [2, 2, 2]", "max: [2, 2, x]", "cell.bounds.max[2]", "not a number"},
      {"max: [2, 2, 2]", "max: [2, 2]", "cell.bounds.max", "expected 3 numbers"},
      {"{id: 2, name: right", "{id: 1, name: right", "areas[1]", "duplicate id '1'"},
      {"task: 1, robot: arm, area: 1", "task: 1, robot: arm, area: 7", "tasks[0].area", "area '7' is not defined"},
      {"task: 1, robot: arm", "task: 1, robot: crane", "tasks[0].robot", "no robot named 'crane'"},
      {"goals: [[0.5, 0.2], [0.6, 0.1]]", "goals: [[0.5, 0.2], [0.6]]", "tasks[0].goals[1]",
       "has 1 values, the robot has 2 joints"},
      {"goals: [[0.5, 0.2], [0.6, 0.1]]", "goals: [[0.5, 2.5], [0.6, 0.1]]", "tasks[0].goals[0]", "joint 'j2' = 2.5"},
      {"goals: [[0.5, 0.2], [0.6, 0.1]]", "goals: []", "tasks[0].goals", "needs at least one goal"},
      {"model: two_link", "model: nothing", "robots[0].model", "cannot be loaded"},
      {"access: robot_only", "access: nobody", "areas[1].access", "must be shared, robot_only or human_only"},
      {"look_at: [0, 0, 0.8]", "look_at: [1.5, 1.5, 1.9]", "cameras[0].look_at", "must differ from position"},
      {"position: [1.5, 1.5, 1.9]", "position: [1.5, 1.5, 9]", "cameras[0].position", "outside the cell bounds"},
      {"human_location: [0.5, 1.5, 0]", "human_location: [0.5, 1.5, .nan]", "tasks[0].human_location[2]",
       "must be finite"},
      {"type: cylinder, radius: 0.1", "type: cone, radius: 0.1", "static_geometry[1].type", "must be box or cylinder"},
      {"area: 1}\ntasks", "area: 5}\ntasks", "objects[0].area", "area '5' is not defined"},
      {"reaction_time: 0.002", "reaction_time: -0.1", "safety.reaction_time", "must be >= 0"},
      {"max_deceleration: 3.71", "max_deceleration: 0", "safety.max_deceleration", "must be > 0"},
      {"  intrusion_distance: 0.21\n", "", "safety.intrusion_distance", "missing required key"},
      {"robot_position_uncertainty: 0.01", "robot_position_uncertainty: 0.01\n  stop_time: 0.3", "safety.stop_time",
       "unknown key"},
      {"frame: world", "frame: /world", "cell.frame", "must be a TF frame name"},
      {"frame: world", "frame: \"my world\"", "cell.frame", "must be a TF frame name"},
  };
  for (const auto& c : cases) {
    const DescriptionError e = cellError(c.from, c.to);
    EXPECT_EQ(e.key(), c.key) << "replacing '" << c.from << "': " << e.what();
    EXPECT_NE(e.reason().find(c.reason), std::string::npos) << "replacing '" << c.from << "': " << e.what();
  }
}

// The cell frame is the integrator's (issue 20 item 4): any TF frame name, and every pose of the cell is in it.
TEST_F(DescriptionLoaders, TheCellFrameIsTheFilesChoice) {
  const auto c = rossini_core::loadCell(cell("cell_in_map", "frame: world", "frame: map"), dir_.string());
  EXPECT_EQ(c.frame, "map");
  const auto d =
      rossini_core::loadCell(cell("cell_in_ns", "frame: world", "frame: cell_a/base_footprint"), dir_.string());
  EXPECT_EQ(d.frame, "cell_a/base_footprint");
}

// A TF transform back to the cell file's xyz / rpy: the rpy give the same rotation (and the same angles away from
// pitch = +-pi/2); non-rigid or non-finite transforms are refused.
TEST(PoseSpec, FromIsometryInvertsIsometry) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), half(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3), len(-2, 2);
  for (int i = 0; i < 500; ++i) {
    rossini_core::PoseSpec p;
    p.xyz = rossini_core::Vec3(len(rng), len(rng), len(rng));
    p.rpy = rossini_core::Vec3(angle(rng), half(rng), angle(rng));
    const auto q = rossini_core::PoseSpec::fromIsometry(p.isometry());
    EXPECT_LT((q.xyz - p.xyz).norm(), 1e-12);
    EXPECT_LT((q.rpy - p.rpy).norm(), 1e-9) << "rpy " << p.rpy.transpose();
    EXPECT_TRUE(q.isometry().isApprox(p.isometry(), 1e-12));
  }
  for (const double pitch : {M_PI / 2, -M_PI / 2}) {  // gimbal lock: the rotation is kept, the angles are not unique
    rossini_core::PoseSpec p;
    p.rpy = rossini_core::Vec3(0.4, pitch, -0.3);
    EXPECT_TRUE(rossini_core::PoseSpec::fromIsometry(p.isometry()).isometry().isApprox(p.isometry(), 1e-9));
  }
  Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
  scaled.linear() *= 1.1;
  EXPECT_THROW(rossini_core::PoseSpec::fromIsometry(scaled), std::invalid_argument);
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_THROW(rossini_core::PoseSpec::fromIsometry(nan), std::invalid_argument);
}

// An error names the line and column of the value, as a compiler does: <file>:<line>:<column>: <key>: <reason>.
TEST_F(DescriptionLoaders, ErrorsNameLineAndColumn) {
  const DescriptionError e = cellError("reaction_time: 0.002", "reaction_time: -0.1");
  const std::string text(kCell);
  const std::size_t at = text.find("reaction_time:");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  const int column =
      1 + static_cast<int>(at - text.rfind('\n', at) - 1) + static_cast<int>(std::string("reaction_time: ").size());
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.column(), column) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind(e.file() + ":" + std::to_string(line) + ":" + std::to_string(column) +
                                            ": safety.reaction_time: must be >= 0",
                                        0),
            0u)
      << e.what();
  const DescriptionError unknown = cellError("frame: world", "frame: world\n  colour: red");
  EXPECT_EQ(unknown.line(), 5) << unknown.what();  // the unknown key's own line
  EXPECT_EQ(unknown.column(), 3) << unknown.what();
}

// A cell without a safety section loads (the simulator and the snapshots need none); a layer that needs the ISO/TS
// 15066 values refuses it, naming the file.
TEST_F(DescriptionLoaders, ACellWithoutSafetyValuesIsRefusedWhereTheyAreNeeded) {
  const std::string section =
      "safety:\n  max_deceleration: 3.71\n  reaction_time: 0.002\n  intrusion_distance: 0.21\n"
      "  human_position_uncertainty: 0.0\n  robot_position_uncertainty: 0.01\n";
  const std::string path = cell("unsafe", section, "");
  const auto c = rossini_core::loadCell(path, dir_.string());
  EXPECT_FALSE(c.safety.has_value());
  try {
    c.requireSafety("RS4");
    ADD_FAILURE() << "no safety section, and no refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("RS4"), std::string::npos) << e.what();
  }
}

TEST_F(DescriptionLoaders, SyntaxErrorsAndMissingFiles) {
  const std::string path = write("cells/broken.yaml", "cell: {name: broken\n  oops: [");
  try {
    rossini_core::loadCell(path, dir_.string());
    FAIL() << "a YAML syntax error loaded";
  } catch (const DescriptionError& e) {
    EXPECT_NE(e.reason().find("YAML syntax error"), std::string::npos);
    EXPECT_EQ(e.file(), path);
  }
  EXPECT_THROW(rossini_core::loadCell((dir_ / "cells/none.yaml").string(), dir_.string()), DescriptionError);
  // The file name and cell name must agree (one source of truth for the cell's name).
  const std::string other = cell("other", "name: other", "name: different");
  EXPECT_THROW(rossini_core::loadCell(other, dir_.string()), DescriptionError);
}

TEST_F(DescriptionLoaders, RobotModelErrors) {
  write("robots/two_link.yaml", std::regex_replace(std::string(kRobot), std::regex("name: j2"), "name: j3"));
  try {
    rossini_core::loadRobotModel(dir_.string(), "two_link");
    FAIL() << "a wrong joint name loaded";
  } catch (const DescriptionError& e) {
    EXPECT_EQ(e.key(), "joints[1].name");
    EXPECT_NE(e.reason().find("'j2'"), std::string::npos) << e.what();
  }
  write("robots/two_link.yaml",
        std::regex_replace(std::string(kRobot), std::regex("home: \\[0.0, 0.5\\]"), "home: [0.0, 5.0]"));
  EXPECT_THROW(rossini_core::loadRobotModel(dir_.string(), "two_link"), DescriptionError);
  write("robots/two_link.yaml",
        std::regex_replace(std::string(kRobot), std::regex("max_acceleration: 6.28\\}\n$"), "max_acceleration: -1}\n"));
  EXPECT_THROW(rossini_core::loadRobotModel(dir_.string(), "two_link"), DescriptionError);
}

TEST_F(DescriptionLoaders, HumanModel) {
  const std::string good = write("human.yaml", R"(joints: [head_top, neck, pelvis]
neutral: {head_top: [0, 0, 1.75], neck: [0, 0, 1.5], pelvis: [0, 0, 1.0]}
capsules:
  - {name: head, a: head_top, b: neck, radius: 0.11}
  - {name: torso, a: neck, b: pelvis, radius: 0.17}
)");
  const auto h = rossini_core::loadHumanModel(good);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = rossini_core::Vec3(1, 2, 0);
  const auto caps = h.capsulesAt(h.neutralPositions(pose));
  ASSERT_EQ(caps.size(), 2u);
  EXPECT_NEAR((caps[1].b - rossini_core::Vec3(1, 2, 1.0)).norm(), 0.0, 1e-12);
  const std::string bad = write("human_bad.yaml", R"(joints: [head_top, neck]
neutral: {head_top: [0, 0, 1.75], neck: [0, 0, 1.5]}
capsules:
  - {name: head, a: head_top, b: chin, radius: 0.11}
)");
  try {
    rossini_core::loadHumanModel(bad);
    FAIL();
  } catch (const DescriptionError& e) {
    EXPECT_EQ(e.key(), "capsules[0].b");
  }
}
