/// @file predictable_optimizer.h
/// The Optimizer block of the safe and predictable dynamic planner (thesis section 6.1.3, Fig. 6.1): every control
/// cycle it solves problem (6.10),
///
///   min_u  || qd_des^v - u ||^2
///   s.t.   for every control point i:  x_i^v + dt J_i(q^v) u  inside at least one cube of its tube   (6.5)-(6.9)
///          qd_min <= u <= qd_max,  and  |u - u_prev| <= qdd_max dt  (the acceleration rows, see below)
///          J_rh^k u <= beta_rh^k  for every link capsule k  (3.14: ISO/TS 15066 speed toward the human)
///
/// with qd_des^v = qd_des + K^v (q_des - q^v) + D^v (qd_des - qd^v) (6.11), then q^v <- q^v + dt u (6.1) and
/// qd_ref = u. The printed (6.11) and (6.12) read K (q^v - q_des): with the positive gains of section 6.1.4 (K^v = I)
/// that pushes q^v away from q_des, so the attracting sign is used here, as the sentence under (6.11) describes.
///
/// How the mixed-integer part is solved (exactly, without Gurobi). The thesis writes the OR over a link's cubes with
/// big-M rows and binaries (6.8)-(6.9). Choosing one cube per control point fixes every binary and leaves a convex QP;
/// the optimum of (6.10) is the best of these QPs. TubeQpSolver finds it by branch and bound: a node fixes the cube of
/// some control points and drops the cube rows of the others (a relaxation, so its QP optimum is a lower bound); a node
/// whose QP solution already lies in some cube of every free control point is feasible, so it is a candidate optimum;
/// otherwise it branches on one free point over its cubes; a node whose bound is not below the best candidate is
/// pruned. The first candidate is u = 0 when it is admissible (every point inside a cube's rows now, the box allowing a
/// stop). Every node's QP is a projection of the target onto a polytope, solved exactly (up to rounding, its KKT
/// conditions checked) by rossini_core::solveProjectionQp; OSQP (warm started in one workspace, polished, to its
/// tolerances eps_abs, eps_rel) solves the nodes that method gives up on or calls infeasible, so no node is dropped on
/// the active-set method's word alone. test_predictable_optimizer compares the result with the enumeration of every
/// cube combination. (With OSQP alone, nodes whose optimum is a degenerate vertex ran to its iteration limit and were
/// lost: docs/benchmarks.md, "Predictable planner's Optimizer".) What is not (6.10) as printed:
///   - a control point's binaries range over the cubes that hold it now, not over its whole tube: it moves from cube
///     to cube through their overlap (section 6.1.3 builds the tubes with overlap for this). With the horizon below
///     this is what keeps the point inside: x in cube C and x + h J u in C give x + dt J u in C (C is convex).
///   - the cube rows hold x_i^v + h J_i u with h = `cube_horizon`; the default h = dt is (6.5) as printed. With it a
///     point reaches a face at full speed and the next cycle must stop it within one period, which the acceleration
///     rows forbid, so the solver drops them for that cycle: the input then jumps (test_predictable_optimizer counts
///     these cycles with an unconfident operator blocking the path). A longer h makes a point slow down as it nears a
///     face, |J_i u| <= distance / h, but inside small cubes that caps the speed along the whole tube (with 5 cm
///     cubes and h = 0.25 s the platform did not reach q_f within 15 s), so it is an option, not the default.
///   - the acceleration rows |u - u_prev| <= qdd_max dt are not in (6.10) (the issue asks for them); they are dropped
///     for a cycle when they conflict with the hard rows (`acceleration_relaxed`).
///   - the attracting sign of (6.11), see above.
///
/// Cube rows are kept `cube_margin` inside the faces, so the linearisation (6.5) and OSQP's tolerance never take a
/// control point out of the cube itself. Safety first: the ISO rows and the velocity box are hard. If (6.10) has no
/// solution even without the acceleration rows (a control point left its tube, bad input), the output is u = 0: a
/// stop, which keeps every point where it is and moves nothing toward the human.
///
/// Frames and units: joint space of the chain [m | rad], Cartesian points in the chain's root frame (the cell's world
/// for the mobile manipulator, whose base joints start at the world origin) [m], velocities [m/s | rad/s].
#pragma once

