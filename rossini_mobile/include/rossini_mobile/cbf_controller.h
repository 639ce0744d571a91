/// @file cbf_controller.h
/// The CBF-QP controller of thesis section 6.2 for a differential-drive mobile manipulator (a UR10e on a
/// MiR100): one convex QP (6.34) per control cycle that keeps the end effector inside a sphere of radius R(t)
/// around a point of the operator (human follow, 6.22-6.23), every link of the robot out of the operator's
/// capsules (safety, 6.24-6.25), the I-O SFL point of the base within R(t) of the operator's projection on the
/// floor (orientation, 6.26-6.29) and the arm away from singularities (manipulability, 6.32-6.33), within the
/// joint position, velocity and acceleration limits, each CBF softened by a slack of weight beta.
///
/// Safety comes first, strictly: where the thesis weights the safety slacks like the others, here they are
/// minimised first, and (6.34) is then solved with the safety rows hard at that minimum (0 whenever the limits
/// allow). That is (6.34) in the limit of an infinite safety weight, and it keeps both QPs well conditioned (a
/// weight of 1e4 next to 1 slowed OSQP's ADMM to thousands of iterations). A cycle whose safety rows a
/// candidate input (the last command or braking) already satisfies solves one QP, the others two.
///
/// Frames and units: every position is in the model's root frame (`odom`, the cell's world for a base that
/// starts at the origin) [m]; the configuration q = [x_B, y_B, theta, q_a] (the chain's joints: base_x,
/// base_y [m], base_yaw [rad], the arm's joints [rad]); the input u = [v, omega, qdot_a] (the base's forward and
/// angular speed of (6.26) [m/s, rad/s], the arm's joint velocities [rad/s]): the base cannot move sideways
/// by construction.
#pragma once

#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>
#include <rossini_core/quadratic_program.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace rossini_mobile {

using rossini_core::Vec3;

/// Tuning of (6.34). The defaults are the values the thesis gives where it gives one (beta = 1 for the
/// tasks, section 6.2.5); the others are assumptions stated in rossini_mobile/README.md.
struct CbfOptions {
  double period = 0.002;             ///< [s] T of (6.34), the control period (500 Hz, section 6.2.5)
  double xi_follow = 4.0;            ///< [1/s] alpha_Hf(h) = xi h
  double xi_safety = 4.0;            ///< [1/s] alpha_si
  double xi_orientation = 2.0;       ///< [1/s] alpha_o
  double xi_manipulability = 2.0;    ///< [1/s] alpha_m
  double safety_distance = 0.3;      ///< [m] d_safe of (6.24), between a link's capsule and the operator's
  double sfl_offset = 0.8;           ///< [m] b of (6.27): the controlled point I ahead of the wheel axis
  double min_manipulability = 0.2;   ///< [-] mu_min of (6.31) for mu_sim of (6.32)
  double beta_follow = 1.0;          ///< [-] slack weights of (6.34) (safety: first, see above)
  double beta_orientation = 1.0;     ///< [-]
  double beta_manipulability = 1.0;  ///< [-]
  double base_weight = 1.0;          ///< [-] w_b of W = diag(w_b, w_m), on v and omega
  double arm_weight = 1.0;           ///< [-] w_m, on every arm joint (w_m >> w_b: the base moves, the arm waits)
  Vec3 tcp = Vec3::Zero();           ///< [m] the controlled end-effector point in the tip link's frame
  /// OSQP's iteration limit for the task QP; where it is reached (a degenerate vertex), the QP is solved exactly by
  /// rossini_core::solveProjectionQp instead (diagonal weights make it a projection).
  int task_qp_max_iterations = 4000;
  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// The operator as the controller sees him at one cycle.
struct CbfHuman {
  Vec3 follow_center = Vec3::Zero();            ///< [m] x_H of (6.22): the sphere's centre (e.g. the wrist)
  Vec3 follow_velocity = Vec3::Zero();          ///< [m/s] its velocity
  double radius = 0.5;                          ///< [m] R(t) > 0
  double radius_rate = 0.0;                     ///< [m/s] dR/dt
  std::vector<rossini_core::Capsule> capsules;  ///< [m] the operator's body (empty: no safety rows)
  /// [m/s] velocity of each capsule's end points a and b (same size as capsules, or empty: at rest).
  std::vector<Vec3> velocity_a, velocity_b;
};

/// The tasks of (6.34) switched on this cycle (section 6.2.5 switches the follow task off while the operator
/// picks; safety is never switched off).
struct CbfTasks {
  bool follow = true;
  bool orientation = true;
  bool manipulability = true;
};

/// One cycle's measurements and wishes.
struct CbfInputs {
  Eigen::VectorXd q;      ///< [m, m, rad, rad...] the chain's joints, 3 + n_a
  Eigen::VectorXd u_act;  ///< [m/s, rad/s, rad/s...] the actual input [v, omega, qdot_a], 2 + n_a
  Eigen::VectorXd u_des;  ///< the desired input (the task's; zero: stay, let the CBFs move the robot)
  CbfHuman human;
  CbfTasks tasks;
};

/// One CBF row's state: h and the slack the solution used (0: the CBF condition holds as written).
struct CbfRow {
  bool active = false;
  double h = 0.0;      ///< [m] or [-]
  double slack = 0.0;  ///< delta >= 0 [m/s] or [1/s]
};

struct CbfOutput {
  bool ok = false;        ///< false: the input or the solve failed; u brakes at the acceleration limits
  std::string error;      ///< why, naming the input
  Eigen::VectorXd u;      ///< [v, omega, qdot_a] to command
  Eigen::VectorXd q_dot;  ///< the same as chain-joint velocities (base_x, base_y in the root frame, ...)
  CbfRow follow, orientation, manipulability;
  std::vector<CbfRow> safety;  ///< one per link capsule, in the chain's linkCapsules() order
  double min_safety_h = 0.0;   ///< [m] min over the safety rows (capsule distance - d_safe); +inf without human
  bool safety_stage = false;   ///< the safety QP was solved this cycle (no candidate input kept every safety row)
  int iterations = 0;          ///< OSQP's, both QPs
};

/// The controller of (6.34). Rows of the task QP over z = [u, delta_Hf, delta_o, delta_m]: the three soft CBF
/// rows, one hard safety row per link capsule (with the operator's capsule closest to it), delta >= 0, and one
/// interval per input that joins the position (T q_dot within the limits), velocity and acceleration limits.
/// The safety QP over [u, delta_s]: min sum delta_s^2 subject to the safety rows softened by delta_s >= 0 and
/// the same intervals.
class CbfController {
 public:
  /// From a diff_drive model (throws std::invalid_argument for another kind, or bad options).
  CbfController(const rossini_core::RobotModel& model, CbfOptions options);
  ~CbfController();

