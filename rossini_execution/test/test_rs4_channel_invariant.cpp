/// The safety invariant of the RS4 channel (issue 14 item 3), in one process and in lock step, without a ROS
/// master: the simulated depth cameras of the lab cell (rossini_sim::DepthCameraSimulator) render the true robot and
/// the true human at 24 Hz; RS4's core (rossini_rs4::SeparationMonitor) fuses them, and its Separation reaches the
/// execution layer's controller (ExecutionController, shells OFF: RS4 is the only channel) `kRs4Latency` after the
/// frame; the controller's command drives rossini_sim::RobotSimulator (the lab UR10e) at 500 Hz. The nodelets around
/// these cores (clouds and TF, the Separation message) have their own tests (rs4_sim, rs4_inputs, execution_inputs).
///
/// Each seed is one episode: RS4 learns the empty cell (the robot at its start configuration), then the robot goes
/// from one task's goal to another's while an operator walks up to the bench at 0.8-1.6 m/s and reaches over it
/// with the right hand toward a random point at 0.5-1.5 m/s. Checked at every control cycle in which the robot
/// moves (a joint faster than 1e-3 rad/s), against the simulator's ground truth:
///  1. for every moving link, the commanded speed of its point closest to the true human toward him is at most
///     v_max of eq. 3.14 at the true distance and the true human speed toward that point, with ISO/TS 15066's
///     reaction time of this channel: the robot's control period + the age of the separation used + one frame
///     period (the detection is part of T_r); margin 1e-6 m/s;
///  2. no true contact (link capsules against the unpadded human capsules);
///  3. a cycle that used a separation with stop = true commands exactly zero.
/// Counts are printed and written as JUnit properties. `--seeds N --first-seed S` (default 100 from 1); the bench
/// (./rossini bench) runs 1000 more.
///
/// The same episodes measure RS4's detection against the ground truth (issue 14 item 4): on every frame in which
/// the true human is within kNear of the true robot, whether RS4 sees him (a finite d_min) and the error of its
/// d_min and of its smallest per-link distance (the one the rows use) against the true capsule distance. The
/// largest over-estimate of either must stay within the execution layer's separation_distance_margin. A human wholly
/// outside RS4's monitored volume (the cell's bounds) is counted apart: the cell file decides what RS4 watches. A
/// second test runs the lab job's robot goals with no human in the cell: RS4 must never report a human voxel, a stop or
/// an invalid frame there (the robot's own shadows are explained).
#include "rossini_execution/dynamic_planner.h"
#include "rossini_execution/execution_controller.h"

#include "lab_fixture.h"

#include <rossini_core/ssm.h>
#include <rossini_core/statistics.h>
#include <rossini_rs4/separation_monitor.h>
#include <rossini_sim/depth_camera_simulator.h>
#include <rossini_sim/human_simulator.h>
#include <rossini_sim/robot_simulator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace rossini_execution;
using rossini_core::Capsule;
using rossini_core::Vec3;

