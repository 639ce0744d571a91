/// @file execution_controller.h
/// One control cycle of the flexible execution layer (section 3.4.2): path-velocity decomposition of
/// the current merged trajectory (eq. 3.2-3.3 with s = the trajectory's own time, so the nominal
/// s_dot = 1), control points toward the human capsules (eq. 3.17, 3.14), the scaling problem (3.16),
/// the command (3.18), the s update (3.19), the state for the planner (3.20) and beta (3.21).
///
/// Inputs are checked first; the robot side fails safe. Non-finite or stale joint states, missing,
/// stale or invalid separation (RS4) or shells (perception), an RS4 stop, or no trajectory give
/// alpha = 0 and a zero command, with `hold_reason` naming the cause.
///
/// Protective stop (ISO/TS 15066, clause 5.5.4; BrakingEnvelope derives the condition term by term): besides
/// the speed rows of (3.16), which limit each point's speed *toward* the human, every cycle checks that the
/// robot, moving with this cycle's command for its reaction time and then braking every joint at its
/// deceleration limit, keeps C + Z_d + Z_r from every human capsule grown by the distance it can cover in
/// (shell age + time into the stop), from its measured speed within `human_bound`. If it would not, the
/// command is zero (alpha = 0) and `protective_stop` is set. This also covers motion tangential to the
/// human, which the rows of (3.16) leave free. With retreat_in_protective_stop the robot may still move along
/// its path, as long as that leaves a braking envelope no closer than holding would over the same time; a
/// beta replan can then take it away. Two motions are tried: every point with v_max = 0 (no point moves toward
/// the human), then the rows of (3.16) as they are (only the points inside their protective distance are
/// held back: a far link may swing toward him while the near one leaves).
///
/// RS4 channel (section 4.2.4, "the trajectory scaling exploits the data computed by the RS4"): besides RS4's stop
/// and its global bound delta_s, RS4's output gives ISO/TS 15066 rows of (3.16), per moving link from RS4's
/// per-link separation (the link's closest human voxel): J_r = n^T J(q, x_R) (eq. 4.1, 3.17) at the link's point x_R,
/// with v_max of eq. 3.14 at that distance minus `separation_distance_margin` (voxel quantisation) and the human speed
/// max(RS4's v_h, human_bound.max_speed) (RS4's v_h alone with human_bound.max_acceleration = 0, the thesis' model:
/// RS4's filtered centroid speed lags a walk and misses a reaching hand), and with the detection in the reaction time:
/// T_r + the separation's age + one frame period (ISO/TS 15066's T_r covers the sensing). Each link gets rows at RS4's
/// point and at both ends of its axis, each along the direction within `separation_direction_cone` of n in which the
/// point moves fastest this cycle. A Separation without per-link entries gives these rows from RS4's closest pair,
/// attached to the moving link nearest to x_R. The shells' rows stay; each channel alone bounds the speed toward the
/// human.
///
/// beta is raised only when the human shells keep alpha at or below alpha_min (an ISO row binds or the
/// protective stop holds): not for input faults, not when RS4's delta_s is the bound (a new path cannot
/// raise RS4's global bound), and not when the robot's own acceleration rows are (after a merge, at the
/// end of a trajectory).
///
/// Frames: human capsules in `world`; the chain's root sits at `base` in `world`.
#pragma once

#include "rossini_execution/braking_envelope.h"
#include "rossini_execution/dynamic_planner.h"
#include "rossini_execution/trajectory_scaler.h"

#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>
#include <rossini_core/ssm.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace rossini_execution {

