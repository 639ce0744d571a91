// gtests of the RS4 core on synthetic clouds: a sphere-traced depth camera renders boxes (floor, human) and
// the robot's capsules; everything is deterministic (no noise, fixed poses).
#include "rossini_rs4/separation_monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

using rossini_core::Capsule;
using rossini_rs4::binaryMapData;
using rossini_rs4::CameraCloud;
using rossini_rs4::LabelledVoxel;
using rossini_rs4::MonitorParams;
using rossini_rs4::SeparationMonitor;
using rossini_rs4::Vec3;
using rossini_rs4::VoxelLabel;

namespace {

struct Box {
  Vec3 min, max;
};

struct Scene {
  std::vector<Box> boxes;
  std::vector<Capsule> capsules;

  double sdf(const Vec3& p) const {
    double d = std::numeric_limits<double>::infinity();
    for (const Box& b : boxes) {
      const Vec3 c = 0.5 * (b.min + b.max), h = 0.5 * (b.max - b.min);
      const Vec3 q = (p - c).cwiseAbs() - h;
      d = std::min(d, q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0));
    }
    for (const Capsule& c : capsules)
      d = std::min(d, rossini_core::closestPointOnSegment(p, c.a, c.b).distance - c.radius);
    return d;
  }
};

/// A pinhole depth camera (w x h rays, horizontal fov 1.2 rad) sphere-tracing the scene; NaN where nothing is hit.
CameraCloud render(const Scene& scene, const std::string& name, const Vec3& origin, const Vec3& look_at, double stamp,
                   int w = 160, int h = 120, double max_range = 6.0) {
  CameraCloud cloud;
  cloud.camera = name;
  cloud.origin = origin;
  cloud.stamp = stamp;
  const Vec3 z = (look_at - origin).normalized();
  const Vec3 x = z.cross(Vec3::UnitZ()).normalized();
  const Vec3 y = z.cross(x);
  const double f = 0.5 * w / std::tan(0.6);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const Vec3 dir = (f * z + (u + 0.5 - 0.5 * w) * x + (v + 0.5 - 0.5 * h) * y).normalized();
      double t = 0.0;
      bool hit = false;
      for (int i = 0; i < 400 && t < max_range; ++i) {
        const double d = scene.sdf(origin + t * dir);
        if (d < 1e-4) {
          hit = true;
          break;
        }
        t += d;
      }
      const float nan = std::numeric_limits<float>::quiet_NaN();
      cloud.points.push_back(hit ? Eigen::Vector3f((origin + t * dir).cast<float>()) : Eigen::Vector3f(nan, nan, nan));
    }
  return cloud;
}

// The room: floor, four walls and a ceiling, so that every ray returns (a ray without a return tells nothing).
const Box kFloor{{-2.0, -2.0, -0.05}, {2.0, 2.0, 0.0}};
const std::vector<Box> kWalls = {{{-2.05, -2.0, 0.0}, {-2.0, 2.0, 3.0}},
                                 {{2.0, -2.0, 0.0}, {2.05, 2.0, 3.0}},
                                 {{-2.0, -2.05, 0.0}, {2.0, -2.0, 3.0}},
                                 {{-2.0, 2.0, 0.0}, {2.0, 2.05, 3.0}},
                                 {{-2.0, -2.0, 3.0}, {2.0, 2.0, 3.05}}};
const Capsule kRobot{{0.0, 0.0, 0.2}, {0.0, 0.0, 1.2}, 0.1};

/// The human: a box whose face toward the robot is at x = near_x.
Box human(double near_x) { return {{near_x, -0.2, 0.1}, {near_x + 0.3, 0.2, 1.7}}; }

MonitorParams params() {
  MonitorParams p;
  p.bounds.min = Vec3(-1.5, -1.5, -0.1);
  p.bounds.max = Vec3(1.5, 1.5, 2.0);
  p.background_frames = 2;
  p.min_cluster_size = 10;
  p.frozen_frames = 0;  // these cameras are noise-free: a static scene repeats its frames exactly
  return p;
}

struct Camera {
  std::string name;
  Vec3 origin, look_at;
};

