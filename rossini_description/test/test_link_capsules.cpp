// rossini_core's link capsules from a URDF of a cell's own (link_capsules.h): every collision element (cylinder, box,
// sphere, STL mesh) enclosed in a capsule, a side file of capsules keyed by link name, and rossini's UR10e with its
// capsule names taken away giving back its own capsules; refusals that name the link, the mesh or the file.
#include "rossini_core/description.h"
#include "rossini_core/kinematics.h"
#include "rossini_core/link_capsules.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include <unistd.h>

using rossini_core::Capsule;
using rossini_core::CapsuleSource;
using rossini_core::KinematicChain;
using rossini_core::Vec3;

namespace {

namespace fs = std::filesystem;

/// Distance of p from the capsule's surface (< 0 inside).
double outside(const Capsule& c, const Vec3& p) {
  const Vec3 ab = c.b - c.a;
  const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - c.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (c.a + t * ab)).norm() - c.radius;
}

/// A closed cylinder of radius r and length l along z, centred at the origin, as triangles (n facets round).
std::vector<Vec3> cylinderMesh(double r, double l, int n = 24) {
  std::vector<Vec3> tri;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    const Vec3 p0(r * std::cos(a0), r * std::sin(a0), 0), p1(r * std::cos(a1), r * std::sin(a1), 0);
    const Vec3 lo(0, 0, -l / 2), hi(0, 0, l / 2);
    const Vec3 l0 = p0 + lo, l1 = p1 + lo, h0 = p0 + hi, h1 = p1 + hi;
    for (const Vec3& v : std::vector<Vec3>{l0, l1, h1, l0, h1, h0, lo, l1, l0, hi, h0, h1}) tri.push_back(v);
  }
  return tri;
}

void writeBinaryStl(const std::string& path, const std::vector<Vec3>& tri) {
  std::ofstream out(path, std::ios::binary);
  const char header[80] = "rossini test mesh";
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(tri.size() / 3);
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (std::size_t t = 0; t < n; ++t) {
    const float zero[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(zero), 12);
    for (int k = 0; k < 3; ++k) {
      const float v[3] = {static_cast<float>(tri[3 * t + k].x()), static_cast<float>(tri[3 * t + k].y()),
                          static_cast<float>(tri[3 * t + k].z())};
      out.write(reinterpret_cast<const char*>(v), 12);
    }
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

class LinkCapsules : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rossini_link_capsules_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    mesh_ = (dir_ / "forearm.STL").string();
    writeBinaryStl(mesh_, cylinderMesh(0.05, 0.4));
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A three-link arm whose collision geometry is a box (base), a sphere and a cylinder (link1) and an STL mesh scaled
  /// by 2 along z (link2); tool0 has none.
  std::string arm(const std::string& mesh_uri) const {
    return R"(<?xml version="1.0"?>
<robot name="users_arm">
  <link name="base_link">
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.3 0.2 0.1"/></geometry></collision>
  </link>
  <link name="link1">
    <collision><origin xyz="0 0 0.2"/><geometry><cylinder radius="0.06" length="0.4"/></geometry></collision>
    <collision><origin xyz="0 0 0.45"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <link name="link2">
    <collision><origin xyz="0.4 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><mesh filename=")" +
           mesh_uri + R"(" scale="1 1 2"/></geometry></collision>
  </link>
  <link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.5"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="1"/></joint>
  <joint name="j_tool" type="fixed"><parent link="link2"/><child link="tool0"/><origin xyz="0.8 0 0"/></joint>
</robot>)";
  }

  fs::path dir_;
  std::string mesh_;
};

TEST(EnclosingCapsule, HoldsEveryPointAndIsTightOnACylinder) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 2000; ++i) points.emplace_back(0.3 * u(rng), 0.1 * u(rng), 0.05 * u(rng));
  const Capsule c = rossini_core::enclosingCapsule(points);
  for (const Vec3& p : points) ASSERT_LE(outside(c, p), 1e-9) << p.transpose();
  EXPECT_NEAR(std::abs((c.b - c.a).normalized().x()), 1.0, 1e-2) << "the principal axis is the box's long edge";
  const Capsule cyl = rossini_core::enclosingCapsule(cylinderMesh(0.05, 0.4, 64));
  EXPECT_NEAR(cyl.radius, 0.05, 1e-9);
  EXPECT_NEAR((cyl.b - cyl.a).norm(), 0.4, 1e-9);
  EXPECT_THROW(rossini_core::enclosingCapsule({}), std::invalid_argument);
  EXPECT_THROW(rossini_core::enclosingCapsule({Vec3(0, 0, NAN)}), std::invalid_argument);
}

