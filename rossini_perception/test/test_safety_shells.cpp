// Safety shells: speed growth, fusion with RS4 human voxels (every voxel covered in seeded synthetic
// frames where the tracked skeleton is off by up to 4 cm and a carried object sticks out), the
// conservative envelope of a stale skeleton, and the robot shells' speed padding.
#include "rossini_perception/safety_shells.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>

using namespace rossini_perception;
using rossini_core::Vec3;

namespace {

const std::string kDir = ROSSINI_DESCRIPTION_DIR;

/// RS4-like voxel centres of a set of capsules: the centres of the `voxel`-sized grid cells whose centre
/// is within (radius + half a voxel) of an axis (a voxel is marked when the body touches it).
std::vector<Vec3> voxelize(const std::vector<rossini_core::Capsule>& caps, double voxel) {
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (const auto& c : caps) {
    lo = lo.cwiseMin(c.a.cwiseMin(c.b) - Vec3::Constant(c.radius + voxel));
    hi = hi.cwiseMax(c.a.cwiseMax(c.b) + Vec3::Constant(c.radius + voxel));
  }
  std::vector<Vec3> out;
  for (double x = std::floor(lo.x() / voxel) * voxel + voxel / 2; x < hi.x(); x += voxel)
    for (double y = std::floor(lo.y() / voxel) * voxel + voxel / 2; y < hi.y(); y += voxel)
      for (double z = std::floor(lo.z() / voxel) * voxel + voxel / 2; z < hi.z(); z += voxel) {
        const Vec3 p(x, y, z);
        for (const auto& c : caps)
          if (rossini_core::closestPointOnSegment(p, c.a, c.b).distance <= c.radius + voxel / 2) {
            out.push_back(p);
            break;
          }
      }
  return out;
}

}  // namespace

TEST(HumanShells, RadiusGrowsWithSpeed) {
  auto model = rossini_core::loadHumanModel(kDir + "/human/human.yaml");
  HumanShells::Params p;
  p.latency = 0.04;
  p.reaction_time = 0.1;
  p.padding = 0.02;
  HumanShells shells(model, p);
  const auto pos = model.neutralPositions();
  std::vector<Vec3> vel(pos.size(), Vec3::Zero());
  vel[model.jointIndex("r_wrist")] = Vec3(1.0, 0.0, 0.0);
  const auto s = shells.update(pos, vel);
  ASSERT_EQ(s.size(), model.capsules.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& spec = model.capsules[i];
    const bool moving = spec.a == "r_wrist" || spec.b == "r_wrist";
    EXPECT_NEAR(s[i].capsule.radius, spec.radius + 0.02 + (moving ? 1.0 * 0.14 : 0.0), 1e-12) << spec.name;
    EXPECT_EQ(s[i].id, spec.name);
  }
  EXPECT_THROW(shells.update(std::vector<Vec3>(3), {}), std::invalid_argument);
}

TEST(HumanShells, FusedShellsContainEveryVoxel) {
  auto model = rossini_core::loadHumanModel(kDir + "/human/human.yaml");
  HumanShells shells(model, HumanShells::Params{});
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int frames = 0;
  std::size_t voxels_total = 0;
  for (int frame = 0; frame < 20; ++frame) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Vec3(u(rng), -0.85 + 0.3 * u(rng), 0.0);
    pose.rotate(Eigen::AngleAxisd(M_PI * u(rng), Vec3::UnitZ()));
    auto truth = model.neutralPositions(pose);
    // Raise the right wrist and hand toward the bench in half of the frames.
    if (frame % 2) {
      truth[model.jointIndex("r_wrist")] += pose.linear() * Vec3(0.25, 0.0, 0.2);
      truth[model.jointIndex("r_hand")] += pose.linear() * Vec3(0.35, 0.0, 0.3);
    }
    // Tracking error of up to 4 cm per joint (non-safe input); the voxels come from the true body.
    std::vector<Vec3> tracked = truth;
    for (auto& t : tracked) t += 0.04 * Vec3(u(rng), u(rng), u(rng)) / std::sqrt(3.0);
    auto body = model.capsulesAt(truth);
    // A carried box 0.4 m beyond the hand in every third frame: voxels far from every limb.
    if (frame % 3 == 0) {
      const Vec3 c = truth[model.jointIndex("r_hand")] + pose.linear() * Vec3(0.4, 0.0, 0.0);
      body.push_back(rossini_core::Capsule{c, c + Vec3(0, 0, 0.1), 0.06});
    }
    const auto voxels = voxelize(body, 0.05);
    const std::vector<Vec3> vel(tracked.size(), Vec3::Zero());
    shells.fuseVoxels(voxels, tracked, vel);
    const auto s = shells.update(tracked, vel);
    EXPECT_TRUE(shellsContain(s, voxels)) << "frame " << frame;
    ++frames;
    voxels_total += voxels.size();
  }
  std::printf("[ shells   ] %d frames, %zu voxels, every voxel inside a shell\n", frames, voxels_total);
  // Without voxels the enlargement is cleared.
  const auto pos = model.neutralPositions();
  shells.fuseVoxels({}, pos, {});
  for (double d : shells.enlargement()) EXPECT_EQ(d, 0.0);
  EXPECT_EQ(shells.update(pos, {}).size(), model.capsules.size());
}