#include <rossini_mobile/cube_tube.h>

#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>
#include <rossini_core/quadratic_program.h>
#include <rossini_core/ssm.h>
#include <rossini_execution/time_parametrization.h>
#include <rossini_execution/trajectory_scaler.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace rossini_mobile {

/// One control point's OR constraint for one cycle: lower_j <= rows u <= upper_j for at least one cube j.
struct TubeDisjunction {
  Eigen::Matrix<double, 3, Eigen::Dynamic> rows;  ///< h J_i(q^v): the point's displacement per input [m per unit]
  std::vector<Vec3> lower, upper;                 ///< per cube: (min + margin - x_i), (max - margin - x_i) [m]
  std::vector<std::size_t> cube;                  ///< per entry: the index of the cube in the point's tube
};

/// Problem (6.10) at one cycle with the control points' cubes as disjunctions.
struct TubeQp {
  Eigen::VectorXd target;               ///< qd_des^v of (6.11)
  Eigen::VectorXd lower, upper;         ///< box on u
  Eigen::MatrixXd iso_rows;             ///< J_rh^k, one row per link capsule facing the human
  Eigen::VectorXd iso_limits;           ///< beta_rh^k [m/s] (>= 0)
  std::vector<TubeDisjunction> points;  ///< one per control point
};

struct TubeQpSolution {
  bool feasible = false;
  Eigen::VectorXd u;
  std::vector<std::size_t> choice;  ///< per control point: the entry of its disjunction that holds u
  double cost = 0.0;                ///< || target - u ||^2
  int qp_solves = 0;
  bool complete = true;  ///< false: the QP budget ran out (the result is the best found, or none)
  std::string message;   ///< why it is infeasible
};

/// Branch and bound over the disjunctions of a TubeQp (see the file comment), with one OSQP workspace sized for
/// `variables` inputs, up to `max_iso_rows` ISO rows and `control_points` disjunctions. Not thread-safe.
class TubeQpSolver {
 public:
  TubeQpSolver(std::size_t variables, std::size_t max_iso_rows, std::size_t control_points,
               const rossini_core::QpSettings& settings, int max_qp_solves);
  ~TubeQpSolver();
  /// Throws std::invalid_argument for dimensions other than the constructor's or non-finite data.
  TubeQpSolution solve(const TubeQp& problem);
  /// One QP with the cube of every control point fixed (choice[i] indexes points[i]'s entries): the leaf that an
  /// enumeration of the binaries solves. Cold, independent of the workspace.
  static TubeQpSolution solveLeaf(const TubeQp& problem, const std::vector<std::size_t>& choice,
                                  const rossini_core::QpSettings& settings);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A control point of section 6.1: the centre of one link capsule and the tube around its nominal path.
struct PredictableControlPoint {
  std::size_t capsule = 0;  ///< index in KinematicChain::linkCapsules()
  CubeTube tube;
};

struct PredictableOptions {
  double period = 0.002;       ///< [s] dt_c of (6.5), the control period (UR10e at 500 Hz, section 6.1.4)
  double position_gain = 1.0;  ///< [1/s] K^v = k I of (6.11) (section 6.1.4: K^v = I)
  double velocity_gain = 0.0;  ///< [-] D^v = d I (section 6.1.4: D^v = 0)
  double cube_margin = 1e-4;   ///< [m] the cube rows this far inside the faces (see the file comment)
  /// [s] h >= period: the cube rows hold x_i^v + h J_i u, the position after h at this input (h = period: (6.5) as
  /// printed; see the file comment).
  double cube_horizon = 0.002;
  int max_qp_solves = 64;  ///< branch-and-bound budget per cycle (QPs)
  /// per joint [m/s | rad/s] of the velocity box; empty: the chain's limits (see rossini_core::boxLimits for a mobile
  /// base)
  Eigen::VectorXd velocity_limits;
  rossini_core::SsmParameters ssm = rossini_core::ssmPreset("table4_3");  ///< for beta_rh of (3.14)
  rossini_core::QpSettings qp{1e-7, 1e-7, 4000, 0.0, true};
  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// One cycle's inputs.
struct PredictableInput {
  Eigen::VectorXd q_des, qd_des;             ///< the nominal trajectory q_des(t), qd_des(t) at this cycle
  std::vector<rossini_core::Capsule> human;  ///< [m] the operator's capsules (empty: no ISO rows)
  std::vector<Vec3> human_velocities;        ///< [m/s] one per capsule
};

struct PredictableOutput {
  bool stopped = false;           ///< u = 0 because (6.10) had no solution or the input was refused
  std::string reason;             ///< why it stopped
  Eigen::VectorXd u;              ///< qd_ref = u^v
  Eigen::VectorXd target;         ///< qd_des^v of (6.11)
  Eigen::VectorXd q_v;            ///< the virtual state after this cycle
  std::vector<std::size_t> cube;  ///< per control point: the tube cube that holds it after this cycle
  std::vector<Vec3> points;       ///< per control point: its position after this cycle [m]
  std::vector<rossini_execution::ControlPoint> iso;  ///< the ISO rows (J_rh, beta) of this cycle
  std::vector<double> toward_human;                  ///< per ISO row: J_rh u [m/s]
  bool acceleration_relaxed = false;
  int qp_solves = 0;
  bool complete = true;  ///< the branch and bound finished within its budget
};

/// The Optimizer of section 6.1.3 for one trajectory q_des(t) and its tubes.
class PredictableOptimizer {
 public:
  /// `acceleration_limits` [rad/s^2 | m/s^2] per joint (> 0); the velocity limits are the chain's. Throws
  /// std::invalid_argument for bad options, a control point index outside the chain's capsules or an empty tube.
  PredictableOptimizer(rossini_core::KinematicChain chain, std::vector<PredictableControlPoint> points,
                       Eigen::VectorXd acceleration_limits, PredictableOptions options);
  ~PredictableOptimizer();
  PredictableOptimizer(PredictableOptimizer&&) noexcept;
  PredictableOptimizer& operator=(PredictableOptimizer&&) noexcept;

