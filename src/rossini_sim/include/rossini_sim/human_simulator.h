/// @file human_simulator.h
/// Scripted capsule human (no roscpp): plays a HumanScript on the skeleton of human/human.yaml.
/// The body moves on the floor (position, heading), the arms follow wrist targets through a two-link
/// inverse kinematics (shoulder fixed on the body, elbow in the plane of a downward-outward pole).
/// Every position is in `world` [m]; time in [s].
#pragma once

#include "rossini_sim/human_script.h"

#include <rossini_core/description.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rossini_sim {

/// Plays a script. Segments run in order; after the last one the human stays where it is.
class HumanSimulator {
 public:
  /// Returns the position of a robot link frame in `world`, or nullopt when it is not known (yet).
  using LinkLookup = std::function<std::optional<rossini_core::Vec3>(const std::string& link)>;

  static constexpr double kTurnRate = kDefaultTurnRate;  ///< [rad/s] heading change while walking / facing
  static constexpr double kFreeWristSpeed = 1.0;         ///< [m/s] wrist speed toward the hanging pose
  static constexpr double kWorkHeight = 1.0;        ///< [m] height of the work point of work_at (clamped into the area)
  static constexpr double kWorkHalfSpacing = 0.12;  ///< [m] lateral offset of each wrist from the work point
  static constexpr double kTouchStandOff = 0.45;
  static constexpr double kMinWorkTime = 1.0;  ///< [s] shortest task motion when its end_time comes early    ///< [m]
                                               ///< horizontal distance from which touch reaches the link

  /// `script` is played as given (call HumanScript::varied() first for the seeded variation); `areas`
  /// holds the boxes of the area ids that work_at uses.
  HumanSimulator(rossini_core::HumanModel model, HumanScript script, std::map<std::string, rossini_core::Aabb> areas);

  /// Replaces the rest of the script by `segments` (played from the current pose; indices renumbered).
  /// Throws std::invalid_argument for a work_at area that is unknown.
  void replaceSegments(std::vector<HumanSegment> segments);

  /// Advances by dt [s] > 0. approach and touch wait (standing) while `links` cannot resolve their link.
  void step(double dt, const LinkLookup& links);

  double time() const { return time_; }  ///< [s] since the start of the script
  bool finished() const { return segment_ >= script_.segments.size(); }
  const HumanScript& script() const { return script_; }  ///< the script being played (after any replacement)
  std::size_t segmentIndex() const { return segment_; }  ///< current segment (== size when finished)
  /// Time [s] at which each finished segment ended, in script order.
  const std::vector<double>& segmentEndTimes() const { return end_times_; }
  const rossini_core::Vec3& position() const { return position_; }  ///< [m] floor point under the pelvis
  double yaw() const { return yaw_; }                               ///< [rad]
  /// Joint positions [m] in `world`, in the order of HumanModel::joints.
  std::vector<rossini_core::Vec3> jointPositions() const;
  /// Capsules of the skeleton in `world`, in the order of HumanModel::capsules.
  std::vector<rossini_core::Capsule> capsules() const;
  const rossini_core::HumanModel& model() const { return model_; }
  /// Ground truth of the current work_at's task motion: TaskMotion::pathProgress in [0, 1]; nullopt when the
  /// human is not playing a task motion.
  std::optional<double> taskProgress() const;

 private:
  struct Arm {
    std::size_t shoulder, elbow, wrist, hand;                         ///< joint indices
    double upper_length = 0.0, fore_length = 0.0, hand_length = 0.0;  ///< [m]
    double side = 1.0;                                                ///< +1 left (+y), -1 right
    rossini_core::Vec3 wrist_local;                                   ///< [m] current wrist in the body frame
  };

  Eigen::Isometry3d bodyPose() const;
  /// Moves the body toward a floor point at `speed`; returns true once it is there.
  bool walkToward(const rossini_core::Vec3& goal, double speed, double stop_distance, double dt,
                  double turn_rate = kTurnRate);
  void turnToward(const rossini_core::Vec3& point, double dt, double turn_rate = kTurnRate);
  /// Moves a wrist toward a target in `world` (clamped into reach) at `speed`; true once there.
  bool moveWrist(Arm& arm, const rossini_core::Vec3& target_world, double speed, double dt);
  /// Moves a wrist toward its hanging pose.
  void relaxWrist(Arm& arm, double dt);
  rossini_core::Vec3 clampToReach(const Arm& arm, const rossini_core::Vec3& wrist_local) const;
  void finishSegment();

  rossini_core::HumanModel model_;
  HumanScript script_;
  std::map<std::string, rossini_core::Aabb> areas_;
  std::vector<rossini_core::Vec3> neutral_;  ///< neutral joint positions, body frame
  std::array<Arm, 2> arms_;                  ///< 0 = left, 1 = right
  rossini_core::Vec3 position_;
  double yaw_ = 0.0;
  double time_ = 0.0;
  std::size_t segment_ = 0;
  double segment_time_ = 0.0;              ///< [s] since the current segment (or its timed phase) began
  int phase_ = 0;                          ///< sub-phase of hinder / touch
  std::optional<TaskMotion> task_motion_;  ///< of the current work_at with a task (made when it starts)
  double work_time_ = 0.0;                 ///< [s] over which task_motion_ is played
  double task_wrist_speed_ = 0.0;          ///< [m/s] wrist speed limit that lets the wrists follow it
  std::vector<double> end_times_;
};

}  // namespace rossini_sim
