#include "rossini_core/ssm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rossini_core {

void SsmParameters::validate() const {
  auto check = [](double v, bool ok, const char* name) {
    if (!std::isfinite(v) || !ok) throw std::invalid_argument(std::string("SSM parameter ") + name + " is invalid");
  };
  check(max_deceleration, max_deceleration > 0.0, "max_deceleration (a_max, must be > 0 m/s^2)");
  check(reaction_time, reaction_time >= 0.0, "reaction_time (T_r, must be >= 0 s)");
  check(intrusion_distance, intrusion_distance >= 0.0, "intrusion_distance (C, must be >= 0 m)");
  check(human_position_uncertainty, human_position_uncertainty >= 0.0,
        "human_position_uncertainty (Z_d, must be >= 0 m)");
  check(robot_position_uncertainty, robot_position_uncertainty >= 0.0,
        "robot_position_uncertainty (Z_r, must be >= 0 m)");
}

std::vector<std::string> ssmPresetNames() { return {"fig3_2", "table4_3", "prbt_sec3_5"}; }

SsmParameters ssmPreset(const std::string& name) {
  SsmParameters p;
  if (name == "fig3_2") {
    p.max_deceleration = 7.5;
    p.reaction_time = 0.002;
    p.intrusion_distance = 1.3;  // the caption gives only C + Z_d + Z_r = 1.3 m
    return p;
  }
  if (name == "table4_3") {
    p.max_deceleration = 3.71;  // printed as -3.71 m/s^2: a deceleration, used as absolute value
    p.reaction_time = 0.002;
    p.intrusion_distance = 0.21;
    p.human_position_uncertainty = 0.0;
    p.robot_position_uncertainty = 0.01;
    return p;
  }
  if (name == "prbt_sec3_5") {
    // Section 3.5 gives no SSM values for the PRBT; ISO/TS 15066 asks for the robot's own stopping
    // performance. a: joint 1 braking at the PRBT's 3.49 rad/s^2 (Pilz joint_limits.yaml) moves the flange,
    // 0.44 m from the axis in the q_i <-> q_f sweep, at 3.49 * 0.44 = 1.54 m/s^2. T_r: the PRBT takes a new
    // set-point every 50 ms (20 Hz), as Table 4.3's T_r = 2 ms is the UR10e's 500 Hz period.
    p.max_deceleration = 1.54;
    p.reaction_time = 0.05;
    p.intrusion_distance = 0.21;  // C, Z_d, Z_r as in Table 4.3
    p.human_position_uncertainty = 0.0;
    p.robot_position_uncertainty = 0.01;
    return p;
  }
  std::string known;
  for (const auto& n : ssmPresetNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown SSM preset '" + name + "' (known: " + known + ")");
}

SsmParameters ssmForCommandPeriod(SsmParameters p, double command_period) {
  if (!(std::isfinite(command_period) && command_period > 0.0))
    throw std::invalid_argument("command period must be > 0 s, not " + std::to_string(command_period));
  p.reaction_time = std::max(p.reaction_time, command_period);
  return p;
}

double protectiveSeparationDistance(double human_speed, double robot_speed, const SsmParameters& p) {
  const double vh = std::max(0.0, human_speed);
  const double vr = std::max(0.0, robot_speed);
  const double a = p.max_deceleration;
  const double s_h = vh * (vr / a + p.reaction_time);  // eq. 3.11
  const double s_r = vr * p.reaction_time;             // eq. 3.12
  const double s_s = vr * vr / (2.0 * a);              // eq. 3.13
  return s_h + s_r + s_s + p.constantTerms();          // eq. 3.4
}

double maxRobotSpeed(double separation, double human_speed, const SsmParameters& p) {
  if (!std::isfinite(separation) || !std::isfinite(human_speed)) return 0.0;
  const double vh = std::max(0.0, human_speed);
  const double a = p.max_deceleration;
  const double aTr = a * p.reaction_time;
  const double K = p.constantTerms() - separation;
  const double radicand = vh * vh + aTr * aTr - 2.0 * K * a;  // eq. 3.14, root placed as derived in ssm.h
  if (radicand <= 0.0) return 0.0;
  return std::max(0.0, std::sqrt(radicand) - aTr - vh);
}

}  // namespace rossini_core
