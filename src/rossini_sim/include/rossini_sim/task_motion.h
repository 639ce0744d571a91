/// @file task_motion.h
/// The wrist motion of one human task (ROS-free): a non-periodic path of both wrists, its own for each task id,
/// played once over the time the operator works at the task. Perception's OE-DTW monitor (thesis §2.7) estimates
/// the task's progress from these wrists; its references are the nominal motions (no variation, t_H long).
/// Offsets are in the human's body frame (x = facing, y = left, z = up) [m], relative to the work point.
#pragma once

#include <rossini_core/geometry.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rossini_sim {

/// One execution's deviation from the nominal motion: the speed along the path varies from stroke to stroke,
/// the operator stops a few times, and the strokes are larger or smaller. Drawn from `seed`, reproducibly.
struct TaskMotionVariation {
  double speed = 0.0;         ///< [-] in [0, 1): each stroke takes 1 + speed * U(-1, 1) of its nominal share
  double amplitude = 0.0;     ///< [-] in [0, 1): the whole path is scaled by 1 + amplitude * U(-1, 1)
  int pauses = 0;             ///< at most this many stops (0..pauses, uniformly), each at a random keyframe
  double pause_share = 0.08;  ///< [-] each stop lasts this share of the work time
  std::uint32_t seed = 0;
};

/// A task's wrist path: kKeyframes keyframes of both wrists, drawn from a hash of the task id (so the same task
/// has the same path in every run and in the reference), joined by minimum-jerk strokes; the first and the last
/// keyframe are the neutral work pose (both offsets zero).
class TaskMotion {
 public:
  static constexpr int kKeyframes = 8;

  /// `amplitude` [m] >= 0 bounds every keyframe offset: forward (into the area, away from the operator)
  /// 0.2..1 x amplitude, lateral and vertical +-amplitude / 2 (sideways the wrists stay within the old
  /// work_at band, +-0.12 m +-0.05 m, so that an operator at one lab area keeps clear of the robot at the next). Throws
  /// std::invalid_argument for a variation outside its range.
  TaskMotion(const std::string& task, double amplitude, const TaskMotionVariation& variation = {});

  /// Left and right wrist offsets at work phase s = (time since the work started) / (work duration), clamped
  /// to [0, 1].
  std::pair<rossini_core::Vec3, rossini_core::Vec3> offsets(double s) const;
  /// The nominal path's progress at work phase s: which share of the strokes is behind the wrists, in [0, 1]
  /// (the simulator's ground truth of %_compl: pauses and the speed variation make it differ from s).
  double pathProgress(double s) const;
  /// Largest wrist speed [m/s] over the motion when it is played in `duration` [s].
  double peakSpeed(double duration) const;

 private:
  /// Keyframe position (fractional index in [0, kKeyframes - 1]) at work phase s.
  double keyframeAt(double s) const;

  std::vector<std::pair<rossini_core::Vec3, rossini_core::Vec3>> keyframes_;
  /// Piecewise-linear time warp: at work phase phases_[k] the path is at keyframe position positions_[k].
  std::vector<double> phases_, positions_;
};

}  // namespace rossini_sim
