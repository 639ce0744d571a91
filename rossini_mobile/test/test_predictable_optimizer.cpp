/// gtests of the Optimizer of thesis section 6.1.3 (rossini_mobile/predictable_optimizer.h): the branch and bound of
/// problem (6.10) against the enumeration of every cube choice (random problems and the optimizer's own problems), the
/// closed loop along q_i -> q_f of the mobile_predictable cell inside the tubes, the ISO/TS 15066 rows recomputed
/// independently over randomized operators, section 6.1.4's operators against chapter 3's scaling (and how far a
/// vanishing tube reduces to it), and the refusals.
#include <rossini_mobile/predictable_optimizer.h>

#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>
#include <rossini_core/path.h>
#include <rossini_core/ssm.h>
#include <rossini_execution/dynamic_planner.h>
#include <rossini_execution/execution_controller.h>
#include <rossini_execution/time_parametrization.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace {

using rossini_mobile::PredictableControlPoint;
using rossini_mobile::PredictableInput;
using rossini_mobile::PredictableOptimizer;
using rossini_mobile::PredictableOptions;
using rossini_mobile::PredictableOutput;
using rossini_mobile::TimeLaw;
using rossini_mobile::TrajectoryClock;
using rossini_mobile::TubeQp;
using rossini_mobile::TubeQpSolution;
using rossini_mobile::TubeQpSolver;
using rossini_mobile::Vec3;

/// Every combination of one entry per control point, each leaf solved cold; the best feasible one.
TubeQpSolution enumerate(const TubeQp& p, const rossini_core::QpSettings& settings, int* leaves = nullptr) {
  TubeQpSolution best;
  std::vector<std::size_t> choice(p.points.size(), 0);
  int count = 0;
  std::function<void(std::size_t)> walk = [&](std::size_t i) {
    if (i == p.points.size()) {
      ++count;
      const TubeQpSolution leaf = TubeQpSolver::solveLeaf(p, choice, settings);
      if (leaf.feasible && (!best.feasible || leaf.cost < best.cost)) best = leaf;
      return;
    }
    for (std::size_t j = 0; j < p.points[i].lower.size(); ++j) {
      choice[i] = j;
      walk(i + 1);
    }
  };
  walk(0);
  if (leaves) *leaves = count;
  return best;
}

/// u satisfies the box, the ISO rows and the chosen cube of every control point (tolerance [m | m/s]).
void expectSatisfies(const TubeQp& p, const TubeQpSolution& s, double tol) {
  ASSERT_TRUE(s.feasible);
  EXPECT_TRUE((s.u.array() >= p.lower.array() - tol).all() && (s.u.array() <= p.upper.array() + tol).all());
  if (p.iso_rows.rows() > 0) {
    EXPECT_TRUE(((p.iso_rows * s.u - p.iso_limits).array() <= tol).all());
  }
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const Vec3 d = p.points[i].rows * s.u;
    const std::size_t j = s.choice.at(i);
    EXPECT_TRUE((d.array() >= p.points[i].lower[j].array() - tol).all() &&
                (d.array() <= p.points[i].upper[j].array() + tol).all())
        << "control point " << i << " outside its chosen cube " << j;
  }
}

/// Random problems of (6.10)'s shape: 5 inputs, 3 control points with 1-4 cubes each (some not containing the
/// current position), 0-2 ISO rows.
TubeQp randomProblem(std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::uniform_int_distribution<int> cubes(1, 4), isos(0, 2);
  TubeQp p;
  const int n = 5;
  p.target = Eigen::VectorXd::NullaryExpr(n, [&] { return 2.0 * uni(rng); });
  p.lower = Eigen::VectorXd::Constant(n, -1.0);
  p.upper = Eigen::VectorXd::Constant(n, 1.0);
  const int m = isos(rng);
  p.iso_rows = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return uni(rng); });
  p.iso_limits = Eigen::VectorXd::NullaryExpr(m, [&] { return 0.5 * (uni(rng) + 1.0); });
  for (int i = 0; i < 3; ++i) {
    rossini_mobile::TubeDisjunction d;
    d.rows = Eigen::Matrix<double, 3, Eigen::Dynamic>::NullaryExpr(3, n, [&] { return uni(rng); });
    const int k = cubes(rng);
    for (int j = 0; j < k; ++j) {
      const Vec3 centre(uni(rng), uni(rng), uni(rng));
      const double half = 0.2 + 0.5 * (uni(rng) + 1.0) / 2.0;
      d.lower.push_back((centre.array() - half).matrix());
      d.upper.push_back((centre.array() + half).matrix());
      d.cube.push_back(static_cast<std::size_t>(j));
    }
    p.points.push_back(d);
  }
  return p;
}