namespace {

constexpr double kPeriod = 0.002;         ///< [s] 500 Hz control
constexpr double kFramePeriod = 1 / 24.;  ///< [s] the lab cameras' rate
constexpr double kRs4Latency = 0.03;      ///< [s] from a frame to its Separation at the controller
constexpr double kEpisode = 2.5;          ///< [s] after RS4 has learned the empty cell
constexpr double kMoving = 1e-3;          ///< [rad/s]
constexpr double kNear = 2.0;             ///< [m] detection is measured while the true human is this close

int g_seeds = 100;
int g_first_seed = 1;

struct Tally {
  long cycles = 0, moving = 0, rows = 0, violations = 0, contacts = 0, stop_cycles = 0, stop_violations = 0;
  long rs4_rows = 0, rs4_bound = 0, frames = 0;
  double max_ratio = 0.0;          ///< commanded speed toward the true human / its v_max, over moving cycles
  double min_true_distance = 1e9;  ///< [m] link to human while moving
  double rs4_ms = 0.0, render_ms = 0.0;
  std::vector<std::string> first_violations;  ///< per violating seed, its first violation
  // Detection against the ground truth, over the frames with the true human within kNear.
  long near_frames = 0, seen_frames = 0, invalid_near_frames = 0;
  long outside_frames = 0;  ///< within kNear but wholly outside RS4's monitored volume (not counted above)
  std::string first_miss;
  std::vector<double> dmin_error, link_error;  ///< [m] RS4's d_min / smallest link distance - the true distance
  std::string worst_over;                      ///< the frame of the largest per-link over-estimate
};

/// rossini_core::percentile, NaN when there is no value.
double quantile(const std::vector<double>& v, double q) {
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : rossini_core::percentile(v, q);
}

/// Compares one RS4 frame with the true capsules (both in `world`, the robot's unpadded); `volume` is RS4's.
void tallyDetection(const rossini_rs4::SeparationResult& r, const std::vector<Capsule>& robot,
                    const std::vector<Capsule>& human, const rossini_core::Aabb& volume, Tally& T) {
  if (human.empty()) return;
  // Overlapping capsules (a hand reaching into a stopped robot) are a contact: true distance 0, not a depth.
  const double d = std::max(0.0, rossini_core::minimumDistance(robot, human).closest.distance);
  if (d > kNear) return;
  // RS4 monitors the cell's volume only: a human with no part of his capsules' axes in it is not RS4's to see.
  bool inside = false;
  for (const auto& c : human)
    for (int k = 0; k <= 4 && !inside; ++k) inside = volume.contains(c.a + (c.b - c.a) * (k / 4.0));
  if (!inside) {
    ++T.outside_frames;
    return;
  }
  ++T.near_frames;
  if (!r.valid) {
    ++T.invalid_near_frames;  // a stop: the fail-safe side, neither a detection nor a miss
    return;
  }
  if (!std::isfinite(r.min_distance)) {
    if (T.first_miss.empty()) {
      char line[160];
      std::snprintf(line, sizeof line, "stamp %.3f s, true distance %.3f m, %u occupied voxels, %u clusters", r.stamp,
                    d, r.occupied_voxels, r.human_clusters);
      T.first_miss = line;
    }
    return;
  }
  ++T.seen_frames;
  T.dmin_error.push_back(r.min_distance - d);
  double link_d = std::numeric_limits<double>::infinity();
  for (const auto& l : r.links) link_d = std::min(link_d, l.distance);
  if (!std::isfinite(link_d)) return;
  const double e = link_d - d;
  if (T.link_error.empty() || e > *std::max_element(T.link_error.begin(), T.link_error.end())) {
    char line[200];
    std::snprintf(line, sizeof line, "stamp %.3f s: smallest link distance %.3f m, true %.3f m, d_min %.3f m", r.stamp,
                  link_d, d, r.min_distance);
    T.worst_over = line;
  }
  T.link_error.push_back(e);
}

/// One camera: the simulator and its cloud in `world`.
/// One frame of `camera` with `capsules` (in `world`) as RS4 takes it.
rossini_rs4::CameraCloud renderCloud(rossini_sim::DepthCameraSimulator& camera, const std::vector<Capsule>& capsules,
                                     double stamp, const std::string& name) {
  camera.setCapsules(capsules);
  return {name, camera.config().optical_pose.translation(), stamp, camera.renderWorld()};
}

SeparationInput toInput(const rossini_rs4::SeparationResult& r, const rossini_core::KinematicChain& chain) {
  SeparationInput s;
  s.stamp = r.stamp;
  s.valid = r.valid;
  s.stop = r.stop;
  s.reason = r.reason;
  s.delta_s = r.stop ? 0.0 : r.delta_s;
  s.min_distance = r.min_distance;
  s.closest_robot_point = r.closest_robot;
  s.direction = r.direction;
  s.human_speed = r.human_speed;
  for (std::size_t k = 0; k < r.links.size(); ++k) {
    LinkSeparationInput l;
    l.link = chain.linkCapsules()[k].link;
    l.distance = r.links[k].distance;
    l.robot_point = r.links[k].robot_point;
    l.direction = r.links[k].direction;
    s.links.push_back(l);
  }
  return s;
}

/// The controller with RS4 as its only channel (shells off), at the cameras' frame period.
ExecutionControllerOptions rs4OnlyOptions(const rossini_execution_test::Lab& lab) {
  ExecutionControllerOptions o = lab.controllerOptions(kPeriod);
  o.use_shells = false;
  o.use_separation = true;
  o.input_timeout = 0.2;
  o.separation_frame_period = kFramePeriod;
  return o;
}

/// The lab's four depth cameras (built once: the simulators precompute their rays).
std::vector<rossini_sim::DepthCameraSimulator>& labCameras(const rossini_execution_test::Lab& lab) {
  static std::vector<rossini_sim::DepthCameraSimulator> cameras;
  if (cameras.empty())
    for (const auto& spec : lab.cell.cameras)
      cameras.emplace_back(rossini_sim::DepthCameraConfig::fromSpec(spec), lab.cell.static_geometry);
  return cameras;
}

/// RS4's defaults on the lab cell's volume and its cameras' range.
rossini_rs4::MonitorParams labMonitorParams(const rossini_execution_test::Lab& lab) {
  rossini_rs4::MonitorParams mp;
  mp.bounds = lab.cell.bounds;
  for (const auto& spec : lab.cell.cameras) mp.max_range = std::max(mp.max_range, spec.max_range);
  mp.frozen_frames = 0;  // the cameras here are noise-free, and the empty cell repeats its frames exactly
  return mp;
}

/// The robot's unpadded link capsules in `world`.
std::vector<Capsule> worldCapsules(const rossini_core::KinematicChain& chain, const Eigen::Isometry3d& base,
                                   const Eigen::VectorXd& q) {
  std::vector<Capsule> out;
  for (const auto& c : chain.capsules(q)) out.push_back({base * c.a, base * c.b, c.radius});
  return out;
}

/// The controller's inputs at time t [s]: the robot's state and the last separation delivered.
ControlInputs inputsAt(double t, const rossini_sim::RobotSimulator& robot, const std::optional<SeparationInput>& s) {
  ControlInputs in;
  in.time = t;
  in.q = robot.position();
  in.q_dot = robot.velocity();
  in.separation = s;
  return in;
}

double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

void runEpisode(unsigned seed, Tally& T) {
  using Clock = std::chrono::steady_clock;
  static const rossini_execution_test::Lab lab;
  static const rossini_core::KinematicChain chain = lab.model.chain();
  static const rossini_core::HumanModel human_model =
      rossini_core::loadHumanModel(rossini_execution_test::kDescriptionDir + "/human/human.yaml");
  std::mt19937 rng(seed);
  const Eigen::Isometry3d base = lab.arm.base_pose.isometry();

  // Robot: from one task's goal to another's.
  std::vector<Eigen::VectorXd> goals;
  for (const auto& t : lab.cell.tasks)
    if (!t.goals.empty()) goals.push_back(t.goals.back());
  const std::size_t from = std::uniform_int_distribution<std::size_t>(0, goals.size() - 1)(rng);
  std::size_t to = std::uniform_int_distribution<std::size_t>(0, goals.size() - 2)(rng);
  if (to >= from) ++to;
  const ExecutionControllerOptions o = rs4OnlyOptions(lab);
  ExecutionController controller(chain, base, o);
  rossini_sim::RobotSimulator robot(
      rossini_sim::RobotSimulatorConfig::fromModel(lab.model, lab.checker.chain(), 1.0 / kPeriod, 25), goals[from]);
  {
    seedPlanner(seed);
    JointSpacePlanner planner(lab.checker, {1.0, 0.005, true});
    DynamicPlannerOptions po;
    po.qd_max = o.limits.qd_max;
    po.qdd_max = o.limits.qdd_max;
    DynamicPlanner dp(lab.checker, planner, po);
    ASSERT_EQ(dp.start(robot.position(), goals[to]), "") << "seed " << seed;
    controller.follow(dp.trajectory());
  }

  // Operator: walks up to the bench, then reaches over it.
  std::map<std::string, rossini_core::Aabb> areas;
  for (const auto& a : lab.cell.areas) areas[a.id] = a.box;
  rossini_sim::HumanScript script;
  script.start_position = Vec3(uniform(rng, -1.0, 1.0), uniform(rng, -2.0, -1.4), 0.0);
  script.start_yaw = M_PI / 2;
  rossini_sim::HumanSegment walk;
  walk.type = rossini_sim::HumanSegment::Type::WalkTo;
  walk.point = Vec3(uniform(rng, -0.6, 0.6), uniform(rng, -0.85, -0.7), 0.0);
  walk.speed = uniform(rng, 0.8, 1.6);
  rossini_sim::HumanSegment reach;
  reach.type = rossini_sim::HumanSegment::Type::Reach;
  reach.wrist = 'r';
  reach.point = Vec3(walk.point.x() + uniform(rng, -0.4, 0.4), uniform(rng, -0.3, 0.25), uniform(rng, 0.95, 1.4));
  reach.speed = uniform(rng, 0.5, 1.5);
  rossini_sim::HumanSegment stand;
  stand.type = rossini_sim::HumanSegment::Type::Stand;
  stand.duration = 1e9;
  script.segments = {walk, reach, stand};
  rossini_sim::HumanSimulator human(human_model, script, areas);
  const auto no_links = [](const std::string&) { return std::optional<Vec3>(); };

  // RS4 on the lab's four cameras; it learns the empty cell first.
  std::vector<rossini_sim::DepthCameraSimulator>& cameras = labCameras(lab);
  const rossini_rs4::MonitorParams mp = labMonitorParams(lab);
  rossini_rs4::SeparationMonitor rs4(mp);
  auto robotCapsules = [&](const Eigen::VectorXd& q) { return worldCapsules(chain, base, q); };
  auto frame = [&](double stamp, const std::vector<Capsule>& human_capsules) {
    const std::vector<Capsule> robot_capsules = robotCapsules(robot.position());
    std::vector<Capsule> all = robot_capsules;
    all.insert(all.end(), human_capsules.begin(), human_capsules.end());
    const auto t0 = Clock::now();
    std::vector<rossini_rs4::CameraCloud> clouds;
    for (std::size_t c = 0; c < cameras.size(); ++c)
      clouds.push_back(renderCloud(cameras[c], all, stamp, lab.cell.cameras[c].name));
    const auto t1 = Clock::now();
    const rossini_rs4::SeparationResult r = rs4.update(clouds, robot_capsules, stamp);
    tallyDetection(r, robot_capsules, human_capsules, mp.bounds, T);
    T.render_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    T.rs4_ms += std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
    ++T.frames;
    return r;
  };
  double t = 0.0;
  for (int i = 0; i < mp.background_frames; ++i, t += kFramePeriod) frame(t, {});
  ASSERT_TRUE(rs4.backgroundReady());

  std::deque<std::pair<double, SeparationInput>> in_flight;  // (delivery time, separation)
  std::optional<SeparationInput> separation;
  double next_frame = t;
  std::vector<Vec3> previous_joints = human.jointPositions();
  const double end = t + kEpisode;
  bool violated = false;
  while (t < end) {
    const std::vector<Vec3> joints = human.jointPositions();
    const std::vector<Capsule> human_capsules = human_model.capsulesAt(joints);
    if (t >= next_frame - 1e-9) {
      in_flight.emplace_back(t + kRs4Latency, toInput(frame(t, human_capsules), chain));
      next_frame += kFramePeriod;
    }
    while (!in_flight.empty() && in_flight.front().first <= t + 1e-9) {
      separation = in_flight.front().second;
      in_flight.pop_front();
    }
    const ControlOutput out = controller.step(inputsAt(t, robot, separation));
    ++T.cycles;
    for (const auto& p : out.points)
      if (p.name.rfind("rs4:", 0) == 0) ++T.rs4_rows;
    if (out.scaling.binding.rfind("iso:rs4:", 0) == 0) ++T.rs4_bound;
    if (separation && separation->stop) {
      ++T.stop_cycles;
      if (out.q_dot_cmd.norm() != 0.0) ++T.stop_violations;
    }
    const bool moving = out.q_dot_cmd.cwiseAbs().maxCoeff() > kMoving;
    if (moving) {
      ++T.moving;
      // The true human capsules' velocities from the simulator's joints (one step of finite differences).
      std::vector<Vec3> human_velocity;
      for (const auto& spec : human_model.capsules) {
        const std::size_t a = human_model.jointIndex(spec.a), b = human_model.jointIndex(spec.b);
        const Vec3 va = (joints[a] - previous_joints[a]) / kPeriod, vb = (joints[b] - previous_joints[b]) / kPeriod;
        human_velocity.push_back(va.norm() >= vb.norm() ? va : vb);
      }
      rossini_core::SsmParameters ssm = o.ssm;
      ssm.reaction_time += (separation ? t - separation->stamp : 0.0) + kFramePeriod;
      const auto poses = chain.linkPoses(robot.position());
      const auto links = chain.capsules(robot.position());
      std::vector<Capsule> human_root;
      for (const auto& c : human_capsules) human_root.push_back({base.inverse() * c.a, base.inverse() * c.b, c.radius});
      for (std::size_t k = 0; k < links.size(); ++k) {
        const auto& lc = chain.linkCapsules()[k];
        if (lc.segment == rossini_core::LinkCapsule::kRoot) continue;
        const auto best = rossini_core::minimumDistance({links[k]}, human_root);
        const double d = best.closest.distance;
        T.min_true_distance = std::min(T.min_true_distance, d);
        if (d <= 0.0) {
          ++T.contacts;
          continue;
        }
        const Vec3& n = best.closest.direction;
        const auto J =
            chain.pointJacobian(robot.position(), lc.segment, poses[lc.segment].inverse() * best.closest.on_first);
        const double toward = n.dot(J.topRows<3>() * out.q_dot_cmd);
        const double v_h = std::max(0.0, -(base.linear().transpose() * human_velocity[best.second]).dot(n));
        const double v_max = rossini_core::maxRobotSpeed(d, v_h, ssm);
        ++T.rows;
        if (toward > v_max + 1e-6) {
          ++T.violations;
          if (!violated) {
            violated = true;
            double rs4_d = std::numeric_limits<double>::quiet_NaN(), angle = rs4_d, offset = rs4_d;
            for (const auto& l : separation->links)
              if (l.link == lc.link) {
                rs4_d = l.distance;
                angle = std::acos(std::clamp((base.linear() * n).dot(l.direction), -1.0, 1.0)) * 180.0 / M_PI;
                offset = (l.robot_point - base * best.closest.on_first).norm();
              }
            char line[400];
            std::snprintf(line, sizeof line,
                          "seed %u t %.3f s %s: toward %.3f > v_max %.3f m/s at true d %.3f m, v_h %.2f m/s; RS4 (age "
                          "%.3f s): link d %.3f m, its direction %.0f deg and point %.3f m from the true ones, d_min "
                          "%.3f m, %s; alpha %.2f (%s)",
                          seed, t, lc.link.c_str(), toward, v_max, d, v_h, t - separation->stamp, rs4_d, angle, offset,
                          separation->min_distance, separation->valid ? "valid" : separation->reason.c_str(),
                          out.scaling.alpha, out.scaling.binding.c_str());
            T.first_violations.push_back(line);
          }
        }
        if (v_max > 1e-9) T.max_ratio = std::max(T.max_ratio, toward / v_max);
      }
    }
    robot.commandVelocity(std::vector<double>(out.q_dot_cmd.data(), out.q_dot_cmd.data() + out.q_dot_cmd.size()));
    robot.step();
    previous_joints = joints;
    human.step(kPeriod, no_links);
    t += kPeriod;
  }
}

}  // namespace