// Two cameras behind the robot (like the lab cell's): the human's shadow falls away from the robot.
const std::vector<Camera> kBehindRobot = {{"cam_a", {-1.4, 1.2, 1.9}, {0.6, 0.0, 0.8}},
                                          {"cam_b", {-1.4, -1.2, 1.9}, {0.6, 0.0, 0.8}}};

std::vector<CameraCloud> renderAll(Scene scene, const std::vector<Camera>& cams, double stamp) {
  scene.boxes.insert(scene.boxes.end(), kWalls.begin(), kWalls.end());
  std::vector<CameraCloud> out;
  for (const auto& c : cams) out.push_back(render(scene, c.name, c.origin, c.look_at, stamp));
  return out;
}

/// Learns the background from the empty scene (floor + robot), then returns the monitor.
void learn(SeparationMonitor& m, const std::vector<Camera>& cams, double& t) {
  Scene empty{{kFloor}, {kRobot}};
  for (int i = 0; i < m.params().background_frames; ++i) {
    const auto& r = m.update(renderAll(empty, cams, t), {kRobot}, t);
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(r.stop);
    EXPECT_NE(r.reason.find("learning the background"), std::string::npos) << r.reason;
    t += 1.0 / 24.0;
  }
  EXPECT_TRUE(m.backgroundReady());
}

const double kVoxelDiagonal = std::sqrt(3.0) * 0.05;

}  // namespace