TEST(TubeQpSolver, MatchesTheEnumerationOfTheBinariesOnRandomProblems) {
  std::mt19937 rng(61);
  const rossini_core::QpSettings settings{1e-8, 1e-8, 20000, 0.0, true};
  TubeQpSolver solver(5, 2, 3, settings, 512);
  int feasible = 0, branched = 0, leaves_total = 0, solves_total = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const TubeQp p = randomProblem(rng);
    int leaves = 0;
    const TubeQpSolution reference = enumerate(p, settings, &leaves);
    const TubeQpSolution bb = solver.solve(p);
    ASSERT_TRUE(bb.complete) << "trial " << trial;
    ASSERT_EQ(bb.feasible, reference.feasible) << "trial " << trial << ": " << bb.message;
    leaves_total += leaves;
    solves_total += bb.qp_solves;
    if (!bb.feasible) continue;
    ++feasible;
    branched += bb.qp_solves > 1 ? 1 : 0;
    EXPECT_NEAR(bb.cost, reference.cost, 1e-5 * (1.0 + reference.cost)) << "trial " << trial;
    expectSatisfies(p, bb, 1e-6);
  }
  std::printf("300 random problems: %d feasible, %d needed branching; %d QPs by branch and bound against %d leaves\n",
              feasible, branched, solves_total, leaves_total);
  EXPECT_GT(feasible, 100);
  EXPECT_GT(branched, 30) << "the problems should exercise the branching, not only the root relaxation";
  EXPECT_LT(solves_total, leaves_total);
}

TEST(TubeQpSolver, RefusesInconsistentProblems) {
  TubeQpSolver solver(5, 2, 3, {}, 64);
  std::mt19937 rng(3);
  TubeQp p = randomProblem(rng);
  TubeQp bad = p;
  bad.points.pop_back();
  EXPECT_THROW(solver.solve(bad), std::invalid_argument);
  bad = p;
  bad.target(0) = std::nan("");
  EXPECT_THROW(solver.solve(bad), std::invalid_argument);
  bad = p;
  bad.iso_rows = Eigen::MatrixXd::Zero(3, 5);
  bad.iso_limits = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(solver.solve(bad), std::invalid_argument);
  bad = p;
  bad.points[1].lower.clear();
  bad.points[1].upper.clear();
  bad.points[1].cube.clear();
  const TubeQpSolution none = solver.solve(bad);
  EXPECT_FALSE(none.feasible);
  EXPECT_NE(none.message.find("control point 1"), std::string::npos) << none.message;
}

// ------------------------------------------------------------------ the mobile manipulator of section 6.1.4

struct Scene {
  rossini_core::RobotModel model;
  rossini_core::KinematicChain chain;
  Eigen::VectorXd qi, qf, qdd_max;
  std::vector<std::size_t> capsules;     ///< the 4 control points
  rossini_mobile::PredictablePlan plan;  ///< lambda_h = 0.3, for the trajectory
  const rossini_execution::TimedPath* trajectory = nullptr;

  static const Scene& get() {
    static const Scene scene;
    return scene;
  }

  /// The tubes (edge <= lambda_h) around the control points' paths along q_des(t), without the obstacles (the
  /// Table 6.1 run).
  std::vector<PredictableControlPoint> tubes(double lambda_h) const {
    rossini_mobile::CubeTubeOptions o;
    o.max_edge = lambda_h;
    o.min_edge = std::min(0.02, lambda_h);
    return rossini_mobile::makePredictablePlan(chain, {qi, qf}, qdd_max, capsules, {}, o).points;
  }

  PredictableInput reference(double t) const { return rossini_mobile::nominalInput(*trajectory, t); }

 private:
  Scene()
      : model(load()),
        chain(model.chain()),
        qi(cell().robot("arm").home),
        qf(cell().task("1").goals.front()),
        qdd_max(model.accelerationLimits()) {
    for (const char* link : {"base_link", "upper_arm_link", "forearm_link", "wrist_3_link"})
      capsules.push_back(rossini_mobile::capsuleIndex(chain, link));
    plan = rossini_mobile::makePredictablePlan(chain, {qi, qf}, qdd_max, capsules, {}, {});
    trajectory = plan.trajectory.get();
  }
  static const rossini_core::CellDescription& cell() {
    static const rossini_core::CellDescription c = rossini_core::loadCell(
        std::string(ROSSINI_DESCRIPTION_DIR) + "/cells/mobile_predictable.yaml", ROSSINI_DESCRIPTION_DIR);
    return c;
  }
  static rossini_core::RobotModel load() {
    return rossini_core::loadRobotModel(ROSSINI_DESCRIPTION_DIR, cell().robot("arm").model);
  }
};

PredictableOptimizer makeOptimizer(double lambda_h) {
  const Scene& s = Scene::get();
  static const PredictableOptions defaults;
  PredictableOptimizer opt(s.chain, s.tubes(lambda_h), s.qdd_max, defaults);
  opt.reset(s.qi);
  return opt;
}