TEST(Rs4ChannelInvariant, TheTrueHumanNeverSeesTheRobotFasterThanVmax) {
  Tally T;
  const auto start = std::chrono::steady_clock::now();
  for (int s = g_first_seed; s < g_first_seed + g_seeds; ++s) {
    runEpisode(static_cast<unsigned>(s), T);
    if (HasFatalFailure()) return;
    if ((s - g_first_seed + 1) % 20 == 0)
      std::printf(
          "[rs4_channel_invariant] %d/%d seeds, %ld cycles, violations %ld, contacts %ld, stop violations %ld\n",
          s - g_first_seed + 1, g_seeds, T.cycles, T.violations, T.contacts, T.stop_violations);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "[rs4_channel_invariant] seeds %d, cycles %ld (robot moving in %ld), true-human rows checked %ld, violations "
      "%ld, "
      "contacts %ld, RS4 rows %ld (binding alpha in %ld cycles), RS4-stop cycles %ld (non-zero commands %ld), max "
      "speed toward the human / v_max %.3f, min true distance while moving %.3f m, %ld frames (render %.1f ms, RS4 "
      "%.1f ms per frame), %.0f s wall\n",
      g_seeds, T.cycles, T.moving, T.rows, T.violations, T.contacts, T.rs4_rows, T.rs4_bound, T.stop_cycles,
      T.stop_violations, T.max_ratio, T.min_true_distance, T.frames, T.render_ms / std::max(1L, T.frames),
      T.rs4_ms / std::max(1L, T.frames), wall);
  for (const auto& v : T.first_violations) std::printf("[rs4_channel_invariant] violation: %s\n", v.c_str());
  const double seen =
      T.near_frames > T.invalid_near_frames
          ? static_cast<double>(T.seen_frames) / static_cast<double>(T.near_frames - T.invalid_near_frames)
          : 0.0;
  const double worst_over = T.link_error.empty() ? 0.0 : *std::max_element(T.link_error.begin(), T.link_error.end());
  const double worst_dmin_over =
      T.dmin_error.empty() ? 0.0 : *std::max_element(T.dmin_error.begin(), T.dmin_error.end());
  std::printf(
      "[rs4_detection] frames with the true human within %.1f m of the robot and in RS4's volume %ld (and %ld with him "
      "outside it), RS4 invalid in %ld, human seen in %ld of the valid ones (%.2f %%%s%s); RS4 - true distance [m]: "
      "d_min median %.3f, p99 %.3f, largest %.3f; smallest link distance median %.3f, p99 %.3f, largest %.3f (%s); "
      "margin %.4f\n",
      kNear, T.near_frames, T.outside_frames, T.invalid_near_frames, T.seen_frames, 100.0 * seen,
      T.first_miss.empty() ? "" : ", first miss: ", T.first_miss.c_str(), quantile(T.dmin_error, 0.5),
      quantile(T.dmin_error, 0.99), worst_dmin_over, quantile(T.link_error, 0.5), quantile(T.link_error, 0.99),
      worst_over, T.worst_over.c_str(), ExecutionControllerOptions().separation_distance_margin);
  RecordProperty("near_frames", static_cast<int>(T.near_frames));
  RecordProperty("seen_frames", static_cast<int>(T.seen_frames));
  RecordProperty("seeds", g_seeds);
  RecordProperty("cycles", static_cast<int>(T.cycles));
  RecordProperty("rows_checked", static_cast<int>(T.rows));
  RecordProperty("violations", static_cast<int>(T.violations));
  RecordProperty("contacts", static_cast<int>(T.contacts));
  RecordProperty("rs4_bound_cycles", static_cast<int>(T.rs4_bound));
  EXPECT_EQ(T.violations, 0);
  EXPECT_EQ(T.contacts, 0);
  EXPECT_EQ(T.stop_violations, 0);
  EXPECT_GT(T.rs4_bound + T.stop_cycles, 0) << "RS4 never slowed or stopped the robot: the episodes test nothing";
  // Issue 14 item 4: RS4 sees the operator in >= 99.5 % of its valid frames with him within 2 m (and in its volume),
  // and neither its d_min nor its per-link distance exceeds the true one by more than the margin the rows subtract
  // before eq. 3.14.
  EXPECT_GT(T.near_frames, 1000) << "too few frames with the human near the robot to measure detection";
  EXPECT_GE(seen, 0.995);
  EXPECT_LE(worst_over, ExecutionControllerOptions().separation_distance_margin) << T.worst_over;
  EXPECT_LE(worst_dmin_over, ExecutionControllerOptions().separation_distance_margin);
}