TEST(HumanShells, StaleEnvelopeIsConservative) {
  auto model = rossini_core::loadHumanModel(kDir + "/human/human.yaml");
  HumanShells::Params p;
  HumanShells shells(model, p);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vec3(0.3, -0.9, 0.0);
  auto body = model.capsulesAt(model.neutralPositions(pose));
  body.push_back(rossini_core::Capsule{Vec3(1.2, 0.5, 1.0), Vec3(1.2, 0.5, 1.1), 0.05});  // second cluster
  const auto voxels = voxelize(body, 0.05);
  const double age = 0.2;
  const auto env = shells.staleEnvelope(voxels, age);
  ASSERT_EQ(env.size(), 2u);
  EXPECT_TRUE(shellsContain(env, voxels));
  // Conservative: every point within max_human_speed * (age + reaction_time) + padding of a voxel is inside.
  const double growth = p.max_human_speed * (age + p.reaction_time) + p.padding;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> reach;
  for (const auto& v : voxels) {
    Vec3 d(u(rng), u(rng), u(rng));
    reach.push_back(v + growth * d.normalized());
  }
  EXPECT_TRUE(shellsContain(env, reach, 1e-9));
  EXPECT_TRUE(shells.staleEnvelope({}, age).empty());
  EXPECT_EQ(env[0].id, "envelope_0");
}

TEST(VoxelEnvelope, ClustersBySingleLinkage) {
  std::vector<Vec3> pts{Vec3(0, 0, 0), Vec3(0.09, 0, 0), Vec3(0.18, 0, 0), Vec3(1, 0, 0)};
  const auto env = voxelEnvelope(pts, 0.1, 0.0, "c");
  ASSERT_EQ(env.size(), 2u);
  EXPECT_TRUE(shellsContain(env, pts, 1e-9));
  EXPECT_NEAR(env[1].capsule.radius, 0.0, 1e-12);  // the lone point
  EXPECT_THROW(voxelEnvelope(pts, 0.0, 0.0, "c"), std::invalid_argument);
}