TEST(PredictableOptimizer, FollowsTheNominalTrajectoryInsideItsTubes) {
  const Scene& s = Scene::get();
  PredictableOptimizer opt = makeOptimizer(0.3);
  const double dt = opt.options().period, end = s.trajectory->duration() + 1.0;
  double worst_tracking = 0.0;
  Eigen::VectorXd u_prev = Eigen::VectorXd::Zero(s.qi.size());
  int cycles = 0, max_solves = 0;
  for (double t = 0.0; t < end; t += dt, ++cycles) {
    const PredictableOutput out = opt.step(s.reference(t));
    ASSERT_FALSE(out.stopped) << "t = " << t << ": " << out.reason;
    ASSERT_TRUE(out.complete);
    max_solves = std::max(max_solves, out.qp_solves);
    for (std::size_t i = 0; i < out.cube.size(); ++i)
      ASSERT_TRUE(opt.controlPoints()[i].tube.cubes[out.cube[i]].contains(out.points[i]))
          << "t = " << t << ": control point " << i << " left cube " << out.cube[i];
    EXPECT_TRUE((out.u.cwiseAbs().array() <= s.chain.velocityLimits().array() + 1e-6).all()) << "t = " << t;
    EXPECT_TRUE(((out.u - u_prev).cwiseAbs().array() <= s.qdd_max.array() * dt + 1e-6).all()) << "t = " << t;
    u_prev = out.u;
    worst_tracking = std::max(worst_tracking, (out.q_v - s.reference(t + dt).q_des).cwiseAbs().maxCoeff());
  }
  std::printf("q_i -> q_f in %.2f s nominal, %d cycles, worst |q_v - q_des| %.4f, at most %d QPs per cycle\n",
              s.trajectory->duration(), cycles, worst_tracking, max_solves);
  // Without a human qd_des is always admissible (TOPP-RA keeps it within the limits), so q^v follows q_des up to the
  // lag of the acceleration rows at the start and the (6.11) correction: 1 cm / 0.01 rad is a generous bound.
  EXPECT_LT(worst_tracking, 0.01);
  EXPECT_LT((opt.virtualState() - s.qf).cwiseAbs().maxCoeff(), 1e-3);
}

/// A walking operator: two capsules (body, arm) at `where`, moving with `velocity`.
PredictableInput withHuman(PredictableInput in, const Vec3& where, const Vec3& velocity) {
  in.human = {
      rossini_core::Capsule{where + Vec3(0, 0, 0.1), where + Vec3(0, 0, 1.6), 0.2},
      rossini_core::Capsule{where + Vec3(0, 0, 1.3), where + Vec3(0, 0, 1.3) - 0.5 * velocity.normalized(), 0.06}};
  in.human_velocities = {velocity, velocity};
  return in;
}

TEST(PredictableOptimizer, NeverExceedsTheIsoLimitTowardTheOperatorOverRandomOperators) {
  const Scene& s = Scene::get();
  PredictableOptimizer opt = makeOptimizer(0.4);
  const rossini_core::SsmParameters ssm = opt.options().ssm;
  const double dt = opt.options().period;
  std::mt19937 rng(15066);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  double worst_excess = -std::numeric_limits<double>::infinity();
  int binding = 0, cycles = 0, stops = 0, incomplete = 0, max_qps = 0;
  for (int seed = 0; seed < 120; ++seed) {
    // From a random point of the trajectory, an operator 0.6-1.4 m beside the robot walks toward it at 0-1.6 m/s
    // for 0.4 s.
    const double t0 = uni(rng) * s.trajectory->duration();
    const Eigen::VectorXd q0 = s.trajectory->position(t0);
    opt.reset(q0);
    const Vec3 base(q0(0), q0(1), 0.0);
    const double heading = 2.0 * M_PI * uni(rng), range = 0.6 + 0.8 * uni(rng), speed = 1.6 * uni(rng);
    const Vec3 offset(std::cos(heading), std::sin(heading), 0.0);
    Vec3 human = base + range * offset;
    const Vec3 velocity = -speed * offset + Vec3(0, 0, 1e-9);
    for (double t = t0; t < t0 + 0.4; t += dt, ++cycles) {
      const Eigen::VectorXd q_before = opt.virtualState();
      const PredictableInput in = withHuman(s.reference(t), human, velocity);
      const PredictableOutput out = opt.step(in);
      human += dt * velocity;
      incomplete += out.complete ? 0 : 1;
      max_qps = std::max(max_qps, out.qp_solves);
      if (out.stopped) {
        if (stops < 3) std::printf("stop at seed %d t %.3f: %s\n", seed, t, out.reason.c_str());
        ++stops;
        continue;
      }
      // Independently: every link capsule's closest point to the operator, moved rigidly with its link by the
      // commanded step, projected on the direction to the operator, against (3.14) at that distance. The finite
      // difference carries the second-order term dt/2 u^T H u (< 1 mm/s here): the margin is 3 mm/s.
      const auto poses = s.chain.linkPoses(q_before), after = s.chain.linkPoses(q_before + dt * out.u);
      const auto robot = s.chain.capsules(q_before);
      for (std::size_t k = 0; k < robot.size(); ++k) {
        const auto& lc = s.chain.linkCapsules()[k];
        if (lc.segment == rossini_core::LinkCapsule::kRoot) continue;
        const auto d = rossini_core::minimumDistance({robot[k]}, in.human);
        const Vec3 p_link = poses[lc.segment].inverse() * d.closest.on_first;
        const double toward = ((after[lc.segment] * p_link - d.closest.on_first) / dt).dot(d.closest.direction);
        const double v_h = std::max(0.0, -in.human_velocities[d.second].dot(d.closest.direction));
        const double limit = rossini_core::maxRobotSpeed(std::max(0.0, d.closest.distance), v_h, ssm);
        worst_excess = std::max(worst_excess, toward - limit);
        EXPECT_LE(toward, limit + 3e-3) << "seed " << seed << " t " << t << " link " << lc.link;
        if (toward > limit - 1e-3 && limit < 0.5) ++binding;
      }
    }
  }
  std::printf(
      "120 operators, %d cycles: worst speed toward the operator minus its limit %.5f m/s, %d binding rows, "
      "%d stops, %d cycles not proven optimal (a QP at OSQP's iteration limit or the budget), at most %d QPs in "
      "a cycle\n",
      cycles, worst_excess, binding, stops, incomplete, max_qps);
  EXPECT_GT(binding, 50) << "the operators should make the ISO rows bind";
}