  /// q^v <- q, qd^v <- 0 (the first control cycle, section 6.1.3). Throws std::invalid_argument for a q of the
  /// wrong size or not finite.
  void reset(const Eigen::VectorXd& q);
  /// One control cycle. Bad input (sizes, non-finite values, no reset() yet) gives a stop with a reason, never an
  /// exception.
  PredictableOutput step(const PredictableInput& in);

  const Eigen::VectorXd& virtualState() const { return q_v_; }
  const rossini_core::KinematicChain& chain() const { return chain_; }
  const std::vector<PredictableControlPoint>& controlPoints() const { return points_; }
  const PredictableOptions& options() const { return options_; }
  /// The centre of control point i at q [m].
  Vec3 pointPosition(const Eigen::VectorXd& q, std::size_t i) const;
  /// The problem of the last step() (for tests and plots).
  const TubeQp& lastProblem() const { return problem_; }

 private:
  std::string checkInput(const PredictableInput& in) const;
  PredictableOutput stop(std::string reason);

  rossini_core::KinematicChain chain_;
  std::vector<PredictableControlPoint> points_;
  Eigen::VectorXd qdd_max_;
  PredictableOptions options_;
  std::unique_ptr<TubeQpSolver> solver_;
  Eigen::VectorXd q_v_, u_prev_;
  bool initialised_ = false;
  TubeQp problem_;
};

/// The centre of capsule `capsule` along a sequence of configurations (e.g. the samples of q_des(t)) [m], the path
/// its tube is built around (Alg. 9 line 4).
std::vector<Vec3> capsuleCentrePath(const rossini_core::KinematicChain& chain, std::size_t capsule,
                                    const std::vector<Eigen::VectorXd>& configurations);

/// The index of the capsule on `link` in chain.linkCapsules(); throws std::invalid_argument naming the link when it
/// has none.
std::size_t capsuleIndex(const rossini_core::KinematicChain& chain, const std::string& link);

/// What Alg. 9 sends (line 5): the trajectory q_des(t) and the tubes of the control points.
struct PredictablePlan {
  std::shared_ptr<const rossini_execution::TimedPath> trajectory;
  std::vector<PredictableControlPoint> points;
};

/// Alg. 9 lines 3-4 for a collision-free joint path (line 2, e.g. the RRT-Connect planner of chapter 3): the
/// time-optimal trajectory along it (TOPP-RA under the chain's velocity limits and `qdd_max`, corners blended within
/// `blend` [rad]), sampled every `sample_period` [s], and around each listed capsule's centre path its tube, whose
/// cubes keep tube_options.clearance + that capsule's radius from the obstacles (so the link, not only its centre,
/// stays free while its centre is in a cube). Throws what BlendedPath, TimedPath and buildCubeTube throw (a path
/// through an obstacle names it).
PredictablePlan makePredictablePlan(const rossini_core::KinematicChain& chain, const std::vector<Eigen::VectorXd>& path,
                                    const Eigen::VectorXd& qdd_max, const std::vector<std::size_t>& capsules,
                                    const std::vector<ObstacleBox>& obstacles, const CubeTubeOptions& tube_options,
                                    double blend = 0.05, double sample_period = 0.01,
                                    const Eigen::VectorXd& qd_max = Eigen::VectorXd());

/// The nominal input of one cycle at time t [s] from the start of `trajectory`: q_des(t), qd_des(t) (at rest after
/// its end), no operator.
PredictableInput nominalInput(const rossini_execution::TimedPath& trajectory, double t);

/// How the time argument tau of q_des(tau), qd_des(tau) in (6.11) advances with the control cycles.
enum class TimeLaw {
  /// tau = t: q_des runs on whatever the robot does (section 6.1.3 as printed). A robot held at the operator then
  /// lags q_des, and once he leaves the PD terms of (6.11) pull it to where q_des is (with K^v = I, time constant
  /// 1 s), not along the nominal time law.
  Nominal,
  /// tau advances by dt sigma, sigma = clamp(u . qd_des / |qd_des|^2, 0, 1) (joint space, [m | rad] mixed as the
  /// chain's joints are; sigma = 1 while qd_des is at rest): the share of the nominal velocity that the last input
  /// achieved along it. A robot held by its ISO rows holds q_des too and resumes it on the nominal time law, as
  /// chapter 3's scaled trajectory does (s' = alpha): with lambda_h -> 0 this is the reduction to chapter 3 that
  /// section 6.1.4 states. Not in the thesis: an option of this workspace (docs/architecture.md).
  Progress,
};

/// "nominal" or "progress"; throws std::invalid_argument naming the word otherwise.
TimeLaw timeLawFromString(const std::string& name);
/// The word timeLawFromString() reads.
const char* toString(TimeLaw law);

/// The time argument tau [s] of the nominal trajectory, from the start of a plan, under a TimeLaw. Per cycle: the
/// caller evaluates q_des(time()), solves, calls record() with what it applied, and advance() at the next cycle.
class TrajectoryClock {
 public:
  explicit TrajectoryClock(TimeLaw law = TimeLaw::Nominal) : law_(law) {}
  /// tau = 0, rate 1 (a new plan).
  void reset() {
    tau_ = 0.0;
    rate_ = 1.0;
  }
  /// The cycle just solved: qd_des [m/s | rad/s] the nominal velocity it was given, u the input applied (zero for a
  /// stop). Progress: the rate of the next advance() is sigma above; mismatched sizes or non-finite values give 0
  /// (q_des holds: the fail-safe side). Nominal: the rate stays 1.
  void record(const Eigen::VectorXd& qd_des, const Eigen::VectorXd& u);
  /// tau += dt rate, dt [s] the time since the last cycle; a negative or non-finite dt is ignored.
  void advance(double dt);
  double time() const { return tau_; }
  double rate() const { return rate_; }
  TimeLaw law() const { return law_; }

 private:
  TimeLaw law_;
  double tau_ = 0.0, rate_ = 1.0;
};

}  // namespace rossini_mobile