struct ExecutionControllerOptions {
  ScalingLimits limits;             ///< joint limits, T_r (control period) and alpha_min
  rossini_core::SsmParameters ssm;  ///< eq. 3.14 parameters
  double input_timeout = 0.1;       ///< [s] joint states, separation and shells older than this stop the robot
  double tracking_gain = 20.0;      ///< [1/s] position feedback toward q(s), scaled with the command
  double goal_tolerance = 1e-3;     ///< [rad | m] max joint error at the end of a trajectory
  bool use_separation = true;       ///< require RS4's Separation (delta_s, stop)
  bool use_shells = true;           ///< require the perception's human shells
  /// false: the protective stop holds the robot (alpha = 0); true: in the protective stop the robot may
  /// still move if its braking envelope comes no closer to the human than holding (see the file comment)
  bool retreat_in_protective_stop = false;
  /// [m] >= 0: the ISO/TS 15066 rows (eq. 3.14) use each point's distance minus this margin, so that a robot
  /// slowed to rest by them stops this much outside the protective distance, and tracking noise or its own
  /// one-cycle lag do not carry it into the protective stop (where only retreating is allowed, if at all)
  double speed_limit_margin = 0.0;
  /// RS4's closest pair gives an ISO/TS 15066 row (see the file comment); needs use_separation
  bool use_separation_rows = true;
  /// [m] >= 0 subtracted from RS4's d_min before eq. 3.14: d_min joins voxel centres, so the true surfaces can be
  /// up to half a voxel diagonal nearer on each side (sqrt(3) x the voxel edge in all)
  double separation_distance_margin = 0.0866;
  /// [s] > 0 RS4's frame period: a change is seen at most one frame after it happens
  double separation_frame_period = 1.0 / 24.0;
  /// [rad] in [0, pi]: each RS4 row bounds the point's speed along every direction within this angle of RS4's n
  /// (RS4's closest voxel may be another part of the operator than the truly closest one)
  double separation_direction_cone = M_PI / 2;
  /// what the operator can do while the robot stops (the protective stop's braking envelope)
  HumanMotionBound human_bound;
  /// Checks the options against a chain of `dof` joints; throws std::invalid_argument whose message starts
  /// with the name of the bad field as the nodelet's parameter (alpha_min for limits.alpha_min,
  /// human_max_speed / human_max_acceleration for human_bound).
  void validate(std::size_t dof) const;
};

/// The human shells at one instant, in `world`.
struct HumanShells {
  double stamp = 0.0;  ///< [s]
  bool valid = false;
  std::string reason;  ///< why !valid
  std::vector<rossini_core::Capsule> capsules;
  std::vector<rossini_core::Vec3> velocities;  ///< [m/s] one per capsule
};

/// One link's entry of RS4's per-link separation, in `world`.
struct LinkSeparationInput {
  std::string link;
  double distance = std::numeric_limits<double>::infinity();    ///< [m]; +inf: no human voxel
  rossini_core::Vec3 robot_point = rossini_core::Vec3::Zero();  ///< [m] on the link (RS4's padded capsule)
  rossini_core::Vec3 direction = rossini_core::Vec3::Zero();    ///< unit robot -> human; zero: undefined
};

/// RS4's output relevant to the scaling.
struct SeparationInput {
  double stamp = 0.0;  ///< [s]
  bool valid = false;
  bool stop = false;
  double delta_s = 0.0;
  std::string reason;
  /// [m] d_min between the closest human and robot voxels; +inf when RS4 sees no human
  double min_distance = std::numeric_limits<double>::infinity();
  rossini_core::Vec3 closest_robot_point = rossini_core::Vec3::Zero();  ///< [m] x_R in `world`
  rossini_core::Vec3 direction = rossini_core::Vec3::Zero();  ///< n_RH, unit robot -> human in `world`; zero: undefined
  double human_speed = 0.0;                                   ///< [m/s] v_h toward the robot (>= 0)
  std::vector<LinkSeparationInput> links;                     ///< per link; empty: only the closest pair

  /// A valid separation at `stamp` [s] without a stop, bound `delta_s`, and no human seen.
  static SeparationInput clear(double stamp, double delta_s = 1.0) {
    SeparationInput s;
    s.stamp = stamp;
    s.valid = true;
    s.delta_s = delta_s;
    return s;
  }
};

struct ControlInputs {
  double time = 0.0;         ///< [s] cycle time (the joint state's stamp)
  Eigen::VectorXd q, q_dot;  ///< measured joint state, chain order
  std::optional<HumanShells> shells;
  std::optional<SeparationInput> separation;
};

/// Why a cycle forced alpha = 0 (the text is in ControlOutput::hold_reason).
enum class HoldCause {
  None,        ///< inputs good (alpha may still be 0 because of the rows of (3.16) or the protective stop)
  JointState,  ///< joint state non-finite or of the wrong size
  Separation,  ///< RS4 separation missing, stale, invalid or non-finite
  Rs4Stop,     ///< RS4 says stop
  Shells,      ///< human shells missing, stale, invalid or non-finite
  Idle,        ///< no trajectory
  Held,        ///< the caller's hold() (e.g. replanning failed)
  External,    ///< externalHold(): an operator or the cell's PLC paused the robot (the nodelet's hold service)
};

/// [s] of trajectory time that counts as progress when a task is watched for being stuck (the nodelet's
/// give_up_timeout): creeping at a tiny alpha (eq. 3.14 near d = C) is no progress.
inline constexpr double kMinTaskProgress = 0.1;
/// Scaling factors at or below this count as "the controller holds the robot" for the planner
/// (MotionSupervisor::tick's at_rest).
inline constexpr double kAtRestAlpha = 1e-3;

