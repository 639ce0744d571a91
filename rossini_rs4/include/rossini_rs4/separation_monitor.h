/// @file separation_monitor.h
/// RS4 core (thesis section 4.2.1), no roscpp: fuses N depth clouds (already in `world`) into a voxel map
/// of the monitored volume, labels the voxels (free / occupied background / occluded possibly human /
/// human / robot), and computes the human-robot separation d_min, the closest points, n_RH (eq. 4.1), the
/// human speed toward the robot and the ISO/TS 15066 speed limit (eq. 3.14, rossini_core::maxRobotSpeed).
///
/// Every update rebuilds the map from the latest cloud of each camera (no occupancy is carried over from
/// one update to the next), so a person who leaves is gone at the next frame of every camera; a cloud
/// older than MonitorParams::decay_time is not fused at all (its camera's view counts as unobserved).
/// Units [m], [s], [m/s]; every point and pose is in the cell's `world` frame.
#pragma once

#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_core/input_guards.h>
#include <rossini_core/ssm.h>

#include <octomap/OcTree.h>

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace rossini_rs4 {

using rossini_core::Vec3;

/// Voxel labels, as sent in the `label` field of topics::kLabelledVoxels.
enum class VoxelLabel : std::uint8_t {
  Free = 0,        ///< observed free, or occluded and explained by the background (never sent)
  Background = 1,  ///< occupied, part of the static background
  Occluded = 2,    ///< not observed by any camera, in the shadow of a human cluster: possibly human
  Human = 3,       ///< occupied, in a human cluster
  Robot = 4,       ///< inside a robot link capsule padded by MonitorParams::robot_padding
};

struct MonitorParams {
  double resolution = 0.05;         ///< [m] voxel edge
  rossini_core::Aabb bounds;        ///< [m] monitored volume in `world` (the cell's bounds)
  double max_range = 6.0;           ///< [m] a point farther than this from its sensor only clears space up to max_range
  double min_range = 0.05;          ///< [m] points closer than this to the sensor are ignored
  double decay_time = 0.5;          ///< [s] a cloud older than this (w.r.t. the update stamp) is not fused
  double robot_padding = 0.08;      ///< [m] added to every robot link capsule radius
  double cluster_tolerance = 0.09;  ///< [m] PCL Euclidean clustering distance between voxel centres
  int min_cluster_size = 15;        ///< [voxels] smaller occupied clusters are noise
  int background_frames = 10;       ///< updates of the empty cell learned as background (0: no background)
  int background_dilation = 2;      ///< [voxels] the learned background occupancy is dilated by this (sensor noise)
  double contact_distance = -1;     ///< [m] d_min <= this is contact; < 0: one voxel diagonal (sqrt(3) resolution)
  double speed_time_constant = 0.2;    ///< [s] first-order filter of the human speed toward the robot
  double reference_robot_speed = 1.0;  ///< [m/s] delta_s = min(1, v_max / reference_robot_speed)
  bool octree_free_space = false;      ///< also store the observed free voxels in the OcTree (slower)
  /// A camera whose cloud arrives this many times in a row with a new stamp and bit-identical points is frozen
  /// (a hung driver re-stamping its last frame): it is not fused, so RS4 is invalid and stops, until a cloud
  /// differs again. A real depth sensor never repeats a frame exactly (depth noise); a noise-free simulation of a
  /// static scene does, so tests that render one set 0 (off). Clouds with no finite point are not checked.
  int frozen_frames = 3;
  rossini_core::SsmParameters ssm = rossini_core::ssmPreset("table4_3");
  /// The cell's static geometry (`world`): its voxels (dilated with the rest) are background whatever the
  /// cameras saw while the background was learned. The robot stands in the cell while it learns, and a surface it
  /// hides from every camera then (the Whirlpool machine's side, with the arm at home) was otherwise taken for a
  /// human as soon as the arm moved away.
  std::vector<rossini_core::GeometrySpec> static_geometry;

  /// Throws std::invalid_argument naming the offending field.
  void validate() const;
};

/// One camera's cloud, already transformed to `world`.
struct CameraCloud {
  std::string camera;                   ///< camera name (for messages)
  Vec3 origin = Vec3::Zero();           ///< [m] sensor origin in `world`
  double stamp = 0.0;                   ///< [s] acquisition time
  std::vector<Eigen::Vector3f> points;  ///< [m] in `world`; NaN/Inf points are ignored
};

/// One robot link's closest human voxel (mirrors rossini_msgs/LinkSeparation; the link is the index of its capsule).
struct LinkClearance {
  double distance = 0.0;  ///< [m] human voxel centre to the padded capsule's surface; +inf when there is no human voxel
  Vec3 robot_point = Vec3::Zero();  ///< [m] closest point of the padded capsule's surface
  Vec3 human_point = Vec3::Zero();  ///< [m] the human voxel's centre
  Vec3 direction = Vec3::Zero();    ///< unit, robot -> human; zero when undefined
};

/// The result of one update (mirrors rossini_msgs/Separation).
struct SeparationResult {
  bool valid = false;
  bool stop = true;
  std::string reason;
  double stamp = 0.0;         ///< [s] newest fused cloud
  double min_distance = 0.0;  ///< [m] +inf when there is no human voxel
  Vec3 closest_human = Vec3::Zero();
  Vec3 closest_robot = Vec3::Zero();
  Vec3 direction = Vec3::Zero();     ///< n_RH (eq. 4.1), zero when undefined
  double human_speed = 0.0;          ///< [m/s] filtered, >= 0
  double max_robot_speed = 0.0;      ///< [m/s] eq. 3.14
  double delta_s = 0.0;              ///< [-] in [0, 1]
  std::vector<LinkClearance> links;  ///< one per robot capsule given to update(), in that order
  bool contact = false;
  std::uint32_t occupied_voxels = 0, occluded_voxels = 0, human_voxels = 0, robot_voxels = 0;
  std::uint32_t background_voxels = 0, human_clusters = 0;
  bool background_ready = false;
};

/// A learned background, to be taken over by a monitor of the same grid (a restarted RS4 must not learn the
/// cell it sees then, with the operator in it, as its background).
struct BackgroundSnapshot {
  Eigen::Vector3i grid = Eigen::Vector3i::Zero();  ///< voxels along x, y, z
  double resolution = 0.0;                         ///< [m]
  Vec3 origin = Vec3::Zero();                      ///< [m] corner of voxel (0, 0, 0) in `world`
  int frames = 0;                                  ///< learning frames it holds (complete at background_frames)
  std::vector<std::uint8_t> voxels;                ///< per voxel: bit 0 occupied, bit 1 occluded in every frame
};

/// Writes `snapshot` to `path` with `tag` (e.g. the launch's run_id) atomically (a temporary file, then rename),
/// creating its directory.
/// Throws std::runtime_error naming the file when it cannot.
void writeBackgroundFile(const std::string& path, const BackgroundSnapshot& snapshot, const std::string& tag);
/// Reads a file of writeBackgroundFile; nullopt when it does not exist. Throws std::runtime_error naming the file
/// and what is wrong (not such a file, truncated, sizes that do not agree).
std::optional<std::pair<std::string, BackgroundSnapshot>> readBackgroundFile(const std::string& path);

/// A labelled voxel centre.
struct LabelledVoxel {
  Eigen::Vector3f centre;
  VoxelLabel label;
};

/// The bytes of OcTree::writeBinaryData for `tree`: octomap_msgs/Octomap's `data` of a binary map (what
/// octomap_msgs::binaryMapToMsg fills; `id` is tree.getTreeType(), `resolution` tree.getResolution()).
std::vector<std::int8_t> binaryMapData(const octomap::OcTree& tree);

class SeparationMonitor {
 public:
  explicit SeparationMonitor(const MonitorParams& params);
  ~SeparationMonitor();
  SeparationMonitor(const SeparationMonitor&) = delete;
  SeparationMonitor& operator=(const SeparationMonitor&) = delete;

  /// Fuses the clouds and computes the separation from `robot` (link capsules in `world`, unpadded) at
  /// time `stamp` [s]. Clouds older than decay_time are skipped (reported in reason, valid = false).
  /// While the background is being learned the result is valid = false, stop = true.
  /// `swept`: further robot capsules (`world`, unpadded), the links where they were while the clouds were taken
  /// (a moving robot is rendered where it was at each cloud's stamp, not where the latest joint state puts it):
  /// their voxels are robot voxels too, so that a fast arm's own points do not become a "human" touching it. The
  /// per-link clearances stay those of `robot`.
  const SeparationResult& update(const std::vector<CameraCloud>& clouds,
                                 const std::vector<rossini_core::Capsule>& robot, double stamp,
                                 const std::vector<rossini_core::Capsule>& swept = {});

  /// Uses `frames` of the given (empty-cell) clouds as the background immediately.
  void learnBackground(const std::vector<CameraCloud>& clouds, const std::vector<rossini_core::Capsule>& robot);
  bool backgroundReady() const { return background_count_ >= params_.background_frames; }
  /// Forgets the background (it is learned again from the next background_frames updates).
  void resetBackground();
  /// Forgets the learned background of the voxels whose centres lie in the axis-aligned box [min, max] (`world`,
  /// [m]; octomap_server's clear_bbx): an object that stood there while the background was learned and has since been
  /// taken away. What is seen there again is no longer explained by the background, so it counts as human: the
  /// conservative direction. The cell's static geometry and its dilation stay background (what a learning of the
  /// empty box would give). Returns the voxels whose background changed.
  /// Throws std::invalid_argument for a non-finite corner or min > max on an axis, std::logic_error while the
  /// background is still being learned (the next learning frames would fill the box again).
  std::size_t clearBackground(const Vec3& min, const Vec3& max);
  /// The background learned so far.
  BackgroundSnapshot background() const;
  /// Takes over a background learned before. Throws std::invalid_argument naming the mismatch when it belongs to
  /// another grid (size, resolution, origin) or has a wrong number of voxels; the monitor is unchanged then.
  void restoreBackground(const BackgroundSnapshot& snapshot);

  const SeparationResult& result() const { return result_; }
  /// Voxels of the last update with a label other than Free.
  std::vector<LabelledVoxel> labelledVoxels() const;
  /// Centres of the voxels treated as human (Human + Occluded).
  std::vector<Eigen::Vector3f> humanVoxels() const;
  /// The OcTree of the last update (occupied voxels; free ones too with octree_free_space), built on the first
  /// call after an update (the separation itself is computed on the dense grid). Not thread-safe.
  const octomap::OcTree& octree() const;
  /// Bytes held by the OcTree (as last built) plus the monitor's dense label grids.
  std::size_t memoryUsage() const;
  const MonitorParams& params() const { return params_; }
  /// Number of voxels of the monitored grid along x, y, z.
  Eigen::Vector3i gridSize() const { return {nx_, ny_, nz_}; }

 private:
  struct Impl;
  void fuse(const std::vector<const CameraCloud*>& clouds);
  /// Labels the voxels within robot_padding of the capsules robot (and of swept) as robot.
  void markRobot(const std::vector<rossini_core::Capsule>& robot, const std::vector<rossini_core::Capsule>& swept = {});
  void accumulateBackground();
  // The steps of update(), in order; each fills its part of the result.
  std::vector<const CameraCloud*> freshClouds(const std::vector<CameraCloud>& clouds, double stamp,
                                              SeparationResult* res, std::ostringstream& reason);
  /// Tracks each camera's repeated clouds (MonitorParams::frozen_frames); true while the camera is frozen.
  bool frozen(const CameraCloud& cloud, std::ostringstream& reason);
  void labelVoxels(SeparationResult* res);
  void clusterHumans(SeparationResult* res);
  void addShadowedVoxels(SeparationResult* res);
  bool isRobotSurface(int x, int y, int z) const;
  void closestPoints(SeparationResult* res) const;
  void linkClearances(const std::vector<rossini_core::Capsule>& robot, SeparationResult* res) const;
  void estimateHumanSpeed(SeparationResult* res);
  void limitSpeed(SeparationResult* res);
  void decide(SeparationResult* res, bool all_fused, bool learning, std::ostringstream& reason) const;
  std::size_t index(int x, int y, int z) const { return (static_cast<std::size_t>(z) * ny_ + y) * nx_ + x; }
  Eigen::Vector3f centre(std::size_t idx) const;

  MonitorParams params_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  Vec3 origin_;  ///< [m] corner of voxel (0, 0, 0), a multiple of the resolution (aligned with the OcTree)
  std::vector<std::uint8_t> flags_;       ///< per voxel, this update
  std::vector<std::uint8_t> label_;       ///< VoxelLabel per voxel, this update
  std::vector<std::uint8_t> background_;  ///< bit 0 occupied, bit 1 occluded in every learning frame
  std::vector<std::uint8_t> static_;      ///< 1: in MonitorParams::static_geometry (grown), always background
  std::vector<std::uint32_t> ray_mark_;   ///< dedup of the discretized rays
  std::uint32_t ray_epoch_ = 0;
  int background_count_ = 0;
  std::unique_ptr<octomap::OcTree> tree_;  ///< built by octree() on request
  mutable bool tree_stale_ = false;
  std::unique_ptr<Impl> impl_;
  SeparationResult result_;
  // human speed filter
  bool have_previous_ = false;
  Vec3 previous_centroid_ = Vec3::Zero();
  double previous_stamp_ = 0.0;
  double filtered_speed_ = 0.0;
  bool contact_latched_ = false;
  std::map<std::string, rossini_core::FrozenInputDetector> history_;  ///< by camera name (frozen_frames)
};

}  // namespace rossini_rs4