TEST(PredictableOptimizer, EveryProblemOfACycleWithAnOperatorMatchesItsEnumeration) {
  const Scene& s = Scene::get();
  PredictableOptimizer opt = makeOptimizer(0.15);
  const double dt = opt.options().period;
  const Vec3 velocity(0.0, 1.2, 0.0);
  Vec3 human(1.5, -1.6, 0.0);
  int compared = 0, multi = 0;
  for (double t = 0.0; t < s.trajectory->duration(); t += dt) {
    const PredictableOutput out = opt.step(withHuman(s.reference(t), human, velocity));
    human += dt * velocity;
    if (human.y() > -0.9) human.y() = -0.9;
    if (out.stopped) continue;
    const int cycle = static_cast<int>(std::lround(t / dt));
    if (cycle % 25 != 0) continue;
    int leaves = 0;
    const TubeQpSolution reference = enumerate(opt.lastProblem(), opt.options().qp, &leaves);
    ASSERT_TRUE(reference.feasible) << "t = " << t;
    EXPECT_NEAR((out.target - out.u).squaredNorm(), reference.cost, 1e-5 * (1.0 + reference.cost)) << "t = " << t;
    ++compared;
    multi += leaves > 1 ? 1 : 0;
  }
  std::printf("%d cycles compared with their enumeration, %d with more than one cube combination\n", compared, multi);
  EXPECT_GT(compared, 20);
  EXPECT_GT(multi, 5);
}

/// Section 6.1.4's first two experiments on the Table 6.1 path: an operator walks up beside the path ahead of the
/// robot (to 0.05 m of the platform's capsule), stands there and leaves.
struct Approach {
  double arrival = -1.0;         ///< [s] when every joint is within 0.01 of q_f
  double held_travel = 0.0;      ///< [m] the platform's net displacement while the operator stands, 2.5-5.5 s
  double deviation = 0.0;        ///< [m] the largest distance of a control point from its nominal path
  int relaxed = 0;               ///< cycles whose acceleration rows were dropped
  double tool_path = 0.0;        ///< [m] the length of tool0's path until the arrival
  std::vector<double> progress;  ///< per cycle: the arc length of the nominal joint path nearest q, / its length
  double joint_deviation = 0.0;  ///< the largest joint-space distance of q from the nominal joint path
  std::vector<double> stops;     ///< [s] the cycles that stopped (only where the caller allows them)
  std::string stop_reason;       ///< the first stop's
};

/// Where q is along the nominal joint path: the arc length s in [from - 0.05, from + 0.5] (the path's units) whose
/// q(s) is nearest q, searched on a 1e-3 grid then refined to 1e-5; returns (s, |q - q(s)|).
std::pair<double, double> alongPath(const rossini_core::BlendedPath& path, const Eigen::VectorXd& q, double from) {
  const double lo = std::max(0.0, from - 0.05), hi = std::min(path.length(), from + 0.5);
  double best = lo, best_d = (path.position(lo) - q).norm();
  for (double step : {1e-3, 1e-5}) {
    const double a = step == 1e-3 ? lo : std::max(lo, best - 1e-3), b = step == 1e-3 ? hi : std::min(hi, best + 1e-3);
    for (double s = a; s <= b; s += step) {
      const double d = (path.position(s) - q).norm();
      if (d < best_d) best = s, best_d = d;
    }
  }
  return {best, best_d};
}

/// The operator of the approach: walks from (2.0, -2.0) to (2.0, -0.5) in 1 s from t = 0.5 s, stands until 6 s,
/// walks away in 1 s; returns its position and velocity.
std::pair<Vec3, Vec3> approachingOperator(double t) {
  const double in_t = std::clamp(t - 0.5, 0.0, 1.0), out_t = std::clamp(t - 6.0, 0.0, 1.0);
  return {Vec3(2.0, -2.0 + 1.5 * in_t - 1.5 * out_t, 0.0), Vec3(0.0,
                                                                (t > 0.5 && t < 1.5)   ? 1.5
                                                                : (t > 6.0 && t < 7.0) ? -1.5
                                                                                       : 0.0,
                                                                0.0)};
}

