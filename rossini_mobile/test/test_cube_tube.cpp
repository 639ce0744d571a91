/// gtests of the tubes of cubes of thesis section 6.1.3 (rossini_mobile/cube_tube.h): containment of the whole path,
/// overlap of consecutive cubes, edges within lambda_h, clearance from the obstacles, the face rows (6.3)-(6.4), the
/// enclosing boxes of rotated boxes and cylinders, refusals; and the tubes of every link of the mpo500_ur10e from q_i
/// to q_f of the mobile_predictable cell.
#include <rossini_mobile/cube_tube.h>

#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using rossini_mobile::Cube;
using rossini_mobile::CubeTube;
using rossini_mobile::CubeTubeOptions;
using rossini_mobile::ObstacleBox;
using rossini_mobile::Vec3;

std::vector<Vec3> line(const Vec3& a, const Vec3& b) { return {a, b}; }

/// Asserts the tube's invariants; returns the smallest overlap half-depth around the shared points [m].
double checkTube(const CubeTube& tube, const std::vector<Vec3>& input, const std::vector<ObstacleBox>& obstacles,
                 const CubeTubeOptions& o) {
  EXPECT_FALSE(tube.cubes.empty());
  EXPECT_TRUE(tube.cubes.front().contains(input.front())) << "the first cube does not contain the start";
  EXPECT_TRUE(tube.cubes.back().contains(input.back())) << "the last cube does not contain the end";
  for (const Vec3& p : input) {
    bool found = false;
    for (const Cube& c : tube.cubes) found = found || c.contains(p);
    EXPECT_TRUE(found) << "an input point is in no cube";
  }
  EXPECT_EQ(tube.point_cube.size(), tube.path.size());
  for (std::size_t k = 0; k < tube.path.size(); ++k) {
    EXPECT_TRUE(tube.cubes[tube.point_cube[k]].contains(tube.path[k])) << "path point " << k << " not in its cube";
    if (k) {
      EXPECT_GE(tube.point_cube[k], tube.point_cube[k - 1]);
    }
  }
  for (const Cube& c : tube.cubes) {
    EXPECT_LE(c.edge, o.max_edge + 1e-12);
    EXPECT_GE(c.edge, o.min_edge - 1e-12);
    for (const auto& ob : obstacles) {
      EXPECT_GT(rossini_mobile::boxDistance(c.min(), c.max(), ob.box.min, ob.box.max), o.clearance)
          << "a cube comes within the clearance of " << ob.id;
    }
  }
  // Consecutive cubes overlap in a box around the next cube's centre (a path point).
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t j = 1; j < tube.cubes.size(); ++j) {
    const Cube &a = tube.cubes[j - 1], &b = tube.cubes[j];
    const Vec3 lo = a.min().cwiseMax(b.min()), hi = a.max().cwiseMin(b.max());
    const Vec3 depth = (hi - b.centre).cwiseMin(b.centre - lo);
    worst = std::min(worst, depth.minCoeff());
    EXPECT_GE(depth.minCoeff(), std::min(o.overlap * a.edge, b.edge / 2.0) - 1e-9) << "cubes " << j - 1 << ", " << j;
  }
  return worst;
}

TEST(CubeTube, AStraightPathInFreeSpaceGetsCubesOfLambda) {
  CubeTubeOptions o;
  o.max_edge = 0.3;
  const auto path = line(Vec3(0, 0, 1), Vec3(2, 0, 1));
  const CubeTube tube = rossini_mobile::buildCubeTube(path, {}, o);
  checkTube(tube, path, {}, o);
  for (const Cube& c : tube.cubes) EXPECT_DOUBLE_EQ(c.edge, 0.3);
  // Each cube advances the walk by edge * (1/2 - overlap) = 0.075 m: about 27 cubes for 2 m.
  EXPECT_GE(tube.cubes.size(), 26u);
  EXPECT_LE(tube.cubes.size(), 29u);
  const CubeTube one = rossini_mobile::buildCubeTube({Vec3(1, 2, 3)}, {}, o);
  ASSERT_EQ(one.cubes.size(), 1u);
  EXPECT_TRUE(one.cubes[0].contains(Vec3(1, 2, 3), 0.15 - 1e-9));
}

