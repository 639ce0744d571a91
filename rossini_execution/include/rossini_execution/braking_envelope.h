/// @file braking_envelope.h
/// The protective stop of the execution layer (ISO/TS 15066, clause 5.5.4): may the robot take this
/// command, and still be at rest before any part of it can touch the human?
///
/// ISO/TS 15066 eq. (1), the thesis' eq. 3.4, asks that the separation never falls below
///   S_p = S_h + S_r + S_s + C + Z_d + Z_r
/// where
///   S_h = v_h (T_r + T_s)  the operator's travel while the robot reacts and stops,
///   S_r                    the robot's travel during its reaction time T_r,
///   S_s                    the robot's travel while it brakes (stopping time T_s),
///   C                      the intrusion distance (a body part reaching past the detected shape),
///   Z_d, Z_r               the position uncertainties of the operator and of the robot.
/// The speed rows of (3.16) evaluate S_r and S_s along the closest-point normal with a Cartesian
/// deceleration a (eq. 3.14). The stop condition here does not rely on those approximations; it evaluates
/// each term on the robot's own braking motion (issue 22: a hand reaching for a moving link touched it while
/// the arm still braked):
///   - the robot moves for T_r with the joint velocity it will hold during the next period (`velocity`: the
///     command, limited by the acceleration limits), then each joint j brakes at its own deceleration a_j,
///     T_s = max_j |v_j| / a_j; the link capsules are sampled along this joint-space motion (S_r, S_s), every
///     capsule swept: between two samples no point of a capsule travels more than L = 1.1 times its largest
///     end-point chord (arcs up to 1 rad), and its distance to the human changes no faster than it moves, so
///     over the interval the distance is at least min(d_i, d_next, (d_i + d_next - L) / 2) (L / 2 less for a
///     capsule passing by, nothing less for one moving straight away);
///   - every human capsule (not only the one nearest each link) grows by the distance its fastest point can
///     cover in (age + t) at time t of the stop (S_h): starting from the capsule's measured speed |v_h| in any
///     direction (the operator may turn toward any part of the robot faster than the robot stops), speeding
///     up at HumanMotionBound::max_acceleration to HumanMotionBound::max_speed (ISO 13855's 2.0 m/s hand
///     speed), over the age of the shells too, since he moved while they travelled. A measured speed alone
///     is not enough: a hand at rest beside a moving link can be at 2 m/s before the link has stopped;
///   - C + Z_d + Z_r is the clearance every sample must keep.
/// The robot must stop when some sample is closer than C + Z_d + Z_r to the grown human: then the command is
/// zero, and braking from the current velocity is the motion the previous cycle checked.
///
/// Frames: capsules and velocities in the kinematic chain's root frame. Units SI.
#pragma once

#include <rossini_core/geometry.h>
#include <rossini_core/kinematics.h>
#include <rossini_core/ssm.h>

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <vector>

namespace rossini_execution {

/// The robot's stopping performance (ISO/TS 15066 5.5.4 asks for the robot's own values).
struct StoppingPerformance {
  Eigen::VectorXd deceleration;  ///< [rad/s^2 | m/s^2] per chain joint, > 0: what each joint holds when braking
  double reaction_time = 0.0;    ///< [s] T_r >= 0: from the measured state to the start of braking

  /// Throws std::invalid_argument naming the bad field.
  void validate(std::size_t dof) const;
};

/// What the operator can do while the robot stops (the operator class the protective stop is safe for).
struct HumanMotionBound {
  double max_speed = 2.0;  ///< [m/s] ISO 13855's hand approach speed K; a faster measured speed is used as measured
  /// [m/s^2] how fast a body part can speed up. 20 m/s^2: a minimum-jerk reach (Flash & Hogan 1985) of 0.3 m
  /// in 0.3 s peaks at 1.9 m/s and 5.77 * 0.3 / 0.3^2 = 19 m/s^2. 0: the measured speed holds during the stop
  /// (the model behind the thesis' eq. 3.14, not safe against a hand that starts to move).
  double max_acceleration = 20.0;

