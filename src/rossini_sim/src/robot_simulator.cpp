#include "rossini_sim/robot_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace rossini_sim {

namespace {

/// Largest speed [unit/s] from which a joint can still stop within distance d [unit] decelerating at a
/// [unit/s^2] with explicit-Euler steps of dt: (v + a dt / 2)^2 <= 2 a d bounds the stopping distance of
/// the discrete sequence v, v - a dt, ... (see RobotSimulator::limitedVelocity).
double stoppableSpeed(double d, double a, double dt) {
  if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
  if (d <= 0.0) return 0.0;
  return std::max(0.0, std::sqrt(2.0 * a * d) - 0.5 * a * dt);
}

std::string joinIndex(const char* what, std::size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

/// Checks length and finiteness of a command; returns the problem or "".
std::string checkCommand(const std::vector<double>& values, std::size_t dof, const char* what) {
  if (values.size() != dof)
    return std::string(what) + " has " + std::to_string(values.size()) + " values, the robot has " +
           std::to_string(dof) + " joints";
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i])) return joinIndex(what, i) + " is not finite (" + std::to_string(values[i]) + ")";
  return "";
}

}  // namespace

RobotSimulatorConfig RobotSimulatorConfig::fromModel(const rossini_core::RobotModel& model,
                                                     const rossini_core::KinematicChain& chain, double rate,
                                                     int watchdog_cycles) {
  RobotSimulatorConfig c;
  c.joint_names = chain.jointNames();
  c.lower = chain.lowerLimits();
  c.upper = chain.upperLimits();
  c.max_velocity = chain.velocityLimits();
  c.max_acceleration = model.accelerationLimits();
  c.kind = model.kind;
  if (model.base) c.base = *model.base;
  if (!(rate > 0.0) || !std::isfinite(rate)) throw std::invalid_argument("rate must be > 0 Hz");
  c.period = 1.0 / rate;
  c.watchdog_cycles = watchdog_cycles;
  return c;
}

RobotSimulator::RobotSimulator(RobotSimulatorConfig config, const Eigen::VectorXd& q0) : config_(std::move(config)) {
  const auto n = static_cast<Eigen::Index>(config_.joint_names.size());
  if (config_.lower.size() != n || config_.upper.size() != n || config_.max_velocity.size() != n ||
      config_.max_acceleration.size() != n || q0.size() != n)
    throw std::invalid_argument("robot simulator: limits and initial configuration must have one value per joint (" +
                                std::to_string(n) + ")");
  if ((config_.max_velocity.array() <= 0.0).any() || (config_.max_acceleration.array() <= 0.0).any())
    throw std::invalid_argument("robot simulator: velocity and acceleration limits must be > 0");
  if (!(config_.period > 0.0)) throw std::invalid_argument("robot simulator: period must be > 0 s");
  if (!(config_.position_period >= 0.0) || !std::isfinite(config_.position_period))
    throw std::invalid_argument("robot simulator: position_period must be >= 0 s");
  if (config_.watchdog_cycles < 1) throw std::invalid_argument("robot simulator: watchdog_cycles must be >= 1");
  if (!q0.allFinite()) throw std::invalid_argument("robot simulator: initial configuration is not finite");
  if (isMobile()) {
    if (n < 3) throw std::invalid_argument("robot simulator: a mobile model needs the base_x, base_y, base_yaw joints");
    if (!(config_.base.max_linear_velocity > 0.0) || !(config_.base.max_angular_velocity > 0.0) ||
        !(config_.base.max_linear_acceleration > 0.0))
      throw std::invalid_argument("robot simulator: base velocity and acceleration limits must be > 0");
    const double base_period = config_.base.commandPeriod();
    if (!(base_period >= 0.0) || !std::isfinite(base_period))
      throw std::invalid_argument("robot simulator: the base's command rate must be >= 0 Hz");
    base_latch_steps_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(base_period / config_.period)));
  }
  q_ = q0.cwiseMax(config_.lower).cwiseMin(config_.upper);
  qd_ = Eigen::VectorXd::Zero(n);
  velocity_ref_ = Eigen::VectorXd::Zero(n);
  position_ref_ = q_;
}