TEST(CubeTube, CubesShrinkPastAnObstacleAndKeepTheClearance) {
  CubeTubeOptions o;
  o.max_edge = 0.4;
  o.clearance = 0.05;
  const std::vector<ObstacleBox> obstacles{{"pillar", {Vec3(0.8, 0.15, 0.0), Vec3(1.2, 0.55, 2.0)}}};
  // An L-shaped path that passes 0.15 m from the pillar's face.
  const std::vector<Vec3> path{Vec3(0, 0, 1), Vec3(1.0, 0.0, 1), Vec3(1.0, -0.6, 1)};
  const CubeTube tube = rossini_mobile::buildCubeTube(path, obstacles, o);
  checkTube(tube, path, obstacles, o);
  double smallest = 1.0;
  for (const Cube& c : tube.cubes) smallest = std::min(smallest, c.edge);
  EXPECT_LT(smallest, 0.25) << "beside the pillar the cubes should be smaller than lambda_h";
}

TEST(CubeTube, RandomPathsAmongRandomBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int built = 0, refused = 0;
  for (int trial = 0; trial < 100; ++trial) {
    CubeTubeOptions o;
    o.max_edge = 0.1 + 0.2 * (u(rng) + 1.0);
    o.min_edge = 0.02;
    o.clearance = 0.03;
    std::vector<ObstacleBox> obstacles;
    for (int b = 0; b < 4; ++b) {
      const Vec3 c(2.0 * u(rng), 2.0 * u(rng), 2.0 * u(rng));
      const Vec3 half(0.1 + 0.1 * (u(rng) + 1.0), 0.1 + 0.1 * (u(rng) + 1.0), 0.1 + 0.1 * (u(rng) + 1.0));
      obstacles.push_back({"box" + std::to_string(b), {c - half, c + half}});
    }
    std::vector<Vec3> path;
    for (int k = 0; k < 5; ++k) path.emplace_back(2.0 * u(rng), 2.0 * u(rng), 2.0 * u(rng));
    try {
      const CubeTube tube = rossini_mobile::buildCubeTube(path, obstacles, o);
      checkTube(tube, path, obstacles, o);
      ++built;
    } catch (const std::runtime_error& e) {
      // Refused only when the path itself comes within the clearance (plus half the smallest cube) of a box.
      const std::string what = e.what();
      EXPECT_NE(what.find("passes too close"), std::string::npos) << what;
      // A cube of min_edge around a point farther than clearance + its half diagonal from every box is free.
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 1; k < path.size(); ++k)
        for (const auto& ob : obstacles)
          nearest =
              std::min(nearest, rossini_core::capsuleBoxDistance({path[k - 1], path[k], 0.0}, ob.box.min, ob.box.max));
      EXPECT_LE(nearest, o.clearance + o.min_edge * std::sqrt(3.0) / 2.0) << "refused a path clear of every box";
      ++refused;
    }
  }
  std::printf("random paths: %d tubes built, %d refused (path through or next to a box)\n", built, refused);
  EXPECT_GT(built, 20);
}

TEST(CubeTube, TheFaceRowsAreTheCube) {
  const Cube c{Vec3(0.3, -0.2, 1.1), 0.25};
  const auto a = c.faceNormals();
  const auto b = c.faceOffsets();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 p = c.centre + Vec3(u(rng), u(rng), u(rng));
    EXPECT_EQ(((a * p - b).array() <= 1e-12).all(), c.contains(p)) << p.transpose();
  }
}