struct ControlOutput {
  Eigen::VectorXd q_dot_cmd;         ///< eq. 3.18 (+ scaled tracking feedback); zero on hold
  ScalingResult scaling;             ///< alpha, beta, binding
  std::vector<ControlPoint> points;  ///< the rows of (3.16)
  double delta_s = 0.0;              ///< upper bound used for alpha
  double s = 0.0;                    ///< trajectory time after the update (3.19)
  double s_dot = 1.0;                ///< nominal path speed
  std::string hold_reason;           ///< non-empty when an input condition forced alpha = 0
  HoldCause hold_cause = HoldCause::None;
  bool protective_stop = false;   ///< the braking envelope of this cycle's command reached the human
  EnvelopeCheck envelope;         ///< that check (clearance, link, time into the stop)
  std::string protective_detail;  ///< why the stop, and whether the robot holds or retreats (and why not)
  bool finished = false;          ///< the trajectory ended and the robot is at its goal
};

class ExecutionController {
 public:
  /// `chain` is the robot's kinematic chain whose root sits at `base` in `world`. Throws
  /// std::invalid_argument for limits that do not match the chain.
  ExecutionController(rossini_core::KinematicChain chain, const Eigen::Isometry3d& base,
                      ExecutionControllerOptions options);

  /// Starts following `trajectory` from its beginning.
  void follow(const JointTrajectory& trajectory);
  /// Replaces the trajectory by a merged one (same time axis): s is kept (eq. 3.15).
  void replace(const JointTrajectory& trajectory);
  /// Drops the trajectory: the next cycles command zero (the robot brakes at its limits and holds).
  void clear();
  /// Forces alpha = 0 with `reason` until release() (e.g. replanning failed); empty reason releases.
  void hold(const std::string& reason) { hold_ = reason; }
  /// A pause requested from outside the execution layer (Pilz-style hold / unhold): alpha = 0 with `reason`
  /// until releaseExternalHold(); independent of hold(), which the task execution sets and clears itself. The
  /// trajectory is kept, so the robot resumes where it stopped.
  void externalHold(const std::string& reason) { external_hold_ = reason.empty() ? "external hold" : reason; }
  void releaseExternalHold() { external_hold_.clear(); }
  bool externallyHeld() const { return !external_hold_.empty(); }

  ControlOutput step(const ControlInputs& in);

  /// The ISO/TS 15066 rows of RS4's separation at configuration q and cycle time `time` (see the file comment):
  /// one per moving link with a finite distance and a direction, named "rs4:<link>"; entries naming a link the chain
  /// does not have are skipped (and counted in `unknown_links`).
  /// `q_prime`: this cycle's direction q' (what alpha scales; empty: the rows use RS4's n as it is).
  std::vector<ControlPoint> separationPoints(const SeparationInput& separation, const Eigen::VectorXd& q, double time,
                                             const Eigen::VectorXd& q_prime = {},
                                             std::size_t* unknown_links = nullptr) const;

  bool hasTrajectory() const { return !trajectory_.empty(); }
  double s() const { return s_; }
  bool lastBeta() const { return last_beta_; }
  const rossini_core::KinematicChain& chain() const { return chain_; }
  const ExecutionControllerOptions& options() const { return options_; }
  /// Sets alpha_min, the threshold of beta (eq. 3.21), at run time. A tuning value, not a safety limit: the ISO/TS
  /// 15066 rows bound alpha whatever it is. Throws std::invalid_argument outside [0, 1) and keeps the old value.
  void setAlphaMin(double alpha_min);

 private:
  /// Why the inputs do not allow motion, or "" (and delta_s set); `cause` says which input.
  std::string checkInputs(const ControlInputs& in, double* delta_s, HoldCause* cause) const;
  /// The joint velocity the robot holds during the next period when commanded `command`.
  Eigen::VectorXd nextVelocity(const Eigen::VectorXd& q_dot, const Eigen::VectorXd& command) const;
  /// Checks the braking envelope of out->scaling; when it reaches the human, replaces out->scaling by the
  /// held (or, with retreat_in_protective_stop, the retreating) solution of `si`.
  void protectiveStop(const ControlInputs& in, const HumanShells& root, ScalingInput si, ControlOutput* out) const;
  rossini_core::KinematicChain chain_;
  Eigen::Isometry3d base_, base_inverse_;
  ExecutionControllerOptions options_;
  TrajectoryScaler scaler_;
  BrakingEnvelope envelope_;
  JointTrajectory trajectory_;
  double s_ = 0.0;
  bool last_beta_ = false;
  std::string hold_;
  std::string external_hold_;
};

/// Human capsules and velocities in `world` expressed in the frame of `root_in_world`.
HumanShells toRootFrame(const HumanShells& world, const Eigen::Isometry3d& root_in_world);

}  // namespace rossini_execution