Approach runApproach(double lambda_h, bool allow_stops = false, TimeLaw law = TimeLaw::Nominal) {
  const Scene& s = Scene::get();
  PredictableOptimizer opt = makeOptimizer(lambda_h);
  const double dt = opt.options().period;
  Approach r;
  Eigen::Vector2d held_from = Eigen::Vector2d::Zero();
  TrajectoryClock clock(law);
  for (double t = 0.0; t < 15.0; t += dt) {
    if (t > 0.0) clock.advance(dt);
    const auto [where, velocity] = approachingOperator(t);
    const Eigen::VectorXd q_before = opt.virtualState();
    const PredictableInput reference = s.reference(clock.time());
    const PredictableOutput out = opt.step(withHuman(reference, where, velocity));
    clock.record(reference.qd_des, out.stopped ? Eigen::VectorXd::Zero(reference.qd_des.size()) : out.u);
    if (r.arrival < 0.0)
      r.tool_path += (s.chain.tipPose(out.q_v).translation() - s.chain.tipPose(q_before).translation()).norm();
    if (out.stopped && allow_stops) {
      if (r.stops.empty()) r.stop_reason = out.reason;
      r.stops.push_back(t);
    }
    EXPECT_TRUE(!out.stopped || allow_stops) << "t = " << t << ": " << out.reason;
    r.relaxed += out.acceleration_relaxed ? 1 : 0;
    for (std::size_t i = 0; i < out.points.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec3& p : opt.controlPoints()[i].tube.path) nearest = std::min(nearest, (p - out.points[i]).norm());
      r.deviation = std::max(r.deviation, nearest);
    }
    const long cycle = std::lround(t / dt);
    if (cycle == std::lround(2.5 / dt)) held_from = out.q_v.head<2>();
    if (cycle == std::lround(5.5 / dt)) r.held_travel = (out.q_v.head<2>() - held_from).norm();
    if (r.arrival < 0.0 && (opt.virtualState() - s.qf).cwiseAbs().maxCoeff() < 0.01) r.arrival = t;
    const rossini_core::BlendedPath& path = s.trajectory->path();
    const auto [along, off] =
        alongPath(path, opt.virtualState(), r.progress.empty() ? 0.0 : r.progress.back() * path.length());
    r.progress.push_back(along / path.length());
    r.joint_deviation = std::max(r.joint_deviation, off);
  }
  return r;
}

/// The same operator and path with chapter 3's flexible execution layer (ExecutionController: the scaling of (3.16)
/// with its ISO rows and protective stop, no replanning, the shells as its only human input), on the ideal kinematic
/// robot that the optimizer assumes (q <- q + dt qd_cmd).
Approach runChapter3() {
  const Scene& s = Scene::get();
  const double dt = 0.002;
  rossini_execution::ExecutionControllerOptions o;
  o.limits.qd_max = s.chain.velocityLimits();
  o.limits.qd_min = -o.limits.qd_max;
  o.limits.qdd_max = s.qdd_max;
  o.limits.qdd_min = -s.qdd_max;
  o.limits.T_r = dt;
  o.ssm = rossini_core::ssmPreset("table4_3");
  o.use_separation = false;
  rossini_execution::ExecutionController controller(s.chain, Eigen::Isometry3d::Identity(), o);
  rossini_execution::JointTrajectory trajectory;
  trajectory.mergeAt(0.0, s.plan.trajectory);
  controller.follow(trajectory);
  Approach r;
  Eigen::VectorXd q = s.qi, q_dot = Eigen::VectorXd::Zero(s.qi.size());
  for (double t = 0.0; t < 15.0; t += dt) {
    const auto [where, velocity] = approachingOperator(t);
    const PredictableInput human = withHuman(PredictableInput{}, where, velocity);
    rossini_execution::ControlInputs in;
    in.time = t;
    in.q = q;
    in.q_dot = q_dot;
    in.shells = rossini_execution::HumanShells{t, true, "", human.human, human.human_velocities};
    const rossini_execution::ControlOutput out = controller.step(in);
    EXPECT_TRUE(out.hold_reason.empty()) << "t = " << t << ": " << out.hold_reason;
    const Eigen::VectorXd q_next = q + dt * out.q_dot_cmd;
    if (r.arrival < 0.0)
      r.tool_path += (s.chain.tipPose(q_next).translation() - s.chain.tipPose(q).translation()).norm();
    q = q_next;
    q_dot = out.q_dot_cmd;
    if (r.arrival < 0.0 && (q - s.qf).cwiseAbs().maxCoeff() < 0.01) r.arrival = t;
    const rossini_core::BlendedPath& path = s.trajectory->path();
    const auto [along, off] = alongPath(path, q, r.progress.empty() ? 0.0 : r.progress.back() * path.length());
    r.progress.push_back(along / path.length());
    r.joint_deviation = std::max(r.joint_deviation, off);
  }
  return r;
}

