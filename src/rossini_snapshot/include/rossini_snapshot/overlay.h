/// @file overlay.h
/// The text overlay of a snapshot: sim time, active tasks, trajectory scaling alpha and RS4 d_min.
/// The state is filled from ROS messages by the renderer; formatting and drawing are ROS-free.
#pragma once

#include <QImage>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace rossini_snapshot {

/// What the overlay shows. Unset optionals are shown as "n/a" (no message received yet).
/// The CBF-QP controller's state (rossini_msgs/CbfState, topics::kCbfState) for a mobile manipulator's snapshots.
struct CbfOverlay {
  bool enabled = false;
  std::string mode;           ///< the CbfMode's name
  double radius = 0.0;        ///< [m] R(t)
  double distance = 0.0;      ///< [m] |x_ee - centre| (NaN: unknown)
  double min_safety_h = 0.0;  ///< [m] (+inf: no operator)
};

struct OverlayState {
  double sim_time = 0.0;                  ///< [s] ros::Time::now() at render time (sim time under use_sim_time)
  std::optional<std::string> human_task;  ///< task the human should do now ("" = none), from topics::kHumanTask
  std::set<std::string> robot_tasks;      ///< robot tasks STARTED and not yet ended, from topics::kTaskEvents
  std::optional<double> alpha;            ///< [-] scaling factor, from topics::kScalingState
  std::optional<double> d_min;            ///< [m] RS4 minimum separation, from topics::kSeparation (+inf = no human)
  bool separation_valid = true;           ///< false when the last Separation was flagged invalid
  bool stop = false;                      ///< the last Separation requested a stop
  std::optional<CbfOverlay> cbf;          ///< from topics::kCbfState; with it and no task, alpha or d_min, the
                                          ///< overlay shows the controller instead of those three lines
};

/// The overlay's text lines, top to bottom, e.g. "t = 12.300 s", "tasks: human 3 | robot 5, 7",
/// "alpha = 0.42", "d_min = 0.815 m"; with a CBF controller's state "CBF-QP on | mode pick",
/// "R = 0.15 m | |x_ee - centre| = 0.081 m", "min h_s = 0.213 m".
std::vector<std::string> overlayLines(const OverlayState& state);

/// Draws `lines` in the top-left corner of `image` on a translucent dark box (white monospace text,
/// height scaled with the image height so that small snapshots stay legible).
void drawOverlay(QImage& image, const std::vector<std::string>& lines);

}  // namespace rossini_snapshot