CommandResult RobotSimulator::refuse(const std::string& reason) {
  mode_ = Mode::Hold;
  joint_age_ = kNeverCommanded;
  base_age_ = kNeverCommanded;
  base_ref_.setZero();
  base_pending_.setZero();
  return {false, reason};
}

CommandResult RobotSimulator::commandVelocity(const std::vector<double>& velocity) {
  const std::string problem = checkCommand(velocity, dof(), "velocity command");
  if (!problem.empty()) return refuse(problem);
  velocity_ref_ = Eigen::Map<const Eigen::VectorXd>(velocity.data(), static_cast<Eigen::Index>(velocity.size()));
  mode_ = Mode::Velocity;
  joint_age_ = 0;
  if (isMobile()) {
    const double yaw = q_(2), c = std::cos(yaw), s = std::sin(yaw);
    const double forward = c * velocity[0] + s * velocity[1];
    const double left = -s * velocity[0] + c * velocity[1];
    base_pending_ = {forward, config_.kind == rossini_core::RobotKind::Omni ? left : 0.0, velocity[2]};
    base_age_ = 0;
  }
  return {true, ""};
}

CommandResult RobotSimulator::commandPosition(const std::vector<double>& position) {
  const std::string problem = checkCommand(position, dof(), "position command");
  if (!problem.empty()) return refuse(problem);
  for (std::size_t j = 0; j < dof(); ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    if (position[j] < config_.lower(k) || position[j] > config_.upper(k))
      return refuse(joinIndex("position command", j) + " (" + config_.joint_names[j] +
                    ") = " + std::to_string(position[j]) + " is outside the limits [" +
                    std::to_string(config_.lower(k)) + ", " + std::to_string(config_.upper(k)) + "]");
    if (j < firstArmJoint() && std::abs(position[j] - q_(k)) > 1e-3)
      return refuse(joinIndex("position command", j) + " (" + config_.joint_names[j] +
                    ") differs from the current base position: command the base through its Twist topic");
  }
  position_ref_ = Eigen::Map<const Eigen::VectorXd>(position.data(), static_cast<Eigen::Index>(position.size()));
  mode_ = Mode::Position;
  joint_age_ = 0;
  return {true, ""};
}

CommandResult RobotSimulator::commandBaseVelocity(double linear_x, double linear_y, double angular_z) {
  if (!isMobile()) return refuse("base velocity command for a robot without a mobile base");
  if (!std::isfinite(linear_x) || !std::isfinite(linear_y) || !std::isfinite(angular_z))
    return refuse("base velocity command is not finite (linear.x " + std::to_string(linear_x) + ", linear.y " +
                  std::to_string(linear_y) + ", angular.z " + std::to_string(angular_z) + ")");
  if (config_.kind == rossini_core::RobotKind::DiffDrive && linear_y != 0.0)
    return refuse("base velocity command has linear.y = " + std::to_string(linear_y) +
                  " but a differential drive cannot move sideways");
  base_pending_ = {linear_x, linear_y, angular_z};
  base_age_ = 0;
  return {true, ""};
}

double RobotSimulator::limitedVelocity(std::size_t j, double v_ref) const {
  const auto k = static_cast<Eigen::Index>(j);
  const double a = config_.max_acceleration(k), dt = config_.period, v = qd_(k);
  // Position limits: never faster toward a limit than what can still be stopped before it. On the boundary
  // (v + a dt/2)^2 = 2 a d, decelerating by exactly a dt keeps the next step on the boundary, so the bound
  // and the acceleration limit never conflict.
  const double v_hi = stoppableSpeed(config_.upper(k) - q_(k), a, dt);
  const double v_lo = stoppableSpeed(q_(k) - config_.lower(k), a, dt);
  const double v_target = std::clamp(std::clamp(v_ref, -config_.max_velocity(k), config_.max_velocity(k)), -v_lo, v_hi);
  return std::clamp(v_target, v - a * dt, v + a * dt);
}

