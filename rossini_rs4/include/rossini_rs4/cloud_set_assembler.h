/// @file cloud_set_assembler.h
/// Which clouds RS4 fuses into one frame (no roscpp). Cameras run free, each at its own phase, so "the latest cloud
/// of every camera once each has delivered a new one" depends on the order in which the clouds happened to arrive:
/// with two 24 Hz cameras 19 ms apart, one run fuses each cloud with the other camera's cloud 19 ms later and
/// another (a replay of the same clouds) with the one 23 ms earlier, and d_min differs by what the operator moved in
/// between. CloudSetAssembler decides by stamps only: every cloud of the anchor camera (the one with the longest
/// period, the first listed of equals) opens a frame, and every other camera contributes its cloud nearest the
/// anchor's stamp, so the same clouds give the same frames whatever the delivery order.
#pragma once

#include "rossini_rs4/separation_monitor.h"

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

namespace rossini_rs4 {

class CloudSetAssembler {
 public:
  /// @param periods [s] each camera's frame period (the cell's 1 / rate), in the order of the cameras; all finite
  ///        and > 0, at least one (throws std::invalid_argument naming the camera index).
  explicit CloudSetAssembler(std::vector<double> periods);

  /// Takes camera `camera`'s cloud (stamp [s]). Returns a frame, one cloud per camera in camera order, when this
  /// cloud completes an open frame of the anchor; otherwise nothing. Another camera c completes it with its cloud
  /// nearest the anchor's stamp t0: its last cloud at or before t0 if that is at most periods[c] / 2 before t0 (no
  /// later cloud of c can be nearer), or else the nearer of that one and its first cloud after t0, once that has
  /// come. No cloud goes into two frames: an anchor whose nearest cloud of some camera is in the last frame already
  /// has no frame. The last kHeld anchor clouds stay open, so a camera whose clouds arrive up to about kHeld periods
  /// after the anchor's still completes every frame; the newest frame that can be completed is returned and the
  /// older open ones are closed (counted by superseded(): a camera was silent). A cloud older than one already held
  /// of its camera (a restarted clock) clears what was held first.
  std::optional<std::vector<CameraCloud>> add(std::size_t camera, CameraCloud cloud);

  /// Drops the clouds held of `camera` (its last cloud was rejected: the frame waits for its next good one).
  void forget(std::size_t camera);

  /// Drops everything held.
  void clear();

  std::size_t anchor() const { return anchor_; }
  /// Open frames closed without a frame because a newer one was completed first (since construction).
  std::size_t superseded() const { return superseded_; }

 private:
  enum class Pick { Complete, Waiting, Reused };
  /// The cloud of every camera for the frame of `anchor` (in `picked`, by camera), or why there is none yet.
  Pick pick(const CameraCloud& anchor, std::vector<const CameraCloud*>& picked) const;
  std::optional<std::vector<CameraCloud>> complete();

  /// Clouds held per camera, oldest first: the anchor's open frames, and of the others the nearest cloud after and
  /// the last one before each. Four 24 Hz periods (167 ms) outlast RS4's default max_cloud_age (125 ms).
  static constexpr std::size_t kHeld = 4;

  std::vector<double> periods_;
  std::size_t anchor_ = 0;
  std::vector<std::deque<CameraCloud>> held_;
  std::vector<double> last_used_;  ///< [s] stamp of each camera's cloud in the last frame; -inf: none yet
  std::size_t superseded_ = 0;
};

}  // namespace rossini_rs4