/// Each run of the approach once per process (they are deterministic, and several tests compare the same runs); the
/// expectations inside a run report in the first test that needs it.
const Approach& approach(double lambda_h, bool allow_stops = false, TimeLaw law = TimeLaw::Nominal) {
  static std::map<std::tuple<double, bool, TimeLaw>, Approach> runs;
  const auto key = std::make_tuple(lambda_h, allow_stops, law);
  auto it = runs.find(key);
  if (it == runs.end()) it = runs.emplace(key, runApproach(lambda_h, allow_stops, law)).first;
  return it->second;
}

const Approach& chapter3Approach() {
  static const Approach run = runChapter3();
  return run;
}

TEST(PredictableOptimizer, AConfidentOperatorIsPassedAnUnconfidentOneAndChapter3WaitFor) {
  const Approach &confident = approach(0.5), &unconfident = approach(0.05), &chapter3 = chapter3Approach();
  for (const auto& [name, r] : {std::pair<const char*, const Approach&>{"confident (lambda_h 0.5 m)", confident},
                                {"unconfident (lambda_h 0.05 m)", unconfident}})
    std::printf(
        "%s: within 0.01 of q_f after %.2f s, tool0 path %.2f m, platform moved %.3f m while the operator "
        "stood (2.5-5.5 s), largest deviation %.3f m, %d cycles without the acceleration rows\n",
        name, r.arrival, r.tool_path, r.held_travel, r.deviation, r.relaxed);
  std::printf(
      "chapter 3 (no replanning): within 0.01 of q_f after %.2f s, tool0 path %.2f m (thesis, Table 6.1 with "
      "its replanning: chapter 3 6.63 m / 19.79 s, proposed 3.83 m / 12.66 s)\n",
      chapter3.arrival, chapter3.tool_path);
  ASSERT_GT(chapter3.arrival, 0.0);
  // Chapter 3 without replanning waits for the operator to leave (6-7 s); the confident operator is passed.
  EXPECT_GT(chapter3.arrival, 6.0);
  EXPECT_LT(confident.arrival, chapter3.arrival - 2.0);
  ASSERT_GT(confident.arrival, 0.0);
  ASSERT_GT(unconfident.arrival, 0.0);
  // The confident operator's robot slides past inside its large cubes; the unconfident one's cubes leave no way
  // past that does not approach the operator, so the platform waits (section 6.1.4, Fig. 6.4-6.6).
  // Measured: 0.95 m against 0.03-0.05 m (the unconfident platform creeps as the direction to the operator turns).
  EXPECT_GT(confident.held_travel, 0.5);
  EXPECT_LT(unconfident.held_travel, 0.15);
  EXPECT_GT(unconfident.arrival, 6.0) << "the unconfident operator's robot should arrive after the operator left";
  EXPECT_LT(confident.arrival, unconfident.arrival - 2.0);
  EXPECT_GT(confident.deviation, 0.05) << "the confident operator's robot should leave its nominal path";
  EXPECT_LT(unconfident.deviation, 0.05 * std::sqrt(3.0)) << "a point went farther than a cube's diagonal";
}

// Section 6.1.4: "if lambda_h = 0 the proposed approach reduces to the one in Chapter 3 where no replanning is
// present". lambda_h at the smallest cube the planner builds (0.02 m, the nodelet's floor) against chapter 3's
// scaling on the same path and operator: the control points keep to their nominal paths, and the robot is held
// on its path while the operator stands beside it and goes on only after he left, as chapter 3's robot is; the
// confident operator's robot (0.5 m) is not held. What does not reduce, measured and printed: the four control
// points do not fix the nine joints, so the robot moves in their null space (far from the joint path) and is held
// farther along the path than chapter 3's, whose scaling keeps the joints on it; and q^v reaches q_f through the
// PD terms of (6.11) once q_des(t) is there, not on the nominal time law that chapter 3 resumes. And with cubes this
// small the branch and bound finds no input within its budget for part of the hold: those cycles stop (the
// fail-safe answer, as chapter 3's alpha = 0), and they may come only while the operator stands there.
TEST(PredictableOptimizer, AVanishingTubeIsHeldOnItsPathLikeChapter3) {
  const Approach &vanishing = approach(0.02, true), &confident = approach(0.5), &chapter3 = chapter3Approach();
  const double dt = PredictableOptions().period;
  const auto at = [dt](const Approach& r, double t) {
    return r.progress.at(static_cast<std::size_t>(std::lround(t / dt)));
  };
  std::printf(
      "of the path at 4.0 / 5.5 / 8.0 s: lambda_h 0.02 m %.3f / %.3f / %.3f, chapter 3 %.3f / %.3f / %.3f, lambda_h "
      "0.5 m %.3f / %.3f / %.3f; arrival %.2f / %.2f / %.2f s; largest control point distance from its path "
      "%.4f / - / %.3f m; largest joint-space distance from the joint path %.3f / %.1e / %.3f\n",
      at(vanishing, 4.0), at(vanishing, 5.5), at(vanishing, 8.0), at(chapter3, 4.0), at(chapter3, 5.5),
      at(chapter3, 8.0), at(confident, 4.0), at(confident, 5.5), at(confident, 8.0), vanishing.arrival,
      chapter3.arrival, confident.arrival, vanishing.deviation, confident.deviation, vanishing.joint_deviation,
      chapter3.joint_deviation, confident.joint_deviation);
  if (!vanishing.stops.empty())
    std::printf("lambda_h 0.02 m: %zu cycles stopped, %.3f-%.3f s: %s\n", vanishing.stops.size(),
                vanishing.stops.front(), vanishing.stops.back(), vanishing.stop_reason.c_str());
  for (double t : vanishing.stops) ASSERT_TRUE(t > 1.5 && t < 6.5) << "a stop at " << t << " s, the operator away";
  EXPECT_LE(vanishing.deviation, 0.02 * std::sqrt(3.0) + 1e-6) << "a control point left its cubes' diagonal";
  // The operator stands beside the path from 1.5 s to 6 s: from 4 s on both are at rest on their paths.
  constexpr double kHeld = 0.01;  // of the path's length over 1.5 s (chapter 3 creeps 0.004 as the distance turns)
  EXPECT_LT(std::abs(at(vanishing, 5.5) - at(vanishing, 4.0)), kHeld);
  EXPECT_LT(std::abs(at(chapter3, 5.5) - at(chapter3, 4.0)), kHeld);
  EXPECT_LT(at(vanishing, 5.5), 0.9) << "the vanishing tube's robot went past the operator";
  EXPECT_GT(vanishing.arrival, 6.0);
  EXPECT_GT(chapter3.arrival, 6.0);
  for (std::size_t k = 1; k < vanishing.progress.size(); ++k)
    ASSERT_GT(vanishing.progress[k], vanishing.progress[k - 1] - 1e-3) << "it went back along its path at " << k * dt;
  EXPECT_GT(at(confident, 5.5), 0.9) << "the confident operator's robot should have gone past him";
}

