// bench_predictable: the Optimizer of thesis section 6.1.3 on the mobile_predictable cell (mpo500_ur10e, q_i -> q_f
// without the obstacles, 4 control points: base, upper arm, forearm, wrist 3): the time of Alg. 9 lines 3-4 (the
// trajectory and the tubes) per plan, and of one control cycle (problem (6.10) by branch and bound) along the whole
// trajectory, without an operator and with one who walks up to the platform's path, stands there and leaves (12 s), for
// a confident and an unconfident lambda_h. Prints a table; run by ./rossini bench.
#include "rossini_mobile/predictable_optimizer.h"

#include <rossini_core/description.h>
#include <rossini_core/kinematics.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

}  // namespace

int main() {
  using rossini_core::Vec3;
  using Clock = std::chrono::steady_clock;
  const std::string dir = ROSSINI_DESCRIPTION_DIR;
  const auto cell = rossini_core::loadCell(dir + "/cells/mobile_predictable.yaml", dir);
  const auto model = rossini_core::loadRobotModel(dir, cell.robot("arm").model);
  const auto chain = model.chain();
  const Eigen::VectorXd qi = cell.robot("arm").home, qf = cell.task("1").goals.front();
  std::vector<std::size_t> capsules;
  for (const char* link : {"base_link", "upper_arm_link", "forearm_link", "wrist_3_link"})
    capsules.push_back(rossini_mobile::capsuleIndex(chain, link));

  std::printf("predictable planner (6.1.3), mpo500_ur10e q_i -> q_f, 4 control points, 500 Hz cycles\n");
  std::printf(
      "| lambda_h [m] | operator | plan (traj. + tubes) [ms] | cycles | stops | QPs/cycle max | "
      "cycle median [us] | p99 [us] | max [us] |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const double lambda : {0.4, 0.05}) {
    rossini_mobile::CubeTubeOptions o;
    o.max_edge = lambda;
    o.min_edge = std::min(0.02, lambda);
    const auto p0 = Clock::now();
    const rossini_mobile::PredictablePlan plan =
        rossini_mobile::makePredictablePlan(chain, {qi, qf}, model.accelerationLimits(), capsules, {}, o);
    const double plan_ms = std::chrono::duration<double, std::milli>(Clock::now() - p0).count();
    for (const bool operator_walks : {false, true}) {
      rossini_mobile::PredictableOptimizer opt(chain, plan.points, model.accelerationLimits(), {});
      opt.reset(qi);
      const double dt = opt.options().period;
      std::vector<double> us;
      int stops = 0, max_qps = 0;
      const double end = operator_walks ? 12.0 : plan.trajectory->duration() + 0.5;
      for (double t = 0.0; t < end; t += dt) {
        rossini_mobile::PredictableInput in = rossini_mobile::nominalInput(*plan.trajectory, t);
        if (operator_walks) {  // as test_predictable_optimizer: to 0.05 m of the platform, stands 1.5-6 s, leaves
          const double in_t = std::clamp(t - 0.5, 0.0, 1.0), out_t = std::clamp(t - 6.0, 0.0, 1.0);
          const Vec3 where(2.0, -2.0 + 1.5 * in_t - 1.5 * out_t, 0.0);
          const Vec3 velocity(0.0, (t > 0.5 && t < 1.5) ? 1.5 : (t > 6.0 && t < 7.0) ? -1.5 : 0.0, 0.0);
          in.human = {rossini_core::Capsule{where + Vec3(0, 0, 0.1), where + Vec3(0, 0, 1.6), 0.2}};
          in.human_velocities = {velocity};
        }
        const auto c0 = Clock::now();
        const rossini_mobile::PredictableOutput out = opt.step(in);
        us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - c0).count());
        stops += out.stopped ? 1 : 0;
        max_qps = std::max(max_qps, out.qp_solves);
      }
      std::printf("| %.2f | %s | %.1f | %zu | %d | %d | %.0f | %.0f | %.0f |\n", lambda,
                  operator_walks ? "blocks the path 1.5-6 s" : "none", plan_ms, us.size(), stops, max_qps,
                  percentile(us, 0.5), percentile(us, 0.99), percentile(us, 1.0));
    }
  }
  return 0;
}
