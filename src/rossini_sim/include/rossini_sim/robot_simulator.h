/// @file robot_simulator.h
/// Kinematic simulator of one robot instance (no roscpp): integrates joint velocity, joint position and
/// mobile-base velocity commands at a fixed period within the joint position and velocity limits of the
/// URDF and the acceleration limits of robots/<model>.yaml, with a command watchdog.
///
/// Joint order and units are those of the model's kinematic chain ([rad], [m] for the prismatic base_x /
/// base_y virtual joints). Base velocities are in the platform frame `base_link` (x forward, y left).
#pragma once

#include <rossini_core/description.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace rossini_sim {

/// Limits and timing of the simulator, usually built by RobotSimulatorConfig::fromModel.
struct RobotSimulatorConfig {
  std::vector<std::string> joint_names;  ///< chain order, as in the URDF
  Eigen::VectorXd lower;                 ///< [rad | m] position limits (-inf for continuous joints)
  Eigen::VectorXd upper;                 ///< [rad | m] position limits (+inf for continuous joints)
  Eigen::VectorXd max_velocity;          ///< [rad/s | m/s] > 0
  Eigen::VectorXd max_acceleration;      ///< [rad/s^2 | m/s^2] > 0, also the deceleration limit
  rossini_core::RobotKind kind = rossini_core::RobotKind::Arm;
  rossini_core::BaseSpec base;  ///< only for DiffDrive / Omni
  double period = 0.002;        ///< [s] integration step, 1 / rate
  int watchdog_cycles = 25;     ///< steps without a fresh command after which the robot stops
  /// [s] a position set-point is reached this long after it arrived, at constant speed within the limits: the
  /// interpolator of a robot that streams set-points (thesis 4.3.3, the Schindler arm at T_r = 20 ms). 0: as
  /// fast as the limits allow, then the joints stop on it (a point-to-point command).
  double position_period = 0.0;

  /// Limits from a model and its chain; period = 1 / rate [Hz].
  static RobotSimulatorConfig fromModel(const rossini_core::RobotModel& model,
                                        const rossini_core::KinematicChain& chain, double rate, int watchdog_cycles);
};

/// Outcome of handing a command to the simulator.
struct CommandResult {
  bool accepted = false;
  std::string error;  ///< why the command was refused (empty when accepted)
};

/// Integrates one robot. For a mobile model the first three chain joints are the virtual joints
/// base_x, base_y (prismatic, in the model's root frame `odom`) and base_yaw. A base with a command rate below the
/// integration rate (config().base.command_rate, the MPO-500's 50 Hz) takes the last command it was given only on
/// its own grid, every 1 / command_rate from the start, and holds it in between (a zero-order hold).
///
/// Fail-safe behaviour: a refused command (wrong length, NaN/Inf), a command older than
/// watchdog_cycles steps, or no command at all makes the velocity reference zero, so the robot
/// decelerates at its acceleration limit and holds. The robot never moves on bad input.
class RobotSimulator {
 public:
  /// Starts at rest at q0 (clamped into the position limits). Throws std::invalid_argument when the
  /// configuration is inconsistent (sizes, non-positive limits or period, base limits of a mobile model).
  RobotSimulator(RobotSimulatorConfig config, const Eigen::VectorXd& q0);

  /// Joint velocity command [rad/s | m/s], one value per chain joint. For a mobile model the base
  /// entries are the velocities of base_x, base_y (in `odom`) and base_yaw; a differential drive keeps
  /// only their component along the current heading (it cannot move sideways).
  CommandResult commandVelocity(const std::vector<double>& velocity);
  /// Joint position command [rad | m], one value per chain joint, within the position limits. The
  /// joints move toward it as fast as the velocity and acceleration limits allow and stop on it, or, with
  /// config().position_period > 0, at the constant speed that reaches it after that period.
  /// For a mobile model the base entries must equal the current base position (the base is commanded
  /// through commandBaseVelocity); otherwise the command is refused.
  CommandResult commandPosition(const std::vector<double>& position);
  /// Mobile-base velocity in the platform frame: linear_x, linear_y [m/s], angular_z [rad/s].
  /// A differential drive refuses a non-zero linear_y (eq. 6.26: it moves only along its heading).
  CommandResult commandBaseVelocity(double linear_x, double linear_y, double angular_z);

  /// Advances the state by one period.
  void step();

  std::size_t dof() const { return static_cast<std::size_t>(q_.size()); }
  bool isMobile() const { return config_.kind != rossini_core::RobotKind::Arm; }
  const RobotSimulatorConfig& config() const { return config_; }
  /// Joint positions [rad | m].
  const Eigen::VectorXd& position() const { return q_; }
  /// Joint velocities [rad/s | m/s]; for a mobile model the base entries are in `odom`.
  const Eigen::VectorXd& velocity() const { return qd_; }
  /// Body velocity of the base (linear x, linear y [m/s], angular z [rad/s]) in `base_link`.
  const Eigen::Vector3d& baseBodyVelocity() const { return base_body_; }
  /// True when the next step brakes the joints (non-base): the last joint command has been used for
  /// watchdog_cycles steps, was refused, or none was ever received.
  bool jointWatchdogExpired() const { return joint_age_ >= config_.watchdog_cycles; }
  /// True when the next step brakes the base (same rule for the base commands).
  bool baseWatchdogExpired() const { return base_age_ >= config_.watchdog_cycles; }
  /// Number of steps since the start.
  std::size_t steps() const { return steps_; }

 private:
  enum class Mode { Hold, Velocity, Position };
  static constexpr int kNeverCommanded = 1 << 30;

  std::size_t firstArmJoint() const { return isMobile() ? 3 : 0; }
  CommandResult refuse(const std::string& reason);
  /// Next velocity of joint j toward reference velocity v_ref, within all of joint j's limits.
  double limitedVelocity(std::size_t j, double v_ref) const;
  void stepBase();

  RobotSimulatorConfig config_;
  Eigen::VectorXd q_, qd_;
  Mode mode_ = Mode::Hold;
  Eigen::VectorXd velocity_ref_;                        ///< used in Mode::Velocity
  Eigen::VectorXd position_ref_;                        ///< used in Mode::Position
  Eigen::Vector3d base_ref_ = Eigen::Vector3d::Zero();  ///< body-frame base velocity reference
  /// the last base command, taken as base_ref_ on the base's command grid (config().base.commandPeriod())
  Eigen::Vector3d base_pending_ = Eigen::Vector3d::Zero();
  std::size_t base_latch_steps_ = 1;                     ///< steps per base command period (1: every step)
  Eigen::Vector3d base_body_ = Eigen::Vector3d::Zero();  ///< body-frame base velocity
  int joint_age_ = kNeverCommanded;
  int base_age_ = kNeverCommanded;
  std::size_t steps_ = 0;
};

}  // namespace rossini_sim