TEST(CubeTube, EnclosingBoxesOfRotatedBoxesAndCylinders) {
  rossini_core::GeometrySpec box;
  box.id = "crate";
  box.type = rossini_core::GeometrySpec::Type::Box;
  box.size = Vec3(1.0, 0.4, 0.2);
  box.pose.xyz = Vec3(1, 2, 0.5);
  box.pose.rpy = Vec3(0, 0, M_PI / 4);
  const ObstacleBox b = rossini_mobile::obstacleBox(box);
  const double hx = (0.5 + 0.2) / std::sqrt(2.0);
  EXPECT_NEAR(b.box.max.x() - 1.0, hx, 1e-12);
  EXPECT_NEAR(b.box.max.y() - 2.0, hx, 1e-12);
  EXPECT_NEAR(b.box.max.z() - 0.5, 0.1, 1e-12);
  EXPECT_EQ(b.id, "crate");
  rossini_core::GeometrySpec cyl;
  cyl.type = rossini_core::GeometrySpec::Type::Cylinder;
  cyl.radius = 0.1;
  cyl.length = 1.0;
  const ObstacleBox up = rossini_mobile::obstacleBox(cyl);
  EXPECT_NEAR(up.box.max.x(), 0.1, 1e-12);
  EXPECT_NEAR(up.box.max.z(), 0.5, 1e-12);
  cyl.pose.rpy = Vec3(M_PI / 2, 0, 0);  // lying along y
  const ObstacleBox lying = rossini_mobile::obstacleBox(cyl);
  EXPECT_NEAR(lying.box.max.y(), 0.5, 1e-12);
  EXPECT_NEAR(lying.box.max.z(), 0.1, 1e-12);
  EXPECT_NEAR(lying.box.max.x(), 0.1, 1e-12);
}

TEST(CubeTube, RefusesBadInputNamingIt) {
  CubeTubeOptions o;
  const auto expectInvalid = [](const CubeTubeOptions& bad, const std::string& field) {
    try {
      rossini_mobile::buildCubeTube({Vec3::Zero()}, {}, bad);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  CubeTubeOptions bad = o;
  bad.max_edge = 0.0;
  expectInvalid(bad, "max_edge");
  bad = o;
  bad.min_edge = 1.0;
  expectInvalid(bad, "min_edge");
  bad = o;
  bad.overlap = 0.5;
  expectInvalid(bad, "overlap");
  bad = o;
  bad.clearance = std::numeric_limits<double>::quiet_NaN();
  expectInvalid(bad, "clearance");
  EXPECT_THROW(rossini_mobile::buildCubeTube({}, {}, o), std::invalid_argument);
  EXPECT_THROW(rossini_mobile::buildCubeTube({Vec3(std::nan(""), 0, 0)}, {}, o), std::invalid_argument);
  const std::vector<ObstacleBox> wall{{"wall", {Vec3(0.9, -1, 0), Vec3(1.1, 1, 2)}}};
  try {
    rossini_mobile::buildCubeTube(line(Vec3(0, 0, 1), Vec3(2, 0, 1)), wall, o);
    ADD_FAILURE() << "a path through a wall was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'wall'"), std::string::npos) << e.what();
  }
}

TEST(CubeTube, EveryLinkOfTheMobileManipulatorFromQiToQf) {
  const std::string dir = ROSSINI_DESCRIPTION_DIR;
  rossini_core::CellDescription cell = rossini_core::loadCell(dir + "/cells/mobile_predictable.yaml", dir);
  const rossini_core::RobotModel model = rossini_core::loadRobotModel(dir, cell.robot("arm").model);
  const rossini_core::KinematicChain chain = model.chain();
  const Eigen::VectorXd qi = cell.robot("arm").home, qf = cell.task("1").goals.front();
  // The thesis compares against chapter 3 without the obstacles (Table 6.1): the straight joint path of that run.
  const auto paths = rossini_mobile::linkCentrePaths(chain, qi, qf, 200);
  const std::size_t links = paths.size();
  CubeTubeOptions o;
  o.max_edge = 0.3;  // a confident operator (assumed)
  std::size_t cubes = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t l = 0; l < links; ++l) {
    const CubeTube tube = rossini_mobile::buildCubeTube(paths[l], {}, o);
    checkTube(tube, paths[l], {}, o);
    cubes += tube.cubes.size();
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("mpo500_ur10e q_i -> q_f: %zu link tubes, %zu cubes, built in %.2f ms\n", links, cubes, ms);
  EXPECT_GT(cubes, links);
}

}  // namespace