  /// [m] the farthest a point moving at `speed` now can be after `t` [s].
  double reach(double speed, double t) const;
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// The worst place of one braking envelope.
struct EnvelopeCheck {
  bool stop = false;  ///< some sample comes within C + Z_d + Z_r of the grown human
  double clearance = std::numeric_limits<double>::infinity();  ///< [m] min over samples of distance - (C + Z_d + Z_r)
  std::size_t link = 0;        ///< index into KinematicChain::linkCapsules() of that place
  std::size_t human = 0;       ///< index of the human capsule
  double time = 0.0;           ///< [s] of that sample, from now
  double stopping_time = 0.0;  ///< [s] T_r + T_s
  double duration = 0.0;       ///< [s] of the envelope: stopping_time, or min_duration if longer
  int samples = 0;             ///< configurations evaluated (0: the bound ruled a stop out)
};

class BrakingEnvelope {
 public:
  static constexpr double kDefaultJointStep = 0.02;  ///< [rad | m] see check()

  /// Throws std::invalid_argument for invalid performance or SSM parameters.
  BrakingEnvelope(StoppingPerformance performance, HumanMotionBound human, rossini_core::SsmParameters ssm,
                  std::size_t dof);

  /// The check for a robot at q whose joints move with `velocity` during the reaction time and then brake.
  /// `human` and `human_velocities` (one per capsule, the fastest point of the capsule) in the chain's root
  /// frame, measured `human_age` [s] ago. The envelope lasts until the robot rests, or `min_duration` [s] if
  /// longer (the robot at rest meanwhile): two motions are compared over the same time. No joint moves more
  /// than `joint_step` [rad | m] between two samples (at most 64 per phase): a finer step loses less clearance
  /// in the sweep. Non-finite input, a step <= 0 or mismatched sizes give stop = true.
  EnvelopeCheck check(const rossini_core::KinematicChain& chain, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& velocity, const std::vector<rossini_core::Capsule>& human,
                      const std::vector<rossini_core::Vec3>& human_velocities, double human_age,
                      double min_duration = 0.0, double joint_step = kDefaultJointStep) const;

  /// The joint positions at time t >= 0 of the stop: q + velocity t during T_r, then each joint braking
  /// at its deceleration until it rests.
  Eigen::VectorXd configurationAt(const Eigen::VectorXd& q, const Eigen::VectorXd& velocity, double t) const;
  /// [s] T_r + max_j |velocity_j| / a_j
  double stoppingTime(const Eigen::VectorXd& velocity) const;

  const StoppingPerformance& performance() const { return performance_; }
  const HumanMotionBound& humanBound() const { return human_; }

 private:
  /// [m] the farthest any point of the robot at q (capsules `now`) travels during the stop.
  double robotReach(const rossini_core::KinematicChain& chain, const Eigen::VectorXd& q,
                    const std::vector<rossini_core::Capsule>& now, const Eigen::VectorXd& velocity) const;
  /// [s] the sample times of check(), from 0 to t_end.
  std::vector<double> sampleTimes(const Eigen::VectorXd& velocity, double t_end, double joint_step) const;
  /// The sampled envelope's worst place into `out` (clearance, link, human, time, samples, stop); `now` are
  /// the capsules at q.
  void sweep(const rossini_core::KinematicChain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& velocity,
             const std::vector<rossini_core::Capsule>& now, const std::vector<double>& times,
             const std::vector<rossini_core::Capsule>& human, const std::vector<rossini_core::Vec3>& human_velocities,
             double age, EnvelopeCheck* out) const;

  StoppingPerformance performance_;
  HumanMotionBound human_;
  rossini_core::SsmParameters ssm_;
};

}  // namespace rossini_execution