TEST(BoxCapsule, HoldsTheBoxAlongItsLongestEdge) {
  const Capsule c = rossini_core::boxCapsule(Vec3(0.2, 0.6, 0.1));
  for (double x : {-0.1, 0.1})
    for (double y : {-0.3, 0.3})
      for (double z : {-0.05, 0.05}) EXPECT_LE(outside(c, Vec3(x, y, z)), 1e-12);
  EXPECT_NEAR((c.b - c.a).normalized().y(), 1.0, 1e-12);
  EXPECT_NEAR(c.radius, std::hypot(0.1, 0.05), 1e-12);
}

// Each collision element is held by a capsule on its link: the box's corners, the cylinder's rim, the sphere, the
// mesh's vertices (scaled, placed by the collision origin); the link without geometry has none.
TEST_F(LinkCapsules, EveryCollisionElementIsHeldByItsCapsule) {
  CapsuleSource source;
  source.kind = CapsuleSource::Kind::Collision;
  const KinematicChain chain = KinematicChain::fromUrdfString(arm("file://" + mesh_), "base_link", "tool0", source);
  ASSERT_EQ(chain.linkCapsules().size(), 4u);
  const auto& caps = chain.linkCapsules();
  auto local = [&](std::size_t i) { return Capsule{caps[i].a, caps[i].b, caps[i].radius}; };
  EXPECT_EQ(caps[0].link, "base_link");
  for (double x : {-0.15, 0.15})
    for (double y : {-0.1, 0.1})
      for (double z : {0.0, 0.1}) EXPECT_LE(outside(local(0), Vec3(x, y, z)), 1e-12);
  EXPECT_EQ(caps[1].link, "link1");
  EXPECT_LE(outside(local(1), Vec3(0.06, 0, 0.0)), 1e-12);
  EXPECT_LE(outside(local(1), Vec3(0, -0.06, 0.4)), 1e-12);
  EXPECT_EQ(caps[2].link, "link1");
  EXPECT_NEAR(caps[2].radius, 0.07, 1e-12);
  EXPECT_LE((caps[2].a - Vec3(0, 0, 0.45)).norm(), 1e-12);
  EXPECT_EQ(caps[3].link, "link2");
  // The mesh (r 0.05, l 0.4, scaled to l 0.8 along its z) lies along link2's x, centred at x = 0.4.
  const Eigen::Isometry3d o = Eigen::Translation3d(0.4, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY());
  for (const Vec3& v : cylinderMesh(0.05, 0.4))
    ASSERT_LE(outside(local(3), o * Vec3(v.x(), v.y(), 2 * v.z())), 1e-6) << v.transpose();
  EXPECT_NEAR(caps[3].radius, 0.05, 1e-6);
  EXPECT_NEAR(std::abs((caps[3].b - caps[3].a).x()), 0.8, 1e-6);
}

// package:// meshes need a resolver (the ROS side gives one); what it cannot find, and a mesh that is not STL, are
// refused naming the link and the mesh.
TEST_F(LinkCapsules, MeshesAreResolvedOrRefusedNamingThem) {
  CapsuleSource source;
  source.kind = CapsuleSource::Kind::Collision;
  try {
    KinematicChain::fromUrdfString(arm("package://users_robot/meshes/forearm.STL"), "base_link", "tool0", source);
    ADD_FAILURE() << "an unresolvable package:// mesh was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("link 'link2'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("package://users_robot/meshes/forearm.STL"), std::string::npos) << e.what();
  }
  source.resolve_mesh = [&](const std::string& uri) {
    const std::string prefix = "package://users_robot/";
    if (uri.rfind(prefix, 0) != 0) throw std::runtime_error("unknown package in " + uri);
    return (dir_ / uri.substr(prefix.size() + std::string("meshes/").size())).string();
  };
  EXPECT_EQ(
      KinematicChain::fromUrdfString(arm("package://users_robot/meshes/forearm.STL"), "base_link", "tool0", source)
          .linkCapsules()
          .size(),
      4u);
  std::ofstream((dir_ / "forearm.dae").string()) << "<COLLADA/>";
  source.resolve_mesh = {};
  try {
    KinematicChain::fromUrdfString(arm("file://" + (dir_ / "forearm.dae").string()), "base_link", "tool0", source);
    ADD_FAILURE() << "a COLLADA mesh was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("only STL meshes"), std::string::npos) << e.what();
  }
}

