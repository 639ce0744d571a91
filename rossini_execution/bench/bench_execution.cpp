// bench_execution: the cost of the execution layer's cores on the lab cell's UR10e-class arm: one scaling
// solve (3.16) with its control points, the protective stop's braking envelope at its most expensive, and a
// whole ExecutionController cycle (every control cycle, 500 Hz),
// TOPP-RA of a planned path, RRT-Connect plans around a human (lab and section 3.5 scenes), one horizon
// check (Alg. 4), one replan-and-merge (Alg. 5), and the timing of a 500 Hz loop running the controller on
// this machine. Prints a table; run by ./rossini bench.
#include "rossini_execution/braking_envelope.h"
#include "rossini_execution/dynamic_planner.h"
#include "rossini_execution/execution_controller.h"
#include "rossini_execution/trajectory_scaler.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace rossini_execution;
using Clock = std::chrono::steady_clock;

namespace {
double us(Clock::time_point a) { return std::chrono::duration<double, std::micro>(Clock::now() - a).count(); }
void row(const char* what, std::vector<double> v, const char* unit, double scale) {
  std::sort(v.begin(), v.end());
  std::printf("| %s | %zu | %.2f | %.2f | %.2f |\n", what, v.size(), v[v.size() / 2] / scale,
              v[v.size() * 9 / 10] / scale, v.back() / scale);
  (void)unit;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ROSSINI_DESCRIPTION_DIR;
  const auto cell = rossini_core::loadCell(dir + "/cells/lab.yaml", dir);
  const auto& arm = cell.robot("arm");
  const auto model = rossini_core::loadRobotModel(dir, arm.model);
  CollisionChecker checker(model.chain(), arm.base_pose.isometry(), cell.static_geometry, 0.01);
  const Eigen::VectorXd a = cell.task("4").goals.back(), b = cell.task("8").goals.back();
  const rossini_core::Vec3 p = arm.base_pose.isometry() * checker.chain().tipPose((a + b) / 2).translation();
  const std::vector<rossini_core::Capsule> hand{
      {p - rossini_core::Vec3(0.25, 0, 0), p + rossini_core::Vec3(0.25, 0, 0), 0.06}};
  seedPlanner(1);

  std::printf(
      "\n## Execution layer cores (lab cell, UR10e-class arm)\n\n| measurement | runs | median | p90 | max "
      "|\n|---|---|---|---|---|\n");
  // Scaling: control points against 12 human capsules + the closed-form solve.
  std::vector<rossini_core::Capsule> body;
  std::vector<rossini_core::Vec3> vel;
  for (int k = 0; k < 12; ++k) {
    body.push_back({p + rossini_core::Vec3(0.3, 0.05 * k, 0), p + rossini_core::Vec3(0.3, 0.05 * k, 0.3), 0.06});
    vel.push_back(rossini_core::Vec3(-0.5, 0, 0));
  }
  ScalingLimits limits;
  limits.qd_max = Eigen::VectorXd::Constant(6, 3.14);
  limits.qd_min = -limits.qd_max;
  limits.qdd_max = Eigen::VectorXd::Constant(6, 6.28);
  limits.qdd_min = -limits.qdd_max;
  const TrajectoryScaler scaler(limits);
  const auto ssm = rossini_core::ssmPreset("table4_3");
  std::vector<double> cp, solve;
  for (int k = 0; k < 2000; ++k) {
    auto t0 = Clock::now();
    ScalingInput in;
    in.points = controlPoints(checker.chain(), a, body, vel, ssm);
    cp.push_back(us(t0));
    in.q_prime = (b - a).normalized();
    in.s_dot = 1.0;
    in.q_dot = in.q_prime * 0.5;
    t0 = Clock::now();
    const auto r = scaler.solve(in);
    solve.push_back(us(t0));
    if (r.alpha < -1) return 1;
  }
  row("control points: 6 links x 12 human capsules [us]", cp, "us", 1.0);
  row("scaling solve (3.16), closed form [us]", solve, "us", 1.0);
  // Planning and time parametrization.
  checker.setHumanCapsules(hand);
  JointSpacePlanner planner(checker, {2.0, 0.005, true});
  std::vector<double> plan, topp, horizon;
  DynamicPlannerOptions o;
  o.qd_max = limits.qd_max;
  o.qdd_max = limits.qdd_max;
  for (int k = 0; k < 20; ++k) {
    auto t0 = Clock::now();
    const auto r = planner.plan(a, b);
    plan.push_back(us(t0));
    if (!r.success) continue;
    t0 = Clock::now();
    const auto law = TimedPath::compute(rossini_core::BlendedPath(r.waypoints, 0.05), o.qd_max, o.qdd_max, 0.005);
    topp.push_back(us(t0));
  }
  DynamicPlanner dp(checker, planner, o);
  if (dp.start(a, b).empty())
    for (int k = 0; k < 200; ++k) {
      auto t0 = Clock::now();
      dp.update(0.0, false);
      horizon.push_back(us(t0));
    }
  row("RRT-Connect plan around a human + simplification [ms]", plan, "ms", 1000.0);
  if (!topp.empty()) row("TOPP-RA of the planned path, 0.005 grid [ms]", topp, "ms", 1000.0);
  if (!horizon.empty()) row("horizon check, 20 configurations (Alg. 4) [us]", horizon, "us", 1.0);

  // Alg. 5: a hand appears at the tool position of 0.6 T while the robot is at 0.1 T; the update that
  // replans and merges is timed.
  std::vector<double> merge;
  for (int k = 0; k < 20; ++k) {
    checker.setHumanCapsules({});
    DynamicPlanner d(checker, planner, o);
    if (!d.start(a, b).empty()) continue;
    const double T = d.endTime();
    const rossini_core::Vec3 h = arm.base_pose.isometry() * checker.chain().tipPose(d.position(0.6 * T)).translation();
    checker.setHumanCapsules({{h - rossini_core::Vec3(0.08, 0, 0), h + rossini_core::Vec3(0.08, 0, 0), 0.04}});
    const auto t0 = Clock::now();
    const auto u = d.update(0.1 * T, false);
    if (u.replanned) merge.push_back(us(t0));
  }
  if (!merge.empty())
    row("replan and merge: horizon hit, RRT-Connect, blend, TOPP-RA (Alg. 5) [ms]", merge, "ms", 1000.0);

  // Section 3.5 scene: the PRBT from q_i to q_f with the operator's arm in the sweep.
  {
    const auto prbt_cell = rossini_core::loadCell(dir + "/cells/prbt_bench.yaml", dir);
    const auto& prbt = prbt_cell.robot("arm");
    const auto prbt_model = rossini_core::loadRobotModel(dir, prbt.model);
    CollisionChecker pc(prbt_model.chain(), prbt.base_pose.isometry(), prbt_cell.static_geometry, 0.01);
    const Eigen::VectorXd qi = prbt_cell.task("2").goals.back(), qf = prbt_cell.task("1").goals.back();
    // the operator's forearm across the middle of the sweep (world -x side, flange height)
    pc.setHumanCapsules({{rossini_core::Vec3(-0.75, -0.1, 1.05), rossini_core::Vec3(-0.35, 0.1, 1.15), 0.06}});
    JointSpacePlanner pp(pc, {2.0, 0.005, true});
    std::vector<double> pt;
    int failed = 0;
    for (int k = 0; k < 20; ++k) {
      const auto t0 = Clock::now();
      const auto r = pp.plan(qi, qf);
      if (r.success)
        pt.push_back(us(t0));
      else
        ++failed;
    }
    if (!pt.empty())
      row("RRT-Connect plan, section 3.5 scene (PRBT q_i -> q_f, arm in the sweep) [ms]", pt, "ms", 1000.0);
    if (failed) std::printf("(section 3.5 scene: %d of 20 plans failed)\n", failed);
  }

  // The protective stop's braking envelope at its most expensive: the arm at 2 rad/s on three joints (0.32 rad
  // of braking each, sampled every 0.02 rad) beside the 12 capsules, so that the bound does not rule it out.
  {
    StoppingPerformance perf;
    perf.deceleration = limits.qdd_max;
    perf.reaction_time = 0.002;
    const BrakingEnvelope envelope(perf, HumanMotionBound{}, ssm, 6);
    Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
    v.head<3>().setConstant(2.0);
    std::vector<double> check;
    int samples = 0;
    for (int k = 0; k < 500; ++k) {
      const auto t0 = Clock::now();
      const EnvelopeCheck r = envelope.check(checker.chain(), a, v, body, vel, 0.004);
      check.push_back(us(t0));
      samples = r.samples;
    }
    char what[128];
    std::snprintf(what, sizeof what,
                  "BrakingEnvelope check, 2 rad/s on 3 joints beside 12 capsules, %d samples (worst case) [us]",
                  samples);
    row(what, check, "us", 1.0);
  }

  // One ExecutionController cycle (inputs check, control points, (3.16), braking envelope, s update) with 12 capsules.
  ExecutionControllerOptions co;
  co.limits = limits;
  co.limits.T_r = 0.002;
  co.ssm = ssm;
  checker.setHumanCapsules({});
  DynamicPlanner d(checker, planner, o);
  if (d.start(a, b).empty()) {
    ExecutionController controller(model.chain(), arm.base_pose.isometry(), co);
    controller.follow(d.trajectory());
    ControlInputs in;
    in.q = a;
    in.q_dot = Eigen::VectorXd::Zero(6);
    in.separation = SeparationInput::clear(0.0);
    HumanShells shells;
    shells.valid = true;
    shells.capsules = body;
    shells.velocities = vel;
    in.shells = shells;
    std::vector<double> step;
    for (int k = 0; k < 2000; ++k) {
      const auto t0 = Clock::now();
      const auto out = controller.step(in);
      step.push_back(us(t0));
      if (out.s < 0) return 1;
      if (controller.s() >= d.endTime()) controller.follow(d.trajectory());
    }
    row("ExecutionController cycle: 6 control points x 12 capsules [us]", step, "us", 1.0);

    // A 500 Hz loop on this machine (no real-time kernel, default scheduler): absolute deadlines every
    // 2 ms, one controller cycle each; lateness of the wake-up and the period between wake-ups.
    std::vector<double> late, period;
    timespec next;
    clock_gettime(CLOCK_MONOTONIC, &next);
    auto last = Clock::now();
    for (int k = 0; k < 2500; ++k) {
      next.tv_nsec += 2000000;
      if (next.tv_nsec >= 1000000000) next.tv_nsec -= 1000000000, ++next.tv_sec;
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
      timespec now;
      clock_gettime(CLOCK_MONOTONIC, &now);
      late.push_back(((now.tv_sec - next.tv_sec) * 1e9 + (now.tv_nsec - next.tv_nsec)) / 1e3);
      const auto wake = Clock::now();
      if (k > 0) period.push_back(std::chrono::duration<double, std::micro>(wake - last).count());
      last = wake;
      controller.step(in);
      if (controller.s() >= d.endTime()) controller.follow(d.trajectory());
    }
    row("500 Hz loop: wake-up lateness [us]", late, "us", 1.0);
    row("500 Hz loop: period [ms] (nominal 2)", period, "ms", 1000.0);
  }
  return 0;
}