// The progress time law (rossini_mobile::TimeLaw) on the same vanishing tube: q_des waits while the robot is held
// and then resumes on the nominal time law, so after the operator left the robot goes on along its path at chapter
// 3's pace, where under the nominal law (above) it lags, pulled by (6.11)'s PD terms toward the ended q_des. What
// still does not reduce: the hold is farther along the path (the null space of the four control points, above), and
// the last joints reach q_f through the PD terms once the path has ended.
TEST(PredictableOptimizer, AVanishingTubeOnTheProgressTimeLawResumesAtChapter3sPace) {
  const Approach &progress = approach(0.02, true, TimeLaw::Progress), &nominal = approach(0.02, true),
                 &chapter3 = chapter3Approach();
  const double dt = PredictableOptions().period;
  const auto at = [dt](const Approach& r, double t) {
    return r.progress.at(static_cast<std::size_t>(std::lround(t / dt)));
  };
  const auto end_of_path = [dt](const Approach& r) {  // [s] the first cycle at 0.99 of the path
    for (std::size_t k = 0; k < r.progress.size(); ++k)
      if (r.progress[k] >= 0.99) return static_cast<double>(k) * dt;
    return -1.0;
  };
  // The operator walks away 6-7 s; over 6.5-7.5 s every robot is on its way again (progress per second).
  const auto pace = [&at](const Approach& r) { return at(r, 7.5) - at(r, 6.5); };
  std::printf(
      "lambda_h 0.02 m: held at %.3f / %.3f of the path (progress / nominal law), chapter 3 at %.3f; pace after he "
      "left (6.5-7.5 s) %.3f / %.3f per s, chapter 3 %.3f; at 0.99 of the path after %.2f / %.2f s, chapter 3 "
      "%.2f s; within 0.01 of q_f after %.2f / %.2f s, chapter 3 %.2f s; stopped cycles %zu / %zu\n",
      at(progress, 5.5), at(nominal, 5.5), at(chapter3, 5.5), pace(progress), pace(nominal), pace(chapter3),
      end_of_path(progress), end_of_path(nominal), end_of_path(chapter3), progress.arrival, nominal.arrival,
      chapter3.arrival, progress.stops.size(), nominal.stops.size());
  for (double t : progress.stops) ASSERT_TRUE(t > 1.5 && t < 6.5) << "a stop at " << t << " s, the operator away";
  EXPECT_LE(progress.deviation, 0.02 * std::sqrt(3.0) + 1e-6) << "a control point left its cubes' diagonal";
  EXPECT_LT(std::abs(at(progress, 5.5) - at(progress, 4.0)), 0.01) << "held while the operator stands there";
  // Measured (session 33): 0.300 against chapter 3's 0.294 per s; the nominal law 0.226.
  EXPECT_NEAR(pace(progress), pace(chapter3), 0.1 * pace(chapter3));
  EXPECT_LT(pace(nominal), 0.9 * pace(chapter3)) << "the nominal law was expected to lag chapter 3's pace";
  ASSERT_GT(progress.arrival, 0.0);
  ASSERT_GT(chapter3.arrival, 0.0);
  EXPECT_LE(end_of_path(progress), end_of_path(chapter3) + 0.2);
  EXPECT_LT(progress.arrival, nominal.arrival - 1.0);
  for (std::size_t k = 1; k < progress.progress.size(); ++k)
    ASSERT_GT(progress.progress[k], progress.progress[k - 1] - 1e-3) << "it went back along its path at " << k * dt;
}