// A side file's capsules replace the geometry; a capsule of a link outside the chain, and a link with collision
// geometry that the file leaves out, are refused naming the file and the link.
TEST_F(LinkCapsules, ASideFileGivesTheCapsulesAndMustCoverEveryLinkWithGeometry) {
  const std::string file = (dir_ / "capsules.yaml").string();
  const auto write = [&](const std::string& text) { std::ofstream(file) << text; };
  write(R"(capsules:
  - {link: base_link, a: [0, 0, 0], b: [0, 0, 0.1], radius: 0.15}
  - {link: link1, a: [0, 0, 0], b: [0, 0, 0.5], radius: 0.08}
  - {link: link2, a: [0, 0, 0], b: [0.8, 0, 0], radius: 0.06}
)");
  const CapsuleSource side = rossini_core::loadCapsuleFile(file);
  const KinematicChain chain = KinematicChain::fromUrdfString(arm("file://" + mesh_), "base_link", "tool0", side);
  ASSERT_EQ(chain.linkCapsules().size(), 3u);
  EXPECT_EQ(chain.linkCapsules()[2].link, "link2");
  EXPECT_DOUBLE_EQ(chain.linkCapsules()[2].radius, 0.06);

  write(R"(capsules:
  - {link: base_link, a: [0, 0, 0], b: [0, 0, 0.1], radius: 0.15}
  - {link: link2, a: [0, 0, 0], b: [0.8, 0, 0], radius: 0.06}
)");
  try {
    KinematicChain::fromUrdfString(arm("file://" + mesh_), "base_link", "tool0", rossini_core::loadCapsuleFile(file));
    ADD_FAILURE() << "link1 without a capsule was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("link 'link1' has collision geometry but no capsule"), std::string::npos)
        << e.what();
  }
  write(R"(capsules:
  - {link: base_link, a: [0, 0, 0], b: [0, 0, 0.1], radius: 0.15}
  - {link: link1, a: [0, 0, 0], b: [0, 0, 0.5], radius: 0.08}
  - {link: link2, a: [0, 0, 0], b: [0.8, 0, 0], radius: 0.06}
  - {link: gripper, a: [0, 0, 0], b: [0, 0, 0.1], radius: 0.05}
)");
  try {
    KinematicChain::fromUrdfString(arm("file://" + mesh_), "base_link", "tool0", rossini_core::loadCapsuleFile(file));
    ADD_FAILURE() << "a capsule of a link outside the chain was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("link 'gripper' is not in the chain"), std::string::npos) << e.what();
  }
  write("capsules:\n  - {link: link1, a: [0, 0], b: [0, 0, 0.5], radius: 0.08}\n");
  try {
    rossini_core::loadCapsuleFile(file);
    ADD_FAILURE() << "a capsule end with two numbers was accepted";
  } catch (const rossini_core::DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << "line 2 named: " << e.what();
  }
}

// rossini's UR10e with the name "capsule" taken off its collision elements (a URDF that does not know rossini's
// convention): every one of its own capsules comes back, and the other capsules (the end spheres) lie inside them.
TEST(UsersUrdf, RossinisUr10eWithoutItsCapsuleNamesGivesItsCapsulesBack) {
  const std::string dir = ROSSINI_DESCRIPTION_DIR;
  const rossini_core::RobotModel model = rossini_core::loadRobotModel(dir, "ur10e");
  std::ifstream in(model.urdf_path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string plain = std::regex_replace(text.str(), std::regex("<collision name=\"[a-z_]*\">"), "<collision>");
  ASSERT_TRUE(KinematicChain::fromUrdfString(plain, model.root_link, model.tip_link).linkCapsules().empty())
      << "the premise: no collision named capsule is left";
  CapsuleSource source;
  source.kind = CapsuleSource::Kind::Collision;
  const rossini_core::RobotModel users = rossini_core::withUrdf(model, plain, "the user's robot_description", source);
  const auto own = model.chain().linkCapsules(), derived = users.chain().linkCapsules();
  ASSERT_GE(derived.size(), own.size());
  for (const auto& c : own) {
    const bool found = std::any_of(derived.begin(), derived.end(), [&](const auto& d) {
      return d.link == c.link && (d.a - c.a).norm() < 1e-9 && (d.b - c.b).norm() < 1e-9 &&
             std::abs(d.radius - c.radius) < 1e-12;
    });
    EXPECT_TRUE(found) << "capsule of " << c.link << " not derived";
  }
  for (const auto& d : derived) {
    const bool inside = std::any_of(own.begin(), own.end(), [&](const auto& c) {
      return c.link == d.link && outside({c.a, c.b, c.radius}, d.a) + d.radius <= 1e-9 &&
             outside({c.a, c.b, c.radius}, d.b) + d.radius <= 1e-9;
    });
    EXPECT_TRUE(inside) << "a derived capsule of " << d.link << " reaches outside rossini's";
  }
  // A URDF whose chain has other joints is refused, naming where it came from.
  const std::string renamed = std::regex_replace(plain, std::regex("elbow_joint"), "elbow");
  try {
    rossini_core::withUrdf(model, renamed, "/robot_description", source);
    ADD_FAILURE() << "a chain with other joint names was accepted";
  } catch (const rossini_core::DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find("/robot_description"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("elbow"), std::string::npos) << e.what();
  }
}

}  // namespace
