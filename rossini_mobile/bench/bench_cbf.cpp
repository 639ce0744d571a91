// bench_cbf: the cost of one control cycle of the CBF controller of thesis section 6.2 (problem 6.34, warm-started
// OSQP) on the mir100_ur10e model: an operator leads the robot for 60 s at 500 Hz (he walks a square of 2.5 m sides
// facing the robot, R(t) changes every 15 s) and every step() is timed, kinematics and both QPs included. The robot
// integrates the commands ideally (no simulator: the bench times the controller). Prints a table; run by
// ./rossini bench.
#include "rossini_mobile/cbf_controller.h"

#include "../test/cbf_operator.h"

#include <rossini_core/description.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int main() {
  using rossini_core::Vec3;
  const auto model = rossini_core::loadRobotModel(ROSSINI_DESCRIPTION_DIR, "mir100_ur10e");
  const auto human = rossini_core::loadHumanModel(std::string(ROSSINI_DESCRIPTION_DIR) + "/human/human.yaml");
  rossini_mobile::CbfController controller(model, {});
  const double T = controller.options().period;
  Eigen::VectorXd q = model.home, u = Eigen::VectorXd::Zero(8);
  const Vec3 ee = controller.endEffector(q);
  Vec3 at(ee.x() + 1.2, ee.y() - 0.21, 0.0);
  const Vec3 corners[] = {{3.5, -0.2, 0}, {3.5, 2.3, 0}, {1.0, 2.3, 0}, {1.0, -0.2, 0}};
  std::vector<double> all, one_qp, two_qp;
  long iterations = 0;
  int failures = 0;
  std::vector<Vec3> joints = rossini_mobile_test::operatorJoints(human, at, M_PI), before = joints;
  for (int k = 0; k * T < 60.0; ++k) {
    const double t = k * T;
    const Vec3 to = corners[static_cast<int>(t / 15.0) % 4] - at;
    if (to.norm() > 0.02) at += std::min(to.norm(), 0.6 * T) * to.normalized();
    const Vec3 e = controller.endEffector(q);
    before = joints;
    joints = rossini_mobile_test::operatorJoints(human, at, std::atan2(e.y() - at.y(), e.x() - at.x()));
    rossini_mobile::CbfInputs in;
    in.q = q;
    in.u_act = u;
    in.u_des = Eigen::VectorXd::Zero(8);
    in.human =
        rossini_mobile_test::operatorState(human, joints, before, T, std::fmod(t, 30.0) < 15.0 ? 0.8 : 0.65, 0.0);
    const auto t0 = std::chrono::steady_clock::now();
    const rossini_mobile::CbfOutput out = controller.step(in);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    all.push_back(us);
    (out.safety_stage ? two_qp : one_qp).push_back(us);
    iterations += out.iterations;
    if (!out.ok) ++failures;
    q += T * out.q_dot;
    u = out.u;
  }
  auto row = [](const char* what, std::vector<double> v) {
    if (v.empty()) {
      std::printf("| %s | 0 | - | - | - |\n", what);
      return;
    }
    std::sort(v.begin(), v.end());
    std::printf("| %s | %zu | %.1f | %.1f | %.1f |\n", what, v.size(), v[v.size() / 2],
                v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())))], v.back());
  };
  std::printf("CBF controller (6.34) on mir100_ur10e, 8 inputs, %zu link capsules, 500 Hz, 60 s led by an operator\n",
              controller.chain().linkCapsules().size());
  std::printf("| cycle | n | median [us] | p99 [us] | max [us] |\n|---|---|---|---|---|\n");
  row("step(), all cycles", all);
  row("step(), task QP only", one_qp);
  row("step(), safety QP + task QP", two_qp);
  std::printf("mean OSQP iterations per cycle %.1f, %d cycles failed, base travelled to (%.2f, %.2f)\n",
              static_cast<double>(iterations) / static_cast<double>(all.size()), failures, q(0), q(1));
  return failures == 0 ? 0 : 1;
}