TEST(RobotShells, SpeedPaddingFromJacobians) {
  const auto cell = rossini_core::loadCell(kDir + "/cells/lab.yaml", kDir);
  const auto& inst = cell.robot("arm");
  const auto model = rossini_core::loadRobotModel(kDir, inst.model);
  RobotShells::Params p;
  p.latency = 0.01;
  p.reaction_time = 0.1;
  p.padding = 0.01;
  const Eigen::Isometry3d base = inst.base_pose.isometry();
  RobotShells robot("arm", model.chain(), base, p);
  const Eigen::VectorXd q = inst.home;
  const auto rest = robot.update(q, Eigen::VectorXd());
  const auto lc = model.chain().linkCapsules();
  ASSERT_EQ(rest.size(), lc.size());
  const auto ref = model.chain().capsules(q);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    EXPECT_NEAR(rest[i].capsule.radius, lc[i].radius + 0.01, 1e-12);
    EXPECT_TRUE(rest[i].capsule.a.isApprox(base * ref[i].a, 1e-12));
    EXPECT_EQ(rest[i].id, "arm/" + lc[i].link);
  }
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(q.size());
  qd[0] = 1.0;  // shoulder pan 1 rad/s
  const double h = 1e-6;
  const auto moving = robot.update(q, qd);
  const auto ahead = robot.update(q + h * qd, Eigen::VectorXd());
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const Vec3 va = (ahead[i].capsule.a - rest[i].capsule.a) / h, vb = (ahead[i].capsule.b - rest[i].capsule.b) / h;
    const double speed = std::max(va.norm(), vb.norm());
    EXPECT_NEAR(moving[i].velocity.norm(), speed, 1e-4) << moving[i].id;
    EXPECT_NEAR(moving[i].capsule.radius, lc[i].radius + 0.01 + speed * 0.11, 1e-5) << moving[i].id;
  }
  Eigen::VectorXd bad = q;
  bad[1] = std::nan("");
  EXPECT_THROW(robot.update(bad, qd), std::invalid_argument);
  EXPECT_THROW(robot.update(q, Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

#ifdef HAVE_ROSSINI_SIM
#include <rossini_sim/depth_camera_simulator.h>
#include <rossini_sim/human_simulator.h>

// Frames recorded from the simulated lab cell: the human of a walk-in + work_at script seen by the four
// depth cameras (depth noise 2 mm + 2.5 mm/m^2 z^2). RS4's human voxels are stood in for by the 5 cm
// voxel centres of the returns within 3 cm of the true human capsules; the tracked skeleton is the true
// one with 5 mm noise. Every voxel centre must be inside the fused shells, and inside the stale envelope, in every
// frame.
TEST(HumanShells, RecordedSimFramesContainEveryVoxel) {
  const auto cell = rossini_core::loadCell(kDir + "/cells/lab.yaml", kDir);
  const auto model = rossini_core::loadHumanModel(kDir + "/human/human.yaml");
  std::map<std::string, rossini_core::Aabb> boxes;
  for (const auto& a : cell.areas) boxes[a.id] = a.box;
  rossini_sim::HumanScript script;
  script.start_position = Vec3(-1.5, -1.3, 0.0);
  rossini_sim::HumanSegment walk;
  walk.type = rossini_sim::HumanSegment::Type::WalkTo;
  walk.point = Vec3(-0.8, -0.85, 0.0);
  walk.speed = 1.2;
  rossini_sim::HumanSegment work;
  work.type = rossini_sim::HumanSegment::Type::WorkAt;
  work.area = "1";
  work.duration = 6.0;
  work.motion.amplitude = 0.05;
  work.motion.period = 2.0;
  script.segments = {walk, work};
  rossini_sim::HumanSimulator sim(model, script, boxes);
  std::vector<rossini_sim::DepthCameraSimulator> cameras;
  for (const auto& c : cell.cameras) {
    auto cfg = rossini_sim::DepthCameraConfig::fromSpec(c);
    cfg.noise_stddev = 0.002;
    cfg.noise_quadratic = 0.0025;
    cfg.seed = static_cast<std::uint32_t>(cameras.size() + 1);
    cameras.emplace_back(cfg, cell.static_geometry);
  }
  HumanShells shells(model, HumanShells::Params{});
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.005);
  const double dt = 1.0 / 240.0, voxel = 0.05;
  int frames = 0;
  std::size_t total = 0;
  std::vector<std::uint8_t> buffer;
  for (long k = 0; sim.time() < 8.0; ++k) {
    sim.step(dt, [](const std::string&) { return std::optional<Vec3>(); });
    const auto vel = std::vector<Vec3>(model.joints.size(), Vec3::Zero());
    if (k % 60 != 0) continue;  // a frame every 0.25 s
    const auto truth = sim.capsules();
    std::set<std::array<long, 3>> cells;
    for (auto& cam : cameras) {
      cam.setCapsules(truth);
      buffer.assign(static_cast<std::size_t>(cam.width() * cam.height()) * 12, 0);
      cam.render(buffer.data(), 12);
      const Eigen::Isometry3d pose = cam.config().optical_pose;
      for (int i = 0; i < cam.width() * cam.height(); ++i) {
        float xyz[3];
        std::memcpy(xyz, buffer.data() + static_cast<std::size_t>(i) * 12, sizeof xyz);
        if (!std::isfinite(xyz[2])) continue;
        const Vec3 p = pose * Vec3(xyz[0], xyz[1], xyz[2]);
        bool human = false;
        for (const auto& c : truth)
          if (rossini_core::closestPointOnSegment(p, c.a, c.b).distance <= c.radius + 0.03) human = true;
        if (human)
          cells.insert({static_cast<long>(std::floor(p.x() / voxel)), static_cast<long>(std::floor(p.y() / voxel)),
                        static_cast<long>(std::floor(p.z() / voxel))});
      }
    }
    std::vector<Vec3> voxels;
    for (const auto& c : cells) voxels.push_back((Vec3(c[0], c[1], c[2]) + Vec3::Constant(0.5)) * voxel);
    auto tracked = sim.jointPositions();
    for (auto& t : tracked) t += Vec3(noise(rng), noise(rng), noise(rng));
    shells.fuseVoxels(voxels, tracked, vel);
    EXPECT_TRUE(shellsContain(shells.update(tracked, vel), voxels)) << "frame at t = " << sim.time();
    EXPECT_TRUE(shellsContain(shells.staleEnvelope(voxels, 0.1), voxels)) << "stale envelope, t = " << sim.time();
    ++frames;
    total += voxels.size();
  }
  EXPECT_GE(frames, 30);
  EXPECT_GT(total, 30u * 50u);
  std::printf("[ shells   ] %d simulated 4-camera frames, %zu human voxels, every voxel inside a shell\n", frames,
              total);
}
#endif