void RobotSimulator::step() {
  const double dt = config_.period;
  const bool fresh = !jointWatchdogExpired();
  for (std::size_t j = firstArmJoint(); j < dof(); ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    double v_ref = 0.0;
    if (fresh && mode_ == Mode::Velocity) {
      v_ref = velocity_ref_(k);
    } else if (fresh && mode_ == Mode::Position) {
      const double e = position_ref_(k) - q_(k);
      const double left = config_.position_period - static_cast<double>(joint_age_) * dt;
      if (left > 0.5 * dt) {
        // Interpolating a streamed set-point: the constant speed that reaches it when the period ends (the next
        // set-point is due then; if it does not come, the rule below brakes onto this one).
        v_ref = e / std::max(dt, left);
      } else {
        // Arrive on the target: the stoppable speed over the remaining error, or the exact landing speed.
        const double bound = stoppableSpeed(std::abs(e), config_.max_acceleration(k), dt);
        const double landing = std::abs(e) / dt;
        v_ref = std::copysign(bound > 0.0 ? std::min(bound, landing) : landing, e);
      }
    }
    qd_(k) = limitedVelocity(j, v_ref);
    q_(k) = std::clamp(q_(k) + qd_(k) * dt, config_.lower(k), config_.upper(k));
  }
  if (isMobile()) {
    if (steps_ % base_latch_steps_ == 0) base_ref_ = base_pending_;
    stepBase();
  }
  if (joint_age_ < kNeverCommanded) ++joint_age_;
  if (base_age_ < kNeverCommanded) ++base_age_;
  ++steps_;
}

void RobotSimulator::stepBase() {
  const double dt = config_.period;
  const rossini_core::BaseSpec& b = config_.base;
  const Eigen::Vector3d ref = baseWatchdogExpired() ? Eigen::Vector3d::Zero() : base_ref_;

  // Linear: speed limit, then acceleration limit on the velocity vector (x forward, y left).
  Eigen::Vector2d lin_ref = ref.head<2>();
  if (config_.kind == rossini_core::RobotKind::DiffDrive) lin_ref.y() = 0.0;
  if (lin_ref.norm() > b.max_linear_velocity) lin_ref *= b.max_linear_velocity / lin_ref.norm();
  Eigen::Vector2d dv = lin_ref - base_body_.head<2>();
  const double max_dv = b.max_linear_acceleration * dt;
  if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
  Eigen::Vector2d lin = base_body_.head<2>() + dv;

  // Angular: like a joint (base_yaw limits and acceleration), capped by the base's angular limit.
  const double omega_ref = std::clamp(ref.z(), -b.max_angular_velocity, b.max_angular_velocity);
  const double omega = limitedVelocity(2, omega_ref);

  // Integrate with the mid-step heading (exact for a straight line, second order on arcs).
  const double yaw_mid = q_(2) + 0.5 * omega * dt, c = std::cos(yaw_mid), s = std::sin(yaw_mid);
  Eigen::Vector2d world_velocity(c * lin.x() - s * lin.y(), s * lin.x() + c * lin.y());
  Eigen::Vector2d next = q_.head<2>() + world_velocity * dt;
  if ((next.array() < config_.lower.head<2>().array()).any() ||
      (next.array() > config_.upper.head<2>().array()).any()) {
    // The virtual x/y joints end tens of metres away: hold the base there rather than slide along a limit.
    lin.setZero();
    world_velocity.setZero();
    next = q_.head<2>();
  }
  base_body_ = {lin.x(), lin.y(), omega};
  q_.head<2>() = next;
  qd_.head<2>() = world_velocity;
  qd_(2) = omega;
  q_(2) = std::clamp(q_(2) + omega * dt, config_.lower(2), config_.upper(2));
}

}  // namespace rossini_sim