TEST(TrajectoryClock, NominalRunsOnAndProgressAdvancesByTheShareOfTheNominalVelocityAchieved) {
  TrajectoryClock nominal(TimeLaw::Nominal), progress(TimeLaw::Progress);
  nominal.reset();
  progress.reset();
  Eigen::VectorXd qd(3), across(3);
  qd << 1.0, -2.0, 0.5;
  across << 2.0, 1.0, 0.0;  // orthogonal to qd: no progress along it
  nominal.record(qd, Eigen::VectorXd::Zero(3));
  progress.record(qd, Eigen::VectorXd::Zero(3));
  nominal.advance(0.1);
  progress.advance(0.1);
  EXPECT_DOUBLE_EQ(nominal.time(), 0.1);
  EXPECT_DOUBLE_EQ(progress.time(), 0.0) << "a stopped robot holds q_des";
  progress.record(qd, 0.25 * qd + across);
  EXPECT_DOUBLE_EQ(progress.rate(), 0.25);
  progress.advance(0.2);
  EXPECT_DOUBLE_EQ(progress.time(), 0.05);
  progress.record(qd, 3.0 * qd);
  EXPECT_DOUBLE_EQ(progress.rate(), 1.0) << "q_des never runs faster than nominal";
  progress.record(qd, -qd);
  EXPECT_DOUBLE_EQ(progress.rate(), 0.0) << "nor backwards";
  progress.record(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3));
  EXPECT_DOUBLE_EQ(progress.rate(), 1.0) << "q_des at rest (its start, its end) is not waited on";
  progress.record(qd, Eigen::VectorXd::Constant(3, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_DOUBLE_EQ(progress.rate(), 0.0) << "a non-finite input holds q_des";
  progress.record(qd, Eigen::VectorXd::Zero(2));
  EXPECT_DOUBLE_EQ(progress.rate(), 0.0) << "an input of the wrong size holds q_des";
  progress.record(qd, qd);
  const double before = progress.time();
  progress.advance(-0.1);
  progress.advance(std::numeric_limits<double>::quiet_NaN());
  EXPECT_DOUBLE_EQ(progress.time(), before);
  progress.reset();
  EXPECT_EQ(progress.time(), 0.0);
  EXPECT_EQ(progress.rate(), 1.0);
  EXPECT_EQ(rossini_mobile::timeLawFromString("nominal"), TimeLaw::Nominal);
  EXPECT_EQ(rossini_mobile::timeLawFromString("progress"), TimeLaw::Progress);
  try {
    rossini_mobile::timeLawFromString("scaled");
    ADD_FAILURE() << "an unknown time law was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'scaled'"), std::string::npos) << e.what();
  }
}

TEST(PredictableOptimizer, RefusesBadInputWithAStop) {
  const Scene& s = Scene::get();
  PredictableOptimizer fresh(s.chain, s.tubes(0.3), s.qdd_max, {});
  PredictableOutput out = fresh.step(s.reference(0.0));
  EXPECT_TRUE(out.stopped);
  EXPECT_NE(out.reason.find("reset"), std::string::npos) << out.reason;

  PredictableOptimizer opt = makeOptimizer(0.3);
  PredictableInput in = s.reference(1.0);
  in.q_des(2) = std::nan("");
  out = opt.step(in);
  EXPECT_TRUE(out.stopped);
  EXPECT_TRUE(out.u.isZero());
  EXPECT_NE(out.reason.find("not finite"), std::string::npos) << out.reason;
  in = withHuman(s.reference(1.0), Vec3(1, 1, 0), Vec3(0, 0, 0));
  in.human_velocities.pop_back();
  EXPECT_TRUE(opt.step(in).stopped);
  in = withHuman(s.reference(1.0), Vec3(1, 1, 0), Vec3(0, 0, 0));
  in.human[0].radius = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(opt.step(in).stopped);

  // A robot far from the trajectory has no cube within reach: stop, naming the link.
  Eigen::VectorXd far = s.qi;
  far(1) += 2.0;
  opt.reset(far);
  out = opt.step(s.reference(0.0));
  EXPECT_TRUE(out.stopped);
  EXPECT_NE(out.reason.find("base_link"), std::string::npos) << out.reason;
  EXPECT_TRUE(out.u.isZero());

  EXPECT_THROW(PredictableOptimizer(s.chain, {}, s.qdd_max, {}), std::invalid_argument);
  auto tubes = s.tubes(0.3);
  tubes[0].capsule = 99;
  EXPECT_THROW(PredictableOptimizer(s.chain, tubes, s.qdd_max, {}), std::invalid_argument);
  EXPECT_THROW(PredictableOptimizer(s.chain, s.tubes(0.3), -s.qdd_max, {}), std::invalid_argument);
  PredictableOptions o;
  o.period = 0.0;
  try {
    PredictableOptimizer(s.chain, s.tubes(0.3), s.qdd_max, o);
    ADD_FAILURE() << "a zero period was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("period"), std::string::npos) << e.what();
  }
  EXPECT_THROW(opt.reset(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