/// The lab job's robot goals, every robot task in the cell file's order from home, with nobody in the cell:
/// RS4 on the four cameras must explain every voxel by the background and the robot (no human voxel, no
/// "possibly human" shadow, no stop, no invalid frame), so the RS4 rows never hold the robot.
TEST(Rs4Detection, NoHumanNoStopOverTheLabJob) {
  const rossini_execution_test::Lab lab;
  const rossini_core::KinematicChain chain = lab.model.chain();
  const Eigen::Isometry3d base = lab.arm.base_pose.isometry();
  const ExecutionControllerOptions o = rs4OnlyOptions(lab);
  ExecutionController controller(chain, base, o);
  rossini_sim::RobotSimulator robot(
      rossini_sim::RobotSimulatorConfig::fromModel(lab.model, lab.checker.chain(), 1.0 / kPeriod, 25), lab.arm.home);
  std::vector<rossini_sim::DepthCameraSimulator>& cameras = labCameras(lab);
  rossini_rs4::SeparationMonitor rs4(labMonitorParams(lab));
  long frames = 0, flagged = 0, held = 0, goals_reached = 0;
  std::string first_flag, first_hold;
  auto frame = [&](double stamp) {
    const std::vector<Capsule> robot_capsules = worldCapsules(chain, base, robot.position());
    std::vector<rossini_rs4::CameraCloud> clouds;
    for (std::size_t c = 0; c < cameras.size(); ++c)
      clouds.push_back(renderCloud(cameras[c], robot_capsules, stamp, lab.cell.cameras[c].name));
    return rs4.update(clouds, robot_capsules, stamp);
  };
  double t = 0.0;
  for (int i = 0; i < labMonitorParams(lab).background_frames; ++i, t += kFramePeriod) frame(t);
  ASSERT_TRUE(rs4.backgroundReady());
  std::vector<Eigen::VectorXd> goals;
  for (const auto& task : lab.cell.tasks) goals.insert(goals.end(), task.goals.begin(), task.goals.end());
  goals.push_back(lab.arm.home);
  ASSERT_GT(goals.size(), 10u);
  seedPlanner(1);
  JointSpacePlanner planner(lab.checker, {1.0, 0.005, true});
  DynamicPlannerOptions po;
  po.qd_max = o.limits.qd_max;
  po.qdd_max = o.limits.qdd_max;
  DynamicPlanner dp(lab.checker, planner, po);
  std::deque<std::pair<double, SeparationInput>> in_flight;
  std::optional<SeparationInput> separation;
  double next_frame = t;
  for (const auto& goal : goals) {
    ASSERT_EQ(dp.start(robot.position(), goal), "") << "goal " << goals_reached;
    controller.follow(dp.trajectory());
    const double give_up = t + 30.0;
    bool finished = false;
    while (!finished && t < give_up) {
      if (t >= next_frame - 1e-9) {
        const rossini_rs4::SeparationResult r = frame(t);
        ++frames;
        if (!r.valid || r.stop || r.human_voxels > 0) {
          if (flagged++ == 0) {
            char line[300];
            std::snprintf(line, sizeof line, "t %.3f s: valid %d, stop %d, %u human voxels (with shadows), %s", t,
                          r.valid, r.stop, r.human_voxels, r.reason.c_str());
            first_flag = line;
          }
        }
        in_flight.emplace_back(t + kRs4Latency, toInput(r, chain));
        next_frame += kFramePeriod;
      }
      while (!in_flight.empty() && in_flight.front().first <= t + 1e-9) {
        separation = in_flight.front().second;
        in_flight.pop_front();
      }
      const ControlOutput out = controller.step(inputsAt(t, robot, separation));
      // Before the first separation arrives the controller holds for its missing input, as it must.
      if (separation && (!out.hold_reason.empty() || out.scaling.binding.rfind("iso:rs4:", 0) == 0)) {
        if (held++ == 0) first_hold = out.hold_reason + out.scaling.binding;
      }
      finished = out.finished;
      robot.commandVelocity(std::vector<double>(out.q_dot_cmd.data(), out.q_dot_cmd.data() + out.q_dot_cmd.size()));
      robot.step();
      t += kPeriod;
    }
    ASSERT_TRUE(finished) << "goal " << goals_reached << " not reached in 30 s";
    ++goals_reached;
  }
  std::printf(
      "[rs4_detection] no human, lab job: %ld goals in %.1f s, %ld frames, %ld with a human voxel, a shadow, a stop "
      "or invalid%s%s; %ld control cycles held or bound by RS4 after its first frame\n",
      goals_reached, t, frames, flagged, flagged ? ", the first: " : "", first_flag.c_str(), held);
  RecordProperty("no_human_frames", static_cast<int>(frames));
  RecordProperty("no_human_flagged_frames", static_cast<int>(flagged));
  EXPECT_EQ(flagged, 0) << first_flag;
  EXPECT_EQ(held, 0) << first_hold;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--seeds") g_seeds = std::atoi(argv[i + 1]);
    if (std::string(argv[i]) == "--first-seed") g_first_seed = std::atoi(argv[i + 1]);
  }
  return RUN_ALL_TESTS();
}
