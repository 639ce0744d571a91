/// @file ssm.h
/// ISO/TS 15066 speed and separation monitoring (thesis section 3.3).
///
/// Protective separation distance, eq. 3.4 with the approximations 3.8-3.13:
///   S_p = S_h + S_r + S_s + C + Z_d + Z_r
///   S_h = v_h (v_r / a + T_r),  S_r = v_r T_r,  S_s = v_r^2 / (2 a)
/// where v_h is the human speed toward the robot, v_r the robot speed toward the human, a = a_max the
/// robot's maximum deceleration (absolute value) and T_r its reaction time.
///
/// Derivation of the maximum robot speed (eq. 3.14). With K = C + Z_d + Z_r - S_p, eq. 3.4 becomes
///   v_r^2 / (2 a) + v_r (v_h / a + T_r) + v_h T_r + K = 0.
/// Multiplying by 2a:  v_r^2 + 2 v_r (v_h + a T_r) + 2 a (v_h T_r + K) = 0, whose non-negative root is
///   v_r = -(v_h + a T_r) + sqrt((v_h + a T_r)^2 - 2 a (v_h T_r + K))
///       = sqrt(v_h^2 + (a T_r)^2 - 2 K a) - a T_r - v_h.
/// The printed eq. 3.14 puts "- a T_r - v_h" inside the square root; the root belongs to the first three
/// terms only. Check with the Fig. 3.2 parameters (v_h = 2 m/s, a = 7.5 m/s^2, T_r = 2 ms,
/// C + Z_d + Z_r = 1.3 m): at S_p = 2.0 m, sqrt(4 + 2.25e-4 + 10.5) - 0.015 - 2 = 1.793 m/s; at
/// S_p = 1.3 m the root is negative, so the robot must not move toward the human (0 m/s).
#pragma once

#include <string>
#include <vector>

namespace rossini_core {

/// Parameters of eq. 3.4 / 3.14.
struct SsmParameters {
  double max_deceleration = 0.0;            ///< a_max [m/s^2], absolute value, > 0
  double reaction_time = 0.0;               ///< T_r [s], >= 0
  double intrusion_distance = 0.0;          ///< C [m], >= 0
  double human_position_uncertainty = 0.0;  ///< Z_d [m], >= 0
  double robot_position_uncertainty = 0.0;  ///< Z_r [m], >= 0

  /// C + Z_d + Z_r [m]
  double constantTerms() const { return intrusion_distance + human_position_uncertainty + robot_position_uncertainty; }
  /// Throws std::invalid_argument naming the offending parameter.
  void validate() const;
};

/// Named presets: "fig3_2" (Fig. 3.2: a = 7.5 m/s^2, T_r = 2 ms, C + Z_d + Z_r = 1.3 m, all of it
/// attributed to C), "table4_3" (Table 4.3: a = 3.71 m/s^2, T_r = 2 ms, C = 0.21 m, Z_d = 0, Z_r = 0.01 m)
/// and "prbt_sec3_5" (the PRBT of section 3.5, which gives no values: a = 1.54 m/s^2,
/// the flange's deceleration when joint 1 brakes at its 3.49 rad/s^2 limit in the q_i <-> q_f sweep;
/// T_r = 50 ms, the 20 Hz set-point period; C, Z_d, Z_r of Table 4.3). Throws std::invalid_argument for
/// an unknown name, listing the known ones.
SsmParameters ssmPreset(const std::string& name);
/// Names accepted by ssmPreset().
std::vector<std::string> ssmPresetNames();

/// The parameters for a robot that takes a new command every `command_period` [s]: T_r is at least that
/// period, since such a robot cannot react to a new speed limit sooner (thesis 4.3.3: the Schindler arm is
/// position controlled at T_r = 20 ms, the Whirlpool CR-35iA at T_r = 100 ms). A shorter preset T_r is
/// raised to the period, a longer one is kept. Throws std::invalid_argument for a period that is not > 0.
SsmParameters ssmForCommandPeriod(SsmParameters p, double command_period);

/// Protective separation distance S_p [m] (eq. 3.4 with 3.11-3.13) for a human speed v_h [m/s] toward
/// the robot and a robot speed v_r [m/s] toward the human. Negative speeds (moving apart) count as 0,
/// which is the conservative reading of the standard.
double protectiveSeparationDistance(double human_speed, double robot_speed, const SsmParameters& p);

/// Maximum robot speed toward the human [m/s] (eq. 3.14, derived above) at the current separation
/// distance [m] and human speed toward the robot [m/s]. Always >= 0. Fail-safe: a non-finite input
/// gives 0; a negative human speed counts as 0.
double maxRobotSpeed(double separation, double human_speed, const SsmParameters& p);

}  // namespace rossini_core