TEST(SeparationMonitor, EmptyCellAfterLearningIsValidWithoutHuman) {
  SeparationMonitor m(params());
  double t = 0.0;
  learn(m, kBehindRobot, t);
  const auto& r = m.update(renderAll(Scene{{kFloor}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_FALSE(r.stop) << r.reason;
  EXPECT_EQ(r.human_voxels, 0u);
  EXPECT_TRUE(std::isinf(r.min_distance));
  EXPECT_GT(r.robot_voxels, 0u);
  EXPECT_GT(r.background_voxels, 0u);
  EXPECT_GT(r.max_robot_speed, 0.0);
  EXPECT_DOUBLE_EQ(r.delta_s, 1.0);
}

TEST(SeparationMonitor, HumanBoxAtKnownDistance) {
  const MonitorParams p = params();
  SeparationMonitor m(p);
  double t = 0.0;
  learn(m, kBehindRobot, t);
  for (double near_x : {0.45, 0.65, 0.9}) {
    const auto& r = m.update(renderAll(Scene{{kFloor, human(near_x)}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
    t += 1.0 / 24.0;
    const double truth = near_x - kRobot.radius;  // surface-to-surface distance [m]
    ASSERT_TRUE(r.valid) << r.reason;
    EXPECT_FALSE(r.stop) << r.reason;
    EXPECT_GT(r.human_voxels, 50u);
    // d_min between voxel centres: within one voxel (diagonal) of the truth, less the padding.
    EXPECT_LE(r.min_distance, truth + kVoxelDiagonal) << "near_x " << near_x;
    EXPECT_GE(r.min_distance, truth - p.robot_padding - kVoxelDiagonal) << "near_x " << near_x;
    EXPECT_NEAR(r.direction.norm(), 1.0, 1e-6);  // voxel centres are float
    EXPECT_GT(r.direction.x(), 0.8);             // robot -> human is +x
    EXPECT_NEAR((r.closest_human - r.closest_robot).norm(), r.min_distance, 1e-6);
    EXPECT_NEAR(r.max_robot_speed, rossini_core::maxRobotSpeed(r.min_distance, r.human_speed, p.ssm), 1e-12);
  }
}

TEST(SeparationMonitor, EveryLinkGetsItsClosestHumanVoxel) {
  // The robot of two capsules: the column (kRobot) and a short arm pointing away from the human (-x). Per link,
  // the distance is from the closest human voxel centre to the padded capsule's surface: within half a voxel
  // diagonal of the true surface distance less the padding; the closest link's entry is RS4's closest pair's
  // region (not farther than d_min by more than a voxel diagonal), and its direction is robot -> human (+x).
  const MonitorParams p = params();
  const Capsule arm{{-0.2, 0.0, 1.2}, {-0.6, 0.0, 1.2}, 0.06};
  SeparationMonitor m(p);
  double t = 0.0;
  Scene empty{{kFloor}, {kRobot, arm}};
  for (int i = 0; i < p.background_frames; ++i) {
    m.update(renderAll(empty, kBehindRobot, t), {kRobot, arm}, t);
    t += 1.0 / 24.0;
  }
  ASSERT_TRUE(m.backgroundReady());
  const double near_x = 0.6;
  const auto& r = m.update(renderAll(Scene{{kFloor, human(near_x)}, {kRobot, arm}}, kBehindRobot, t), {kRobot, arm}, t);
  ASSERT_TRUE(r.valid) << r.reason;
  ASSERT_EQ(r.links.size(), 2u);
  const double column_truth = near_x - kRobot.radius - p.robot_padding;
  EXPECT_NEAR(r.links[0].distance, column_truth, 0.5 * kVoxelDiagonal);
  EXPECT_GT(r.links[0].direction.x(), 0.8);
  EXPECT_NEAR(r.links[0].direction.norm(), 1.0, 1e-9);
  EXPECT_NEAR((r.links[0].human_point - r.links[0].robot_point).norm(), r.links[0].distance, 1e-6);
  // the arm's nearest point is its root end (x = -0.2): the human face is 0.8 m from it in x
  const double arm_truth = near_x + 0.2 - arm.radius - p.robot_padding;
  EXPECT_GE(r.links[1].distance, arm_truth - 0.5 * kVoxelDiagonal);
  EXPECT_GT(r.links[1].distance, r.links[0].distance + 0.1);
  EXPECT_LE(r.links[0].distance, r.min_distance + kVoxelDiagonal);
  // no human: every link's distance is +inf
  const auto& none = m.update(renderAll(empty, kBehindRobot, t + 1.0), {kRobot, arm}, t + 1.0);
  ASSERT_EQ(none.links.size(), 2u);
  EXPECT_TRUE(std::isinf(none.links[0].distance) && std::isinf(none.links[1].distance));
}

// A moving arm is rendered where it was when each cloud was taken. With only the latest joint state its points lie
// outside the padded capsules: a "human" touching the robot, and RS4 stopped it (the Whirlpool arm, 15 % of
// frames). The capsules where it was while the clouds were taken (`swept`) make those voxels robot voxels.
TEST(SeparationMonitor, TheSweptRobotKeepsAFastArmsOwnPointsFromBeingHuman) {
  const MonitorParams p = params();
  const Capsule arm_then{{0.1, 0.0, 1.2}, {0.7, 0.0, 1.2}, 0.08};  // where the clouds saw the arm
  const Capsule arm_now{{0.1, 0.0, 1.2}, {0.7, 0.35, 1.2}, 0.08};  // where the latest joint state puts it
  SeparationMonitor m(p);
  double t = 0.0;
  for (int i = 0; i < p.background_frames; ++i) {
    m.update(renderAll(Scene{{kFloor}, {kRobot, arm_then}}, kBehindRobot, t), {kRobot, arm_then}, t);
    t += 1.0 / 24.0;
  }
  ASSERT_TRUE(m.backgroundReady());
  const auto clouds = renderAll(Scene{{kFloor}, {kRobot, arm_then}}, kBehindRobot, t);
  const auto& latest_only = m.update(clouds, {kRobot, arm_now}, t);
  ASSERT_TRUE(latest_only.valid) << latest_only.reason;
  EXPECT_GT(latest_only.human_voxels, 0u) << "the premise: the arm's own points are taken for a human";
  EXPECT_TRUE(latest_only.stop) << "and they touch the robot";
  const auto& swept = m.update(clouds, {kRobot, arm_now}, t, {kRobot, arm_then});
  ASSERT_TRUE(swept.valid) << swept.reason;
  EXPECT_EQ(swept.human_voxels, 0u);
  EXPECT_FALSE(swept.stop) << swept.reason;
  ASSERT_EQ(swept.links.size(), 2u) << "the per-link clearances are those of the robot itself";
  // a real human 0.6 m from the column is still seen with the swept arm
  const auto& human_there = m.update(renderAll(Scene{{kFloor, human(-0.9)}, {kRobot, arm_then}}, kBehindRobot, t + 0.1),
                                     {kRobot, arm_now}, t + 0.1, {kRobot, arm_then});
  EXPECT_GT(human_there.human_voxels, 50u);
  EXPECT_TRUE(std::isfinite(human_there.min_distance));
}

// A surface that no camera saw while the background was learned (the robot hid it) is no human when the cell's
// geometry has it: here a crate 0.6 m from the column, absent from the learning frames.
TEST(SeparationMonitor, TheCellsStaticGeometryIsBackgroundEvenWhereItWasNotSeen) {
  const Box crate{{0.5, -0.3, 0.0}, {0.9, 0.3, 0.6}};
  rossini_core::GeometrySpec crate_spec;
  crate_spec.id = "crate";
  crate_spec.type = rossini_core::GeometrySpec::Type::Box;
  crate_spec.size = crate.max - crate.min;
  crate_spec.pose.xyz = 0.5 * (crate.min + crate.max);
  for (const bool known : {false, true}) {
    SCOPED_TRACE(known ? "crate in the static geometry" : "crate unknown");
    MonitorParams p = params();
    if (known) p.static_geometry = {crate_spec};
    SeparationMonitor m(p);
    double t = 0.0;
    learn(m, kBehindRobot, t);
    const auto& r = m.update(renderAll(Scene{{kFloor, crate}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
    ASSERT_TRUE(r.valid) << r.reason;
    if (known) {
      EXPECT_EQ(r.human_voxels, 0u);
      EXPECT_TRUE(std::isinf(r.min_distance));
    } else {
      EXPECT_GT(r.human_voxels, 20u) << "the premise: a surface not seen while learning is a human";
    }
    // a human on the other side is seen either way
    const auto& h =
        m.update(renderAll(Scene{{kFloor, crate, human(-0.9)}, {kRobot}}, kBehindRobot, t + 0.1), {kRobot}, t + 0.1);
    EXPECT_GT(h.human_voxels, 50u);
  }
}

// clear_bbx: a crate stood in the cell while the background was learned and hid whatever is there; clearing the box
// around it makes what is seen there count again (as human), and once the crate is gone the box is empty. The cell's
// static geometry in the box stays background; a bad box or a background still being learned is refused.
TEST(SeparationMonitor, ClearingTheBackgroundInABoxShowsWhatWasLearnedThere) {
  const Box crate{{0.5, -0.3, 0.0}, {0.9, 0.3, 0.6}};
  const Vec3 lo(0.3, -0.5, 0.05), hi(1.1, 0.5, 0.8);  // the crate and its dilation (2 voxels), above the floor
  const MonitorParams p = params();
  {
    SeparationMonitor learning(p);
    EXPECT_THROW(learning.clearBackground(lo, hi), std::logic_error);
  }
  SeparationMonitor m(p);
  double t = 0.0;
  const Scene with_crate{{kFloor, crate}, {kRobot}}, empty{{kFloor}, {kRobot}};
  for (int i = 0; i < p.background_frames; ++i, t += 0.1) m.update(renderAll(with_crate, kBehindRobot, t), {kRobot}, t);
  ASSERT_TRUE(m.backgroundReady());
  const auto& learned = m.update(renderAll(with_crate, kBehindRobot, t), {kRobot}, t);
  ASSERT_TRUE(learned.valid) << learned.reason;
  EXPECT_EQ(learned.human_voxels, 0u) << "the premise: the crate was learned as background";

  EXPECT_THROW(m.clearBackground(hi, lo), std::invalid_argument);
  EXPECT_THROW(m.clearBackground(Vec3(0.3, std::nan(""), 0.05), hi), std::invalid_argument);
  EXPECT_EQ(m.clearBackground(Vec3(-0.6, -0.2, 1.0), Vec3(-0.4, 0.2, 1.2)), 0u) << "a box of observed free space";
  const std::size_t cleared = m.clearBackground(lo, hi);
  EXPECT_GT(cleared, 20u);
  EXPECT_EQ(m.clearBackground(lo, hi), 0u) << "cleared twice";
  t += 0.1;
  const auto& seen = m.update(renderAll(with_crate, kBehindRobot, t), {kRobot}, t);
  ASSERT_TRUE(seen.valid) << seen.reason;
  EXPECT_GT(seen.human_voxels, 20u) << "what stands in the cleared box is no longer explained by the background";
  // The crate taken away: a person standing where it stood would have been hidden by the background; now the floor
  // it hid while learning (under it and in its shadow, away from the cameras at x = -1.4) counts as human (a stop)
  // until the cell is learned again.
  t += 0.1;
  const auto& gone = m.update(renderAll(empty, kBehindRobot, t), {kRobot}, t);
  ASSERT_TRUE(gone.valid) << gone.reason;
  EXPECT_GT(gone.human_voxels, 0u);
  for (const auto& v : m.labelledVoxels())
    if (v.label == rossini_rs4::VoxelLabel::Human) {
      EXPECT_LT(v.centre.z(), 0.1) << "a human voxel above the floor: " << v.centre.transpose();
      EXPECT_GT(v.centre.x(), 0.4) << "a human voxel off the crate's footprint and shadow: " << v.centre.transpose();
    }
  m.resetBackground();
  for (int i = 0; i < p.background_frames; ++i, t += 0.1) m.update(renderAll(empty, kBehindRobot, t), {kRobot}, t);
  const auto& relearned = m.update(renderAll(empty, kBehindRobot, t), {kRobot}, t);
  ASSERT_TRUE(relearned.valid) << relearned.reason;
  EXPECT_EQ(relearned.human_voxels, 0u);

  // The same crate as the cell's static geometry: background whatever is cleared.
  rossini_core::GeometrySpec crate_spec;
  crate_spec.id = "crate";
  crate_spec.type = rossini_core::GeometrySpec::Type::Box;
  crate_spec.size = crate.max - crate.min;
  crate_spec.pose.xyz = 0.5 * (crate.min + crate.max);
  MonitorParams known = p;
  known.static_geometry = {crate_spec};
  SeparationMonitor k(known);
  t = 0.0;
  learn(k, kBehindRobot, t);
  k.clearBackground(lo, hi);
  const auto& still = k.update(renderAll(with_crate, kBehindRobot, t), {kRobot}, t);
  ASSERT_TRUE(still.valid) << still.reason;
  EXPECT_EQ(still.human_voxels, 0u) << "the static crate was cleared";
}

TEST(SeparationMonitor, HumanOccludingPartOfTheRobot) {
  // Camera A looks at the robot through the human; camera B sees the gap from the side and camera C the far
  // side of the robot (without C, the voxels behind the robot for B in A's human shadow are seen by no camera
  // and rightly count as possibly human).
  const std::vector<Camera> cams = {{"cam_a", {1.6, 0.0, 1.5}, {0.0, 0.0, 0.7}},
                                    {"cam_b", {0.3, -1.6, 1.5}, {0.3, 0.0, 0.7}},
                                    {"cam_c", {-1.4, 1.2, 1.9}, {0.0, 0.0, 0.7}}};
  const MonitorParams p = params();
  SeparationMonitor m(p);
  double t = 0.0;
  learn(m, cams, t);
  const std::uint32_t robot_alone = m.update(renderAll(Scene{{kFloor}, {kRobot}}, cams, t), {kRobot}, t).robot_voxels;
  t += 1.0 / 24.0;
  const auto& r = m.update(renderAll(Scene{{kFloor, human(0.5)}, {kRobot}}, cams, t), {kRobot}, t);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_FALSE(r.stop) << r.reason << "; closest human voxel " << r.closest_human.transpose() << ", robot voxel "
                       << r.closest_robot.transpose();
  EXPECT_EQ(r.robot_voxels, robot_alone);  // robot voxels come from the kinematics, occluded or not
  const double truth = 0.5 - kRobot.radius;
  EXPECT_LE(r.min_distance, truth + kVoxelDiagonal);
  EXPECT_GE(r.min_distance, truth - p.robot_padding - kVoxelDiagonal);

  // With camera A alone, the human's shadow reaches the robot: occluded voxels count as human (worst case).
  const std::vector<Camera> only_a = {cams[0]};
  SeparationMonitor single(p);
  double t2 = 0.0;
  learn(single, only_a, t2);
  const auto& s = single.update(renderAll(Scene{{kFloor, human(0.5)}, {kRobot}}, only_a, t2), {kRobot}, t2);
  ASSERT_TRUE(s.valid) << s.reason;
  EXPECT_GT(s.occluded_voxels, 0u);
  EXPECT_LE(s.min_distance, p.contact_distance < 0 ? kVoxelDiagonal * 1.001 : p.contact_distance);
  EXPECT_TRUE(s.stop);
  EXPECT_LT(s.min_distance, r.min_distance);
  bool any_occluded_label = false;
  for (const auto& v : single.labelledVoxels()) any_occluded_label |= v.label == rossini_rs4::VoxelLabel::Occluded;
  EXPECT_TRUE(any_occluded_label);
}

TEST(SeparationMonitor, ContactStopsAndIsReleasedWhenSeparated) {
  SeparationMonitor m(params());
  double t = 0.0;
  learn(m, kBehindRobot, t);
  const auto& touch = m.update(renderAll(Scene{{kFloor, human(0.1)}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
  t += 1.0 / 24.0;
  EXPECT_TRUE(touch.valid) << touch.reason;
  EXPECT_TRUE(touch.stop);
  EXPECT_TRUE(touch.contact);
  EXPECT_DOUBLE_EQ(touch.delta_s, 0.0);
  EXPECT_NE(touch.reason.find("contact"), std::string::npos) << touch.reason;
  const auto& apart = m.update(renderAll(Scene{{kFloor, human(0.8)}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
  EXPECT_TRUE(apart.valid);
  EXPECT_FALSE(apart.stop) << apart.reason;
  EXPECT_GT(apart.delta_s, 0.0);
}

TEST(SeparationMonitor, HumanLeavingClearsTheVoxelsWithinTheDecayTime) {
  const MonitorParams p = params();
  SeparationMonitor m(p);
  double t = 0.0;
  learn(m, kBehindRobot, t);
  EXPECT_GT(m.update(renderAll(Scene{{kFloor, human(0.6)}, {kRobot}}, kBehindRobot, t), {kRobot}, t).human_voxels, 50u);
  // The next frame without the human: nothing is left (rebuilt per update, so within one frame <= decay_time).
  t += 1.0 / 24.0;
  const auto& gone = m.update(renderAll(Scene{{kFloor}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
  EXPECT_LE(1.0 / 24.0, p.decay_time);
  EXPECT_TRUE(gone.valid);
  EXPECT_EQ(gone.human_voxels, 0u);
  EXPECT_TRUE(std::isinf(gone.min_distance));
  // A camera whose last cloud (with the human) is older than decay_time is not fused and gives fail-safe.
  auto clouds = renderAll(Scene{{kFloor, human(0.6)}, {kRobot}}, kBehindRobot, t);
  clouds[1].stamp = t - p.decay_time - 0.01;
  const auto& stale = m.update(clouds, {kRobot}, t);
  EXPECT_FALSE(stale.valid);
  EXPECT_TRUE(stale.stop);
  EXPECT_NE(stale.reason.find("camera cam_b"), std::string::npos) << stale.reason;
}

TEST(SeparationMonitor, NanAndInfPointsAreIgnored) {
  SeparationMonitor a(params()), b(params());
  double ta = 0.0, tb = 0.0;
  learn(a, kBehindRobot, ta);
  learn(b, kBehindRobot, tb);
  auto clouds = renderAll(Scene{{kFloor, human(0.6)}, {kRobot}}, kBehindRobot, ta);
  const auto& clean = a.update(clouds, {kRobot}, ta);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for (auto& c : clouds)
    for (int i = 0; i < 500; ++i) {
      c.points.emplace_back(inf, 0.0f, 1.0f);
      c.points.emplace_back(0.5f, -inf, nan);
      c.points.emplace_back(nan, nan, nan);
    }
  const auto& dirty = b.update(clouds, {kRobot}, tb);
  EXPECT_EQ(dirty.valid, clean.valid);
  EXPECT_EQ(dirty.occupied_voxels, clean.occupied_voxels);
  EXPECT_EQ(dirty.occluded_voxels, clean.occluded_voxels);
  EXPECT_EQ(dirty.human_voxels, clean.human_voxels);
  EXPECT_DOUBLE_EQ(dirty.min_distance, clean.min_distance);
}

TEST(SeparationMonitor, OctreeHoldsTheOccupiedVoxels) {
  SeparationMonitor m(params());
  double t = 0.0;
  learn(m, kBehindRobot, t);
  const auto& r = m.update(renderAll(Scene{{kFloor, human(0.6)}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
  std::size_t occupied = 0;
  for (auto it = m.octree().begin_leafs(), end = m.octree().end_leafs(); it != end; ++it)
    if (m.octree().isNodeOccupied(*it)) occupied += static_cast<std::size_t>(std::pow(8, 16 - it.getDepth()));
  EXPECT_EQ(occupied, r.occupied_voxels);
  EXPECT_DOUBLE_EQ(m.octree().getResolution(), 0.05);
  EXPECT_GT(m.memoryUsage(), 0u);
}

// The map as RS4 publishes it (rossini_msgs/Octomap, octomap_msgs/Octomap's layout): its bytes decode with octomap's
// own reader into the same tree, the human's voxels occupied and the free space around them not.
TEST(SeparationMonitor, TheBinaryMapDecodesIntoTheSameOccupancy) {
  SeparationMonitor m(params());
  double t = 0.0;
  learn(m, kBehindRobot, t);
  const auto& r = m.update(renderAll(Scene{{kFloor, human(0.6)}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
  ASSERT_GT(r.human_voxels, 0u);
  const std::vector<std::int8_t> data = binaryMapData(m.octree());
  ASSERT_FALSE(data.empty());
  octomap::OcTree decoded(m.octree().getResolution());
  std::stringstream in(std::string(data.begin(), data.end()), std::ios::in | std::ios::binary);
  decoded.readBinaryData(in);
  std::size_t leaves = 0;
  for (auto it = m.octree().begin_leafs(), end = m.octree().end_leafs(); it != end; ++it) {
    ++leaves;
    const octomap::OcTreeNode* n = decoded.search(it.getKey(), it.getDepth());
    ASSERT_NE(n, nullptr) << "a leaf at " << it.getCoordinate() << " is missing after decoding";
    EXPECT_EQ(decoded.isNodeOccupied(n), m.octree().isNodeOccupied(*it)) << it.getCoordinate();
  }
  EXPECT_GT(leaves, 0u);
  EXPECT_EQ(decoded.getNumLeafNodes(), m.octree().getNumLeafNodes());
  std::size_t human = 0;
  for (const LabelledVoxel& v : m.labelledVoxels()) {
    if (v.label != VoxelLabel::Human) continue;
    ++human;
    const octomap::OcTreeNode* n = decoded.search(v.centre.x(), v.centre.y(), v.centre.z());
    ASSERT_NE(n, nullptr) << "human voxel " << v.centre.transpose() << " not in the decoded map";
    EXPECT_TRUE(decoded.isNodeOccupied(n)) << "human voxel " << v.centre.transpose();
  }
  EXPECT_GT(human, 0u);
  EXPECT_EQ(std::string(m.octree().getTreeType()), "OcTree");
}

TEST(SeparationMonitor, FrozenCameraIsNotFusedUntilItsDataChanges) {
  MonitorParams p = params();
  p.frozen_frames = 3;
  SeparationMonitor m(p);
  double t = 0.0;
  learn(m, kBehindRobot, t);  // two identical frames: below frozen_frames
  const Scene empty{{kFloor}, {kRobot}};
  const auto& walked_in = m.update(renderAll(Scene{{kFloor, human(0.6)}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
  EXPECT_TRUE(walked_in.valid) << walked_in.reason;
  t += 1.0 / 24.0;
  const auto still = renderAll(empty, kBehindRobot, t);  // he left: the first of the clouds that will repeat
  EXPECT_TRUE(m.update(still, {kRobot}, t).valid);
  // The same clouds fused again at a later update (same stamps, no new frame) are not a repeat.
  EXPECT_TRUE(m.update(still, {kRobot}, t + 0.01).valid);
  // cam_a's driver re-stamps that frame; cam_b is alive (in a real camera, its depth noise changes every frame).
  auto restamped = [&](double stamp, float jitter) {
    auto c = renderAll(empty, kBehindRobot, stamp);
    c[0].points = still[0].points;
    c[1].points[0].x() += jitter;
    return c;
  };
  t += 1.0 / 24.0;
  const auto& second = m.update(restamped(t, 1e-3f), {kRobot}, t);
  EXPECT_TRUE(second.valid) << "two identical clouds are below frozen_frames: " << second.reason;
  t += 1.0 / 24.0;
  const auto& r = m.update(restamped(t, 2e-3f), {kRobot}, t);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.stop);
  EXPECT_NE(r.reason.find("camera cam_a: frozen, 3 clouds in a row"), std::string::npos) << r.reason;
  EXPECT_EQ(r.reason.find("cam_b"), std::string::npos) << r.reason;
  // The human walks in again: cam_a's data change, it is fused again and sees him.
  t += 1.0 / 24.0;
  const auto& back = m.update(renderAll(Scene{{kFloor, human(0.6)}, {kRobot}}, kBehindRobot, t), {kRobot}, t);
  EXPECT_TRUE(back.valid) << back.reason;
  EXPECT_GT(back.human_voxels, 0u);
  // Off (params()' 0): repeated clouds with new stamps are fused.
  SeparationMonitor m_off(params());
  double t_off = 0.0;
  learn(m_off, kBehindRobot, t_off);
  for (int i = 0; i < 5; ++i, t_off += 1.0 / 24.0) {
    auto same = still;
    for (auto& c : same) c.stamp = t_off;
    EXPECT_TRUE(m_off.update(same, {kRobot}, t_off).valid);
  }
}

TEST(SeparationMonitor, InvalidParametersAreRejected) {
  MonitorParams p = params();
  p.resolution = 0.0;
  EXPECT_THROW(SeparationMonitor{p}, std::invalid_argument);
  p = params();
  p.bounds.max.x() = p.bounds.min.x();
  EXPECT_THROW(SeparationMonitor{p}, std::invalid_argument);
  p = params();
  p.frozen_frames = 1;  // every cloud would be "frozen"
  EXPECT_THROW(SeparationMonitor{p}, std::invalid_argument);
}

// A restarted RS4 must not learn the cell it sees then, with the operator in it, as its background: it takes over
// the background learned at the start (writeBackgroundFile / readBackgroundFile) and sees him at once.
TEST(SeparationMonitor, ARestoredBackgroundKeepsTheHumanThatAFreshLearningWouldHide) {
  const MonitorParams p = params();
  SeparationMonitor first(p);
  double t = 0.0;
  learn(first, kBehindRobot, t);
  const std::string path = ::testing::TempDir() + "rs4_background_test.bin";
  rossini_rs4::writeBackgroundFile(path, first.background(), "run-1");
  const Scene with_human{{kFloor, human(0.65)}, {kRobot}};

  SeparationMonitor relearned(p);  // restarted without the file: learns the operator as background
  for (int i = 0; i < p.background_frames; ++i) relearned.update(renderAll(with_human, kBehindRobot, t), {kRobot}, t);
  const auto& blind = relearned.update(renderAll(with_human, kBehindRobot, t), {kRobot}, t);
  EXPECT_LT(blind.human_voxels, 10u) << "the operator learned as background is not seen";

  const auto file = rossini_rs4::readBackgroundFile(path);
  ASSERT_TRUE(file.has_value());
  EXPECT_EQ(file->first, "run-1");
  SeparationMonitor restored(p);
  restored.restoreBackground(file->second);
  EXPECT_TRUE(restored.backgroundReady());
  const auto& r = restored.update(renderAll(with_human, kBehindRobot, t), {kRobot}, t);
  ASSERT_TRUE(r.valid) << r.reason;
  EXPECT_GT(r.human_voxels, 50u);
  EXPECT_LE(r.min_distance, 0.65 - kRobot.radius + kVoxelDiagonal);

  MonitorParams coarse = p;  // another grid: refused, naming the mismatch
  coarse.resolution = 0.1;
  SeparationMonitor other(coarse);
  try {
    other.restoreBackground(file->second);
    ADD_FAILURE() << "a background of another grid was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grid"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(other.backgroundReady());

  EXPECT_FALSE(rossini_rs4::readBackgroundFile(path + ".missing").has_value());
  {  // a truncated file is refused, naming it
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  }
  try {
    rossini_rs4::readBackgroundFile(path);
    ADD_FAILURE() << "a truncated file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}