  CbfOutput step(const CbfInputs& in);
  /// The next step starts the QP cold (after the controller was off).
  void reset();

  std::size_t inputs() const { return nu_; }     ///< 2 + n_a
  std::size_t armJoints() const { return na_; }  ///< n_a
  const CbfOptions& options() const { return options_; }
  void setOptions(const CbfOptions& options);  ///< e.g. w_m >> w_b while approaching; validated
  const rossini_core::KinematicChain& chain() const { return chain_; }

  /// The fail-safe input: every entry of u_act toward zero by its acceleration limit over one period, never past
  /// zero (zero when u_act has the wrong size or a non-finite entry).
  Eigen::VectorXd brakingInput(const Eigen::VectorXd& u_act) const;
  /// u -> chain-joint velocities at heading theta [rad]: (6.26) for the base, identity for the arm.
  Eigen::VectorXd jointVelocities(const Eigen::VectorXd& u, double theta) const;
  /// The end-effector point (tip link + options.tcp) [m].
  Vec3 endEffector(const Eigen::VectorXd& q) const;
  /// The I-O SFL point x_I of (6.27) on the floor [m].
  Eigen::Vector2d sflPoint(const Eigen::VectorXd& q) const;
  /// mu_sim of (6.32) over the arm's joints 2 .. n_a - 1.
  double manipulability(const Eigen::VectorXd& q) const;
  /// Surface distance of each link capsule to the closest operator capsule [m] (+inf without capsules).
  std::vector<double> linkDistances(const Eigen::VectorXd& q, const std::vector<rossini_core::Capsule>& human) const;

  /// A QP of the last step (for tests that check its solution independently): P, q, A, l, u over z.
  struct Problem {
    Eigen::MatrixXd P, A;
    Eigen::VectorXd q, l, u;
    /// Task QP: the lower bounds of its CBF rows (follow, orientation, manipulability, safety...) as the CBF
    /// conditions give them, before the safety slack relaxes the safety rows.
    Eigen::VectorXd cbf_lower;
  };
  /// The task QP of the last step and its solution z (x) and multipliers (y).
  const Problem& lastProblem() const { return problem_; }
  const rossini_core::QpResult& lastSolution() const { return solution_; }
  /// The safety QP of the last step that needed it (CbfOutput::safety_stage), and its solution.
  const Problem& lastSafetyProblem() const { return safety_problem_; }
  const rossini_core::QpResult& lastSafetySolution() const { return safety_solution_; }

 private:
  std::string checkInputs(const CbfInputs& in) const;
  void inputBounds(const CbfInputs& in, Eigen::VectorXd& lo, Eigen::VectorXd& hi) const;
  Eigen::MatrixXd inputJacobian(const Eigen::VectorXd& q, const rossini_core::Matrix6X& J) const;
  /// The safety rows a_s' u >= l_s (one per link capsule; l_s = -inf without an operator).
  void safetyRows(const CbfInputs& in, CbfOutput& out, Eigen::MatrixXd& a, Eigen::VectorXd& l) const;
  /// Minimum slacks of the safety rows within the intervals [lo, hi]; false if the QP failed.
  bool minimumSafetySlack(const Eigen::MatrixXd& a, const Eigen::VectorXd& l, const Eigen::VectorXd& lo,
                          const Eigen::VectorXd& hi, Eigen::VectorXd& slack, CbfOutput& out);

  rossini_core::KinematicChain chain_;
  CbfOptions options_;
  std::size_t na_ = 0, nu_ = 0, nlinks_ = 0, rows_ = 0;  ///< rows_: of the task QP
  Eigen::VectorXd u_min_, u_max_, a_max_;                ///< per input: velocity limits and acceleration limits
  Eigen::VectorXd q_lower_, q_upper_;                    ///< chain-joint position limits
  Problem problem_, safety_problem_;
  rossini_core::QpResult solution_, safety_solution_;
  std::unique_ptr<rossini_core::QpWorkspace> qp_, safety_qp_;
  Eigen::VectorXd last_u_;  ///< the last command (a candidate that may keep every safety row)
};

}  // namespace rossini_mobile
