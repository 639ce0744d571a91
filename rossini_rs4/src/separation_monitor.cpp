// RS4 core: the only translation unit of the package that includes PCL (it compiles slowly).
#include "rossini_rs4/separation_monitor.h"

#include <rossini_core/atomic_file.h>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rossini_rs4 {

namespace {

constexpr std::uint8_t kFree = 1;      // a ray of some camera crossed the voxel
constexpr std::uint8_t kOccupied = 2;  // a point of some camera ended in it
constexpr std::uint8_t kRobot = 4;     // inside a padded robot capsule
constexpr std::uint8_t kShadow = 8;    // unobserved, behind a human cluster voxel for some camera
constexpr std::uint8_t kBgOccupied = 1;
constexpr std::uint8_t kBgOccluded = 2;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("MonitorParams: " + what);
}

std::string vecString(const Vec3& v) {
  std::ostringstream o;
  o << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return o.str();
}

}  // namespace

void MonitorParams::validate() const {
  require(std::isfinite(resolution) && resolution > 0.0, "resolution must be > 0");
  for (int i = 0; i < 3; ++i)
    require(std::isfinite(bounds.min[i]) && std::isfinite(bounds.max[i]) && bounds.max[i] > bounds.min[i],
            "bounds must be finite with max > min");
  const Vec3 extent = bounds.max - bounds.min;
  require(extent.x() * extent.y() * extent.z() / std::pow(resolution, 3) < 5e7,
          "bounds / resolution give more than 5e7 voxels");
  require(max_range > min_range && min_range >= 0.0, "max_range must be > min_range >= 0");
  require(decay_time > 0.0, "decay_time must be > 0");
  require(robot_padding >= 0.0, "robot_padding must be >= 0");
  require(cluster_tolerance > 0.0, "cluster_tolerance must be > 0");
  require(min_cluster_size >= 1, "min_cluster_size must be >= 1");
  require(background_frames >= 0, "background_frames must be >= 0");
  require(background_dilation >= 0, "background_dilation must be >= 0");
  require(speed_time_constant >= 0.0, "speed_time_constant must be >= 0");
  require(reference_robot_speed > 0.0, "reference_robot_speed must be > 0");
  require(frozen_frames == 0 || frozen_frames >= 2, "frozen_frames must be 0 (off) or >= 2");
  ssm.validate();
}

struct SeparationMonitor::Impl {
  std::vector<std::vector<std::uint32_t>> endpoints;  // per fused camera: unique occupied end voxels
  std::vector<Vec3> origins;                          // per fused camera, grid coordinates
  std::vector<std::uint32_t> candidates;              // occupied voxels neither robot nor background
  std::vector<std::uint32_t> human;                   // Human + Occluded voxels
  std::vector<std::uint32_t> human_occupied;          // Human voxels only
  Eigen::Vector3i robot_lo, robot_hi;                 // voxel bounding box of the robot capsules
};

SeparationMonitor::SeparationMonitor(const MonitorParams& params) : params_(params), impl_(std::make_unique<Impl>()) {
  params_.validate();
  if (params_.contact_distance < 0.0) params_.contact_distance = std::sqrt(3.0) * params_.resolution * 1.001;
  const double r = params_.resolution;
  origin_ = (params_.bounds.min / r).array().floor().matrix() * r;
  const Vec3 n = ((params_.bounds.max - origin_) / r).array().ceil();
  nx_ = std::max(1, static_cast<int>(n.x()));
  ny_ = std::max(1, static_cast<int>(n.y()));
  nz_ = std::max(1, static_cast<int>(n.z()));
  const std::size_t total = static_cast<std::size_t>(nx_) * ny_ * nz_;
  flags_.assign(total, 0);
  label_.assign(total, 0);
  background_.assign(total, 0);
  ray_mark_.assign(2 * total, 0);
  static_.assign(total, 0);
  const double grow = 0.0;  // the learned background, static voxels included, is dilated (accumulateBackground)
  for (const auto& g : params_.static_geometry) {
    const Eigen::Isometry3d pose = g.pose.isometry();
    const Eigen::Isometry3d inverse = pose.inverse();
    const bool box = g.type == rossini_core::GeometrySpec::Type::Box;
    const Vec3 half = box ? Vec3(0.5 * g.size) : Vec3(g.radius, g.radius, 0.5 * g.length);
    // the voxels of the grown shape's bounding box in `world`
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1 ? 1 : -1) * (half.x() + grow), (k & 2 ? 1 : -1) * (half.y() + grow),
                        (k & 4 ? 1 : -1) * (half.z() + grow));
      lo = lo.cwiseMin(pose * corner);
      hi = hi.cwiseMax(pose * corner);
    }
    const Eigen::Vector3i l = ((lo - origin_) / r).array().floor().cast<int>().max(0);
    const Eigen::Vector3i h =
        ((hi - origin_) / r).array().floor().cast<int>().min(Eigen::Array3i(nx_ - 1, ny_ - 1, nz_ - 1));
    for (int z = l.z(); z <= h.z(); ++z)
      for (int y = l.y(); y <= h.y(); ++y)
        for (int x = l.x(); x <= h.x(); ++x) {
          const Vec3 c = inverse * (origin_ + (Vec3(x, y, z) + Vec3::Constant(0.5)) * r);
          const bool inside = box ? ((c.cwiseAbs() - half).array() <= grow).all()
                                  : c.head<2>().norm() <= half.x() + grow && std::abs(c.z()) <= half.z() + grow;
          if (inside) static_[index(x, y, z)] = 1;
        }
  }
  tree_ = std::make_unique<octomap::OcTree>(r);
  result_.reason = "no update yet";
}

SeparationMonitor::~SeparationMonitor() = default;

Eigen::Vector3f SeparationMonitor::centre(std::size_t idx) const {
  const int x = static_cast<int>(idx % nx_);
  const int y = static_cast<int>((idx / nx_) % ny_);
  const int z = static_cast<int>(idx / (static_cast<std::size_t>(nx_) * ny_));
  return (origin_ + (Vec3(x, y, z) + Vec3::Constant(0.5)) * params_.resolution).cast<float>();
}

namespace {

/// Liang-Barsky clip of the segment a->b (grid coordinates) to [0, n) (slightly inside). False if it misses.
bool clipToGrid(Vec3& a, Vec3& b, const Vec3& n) {
  double t0 = 0.0, t1 = 1.0;
  const Vec3 d = b - a;
  constexpr double eps = 1e-6;
  for (int i = 0; i < 3; ++i) {
    const double lo = eps, hi = n[i] - eps;
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] < lo || a[i] > hi) return false;
      continue;
    }
    double ta = (lo - a[i]) / d[i], tb = (hi - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  const Vec3 a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

/// Amanatides-Woo traversal of the voxels from a to b (grid coordinates, a inside the grid), calling
/// visit(linear index) for each voxel up to b's; visit returns false to stop. The linear index is
/// (z ny + y) nx + x.
template <typename Visit>
void traverse(const Vec3& a, const Vec3& b, const Eigen::Vector3i& n, Visit&& visit) {
  int v[3], target[3], step[3];
  long stride[3] = {1, n[0], static_cast<long>(n[0]) * n[1]};
  double t_max[3], t_delta[3];
  const Vec3 d = b - a;
  long idx = 0;
  for (int i = 0; i < 3; ++i) {
    v[i] = std::clamp(static_cast<int>(std::floor(a[i])), 0, n[i] - 1);
    target[i] = std::clamp(static_cast<int>(std::floor(b[i])), 0, n[i] - 1);
    idx += v[i] * stride[i];
    if (d[i] > 0) {
      step[i] = 1;
      t_delta[i] = 1.0 / d[i];
      t_max[i] = (v[i] + 1 - a[i]) / d[i];
    } else if (d[i] < 0) {
      step[i] = -1;
      t_delta[i] = -1.0 / d[i];
      t_max[i] = (v[i] - a[i]) / d[i];
    } else {
      step[i] = 0;
      t_delta[i] = std::numeric_limits<double>::infinity();
      t_max[i] = std::numeric_limits<double>::infinity();
    }
  }
  // Steps left along each axis until the target voxel (the walk never leaves the box [v, target]).
  int lx = std::abs(target[0] - v[0]), ly = std::abs(target[1] - v[1]), lz = std::abs(target[2] - v[2]);
  double mx = lx ? t_max[0] : std::numeric_limits<double>::infinity();
  double my = ly ? t_max[1] : std::numeric_limits<double>::infinity();
  double mz = lz ? t_max[2] : std::numeric_limits<double>::infinity();
  const long sx = step[0] * stride[0], sy = step[1] * stride[1], sz = step[2] * stride[2];
  const double dx = t_delta[0], dy = t_delta[1], dz = t_delta[2];
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (;;) {
    if (!visit(static_cast<std::size_t>(idx))) return;
    if (mx <= my && mx <= mz) {
      if (mx == kInf) return;  // no step left on any axis: the target voxel was visited
      idx += sx;
      mx = --lx ? mx + dx : kInf;
    } else if (my <= mz) {
      idx += sy;
      my = --ly ? my + dy : kInf;
    } else {
      idx += sz;
      mz = --lz ? mz + dz : kInf;
    }
  }
}

}  // namespace

void SeparationMonitor::fuse(const std::vector<const CameraCloud*>& clouds) {
  const double inv = 1.0 / params_.resolution;
  const Vec3 nd(nx_, ny_, nz_);
  const Eigen::Vector3i ni(nx_, ny_, nz_);
  const std::size_t total = flags_.size();
  impl_->endpoints.assign(clouds.size(), {});
  impl_->origins.clear();
  for (std::size_t c = 0; c < clouds.size(); ++c) {
    const CameraCloud& cloud = *clouds[c];
    ++ray_epoch_;
    if (ray_epoch_ == 0) {  // wrapped: reset the marks
      std::fill(ray_mark_.begin(), ray_mark_.end(), 0);
      ray_epoch_ = 1;
    }
    const Vec3 o = (cloud.origin - origin_) * inv;  // grid coordinates
    impl_->origins.push_back(o);
    auto& ends = impl_->endpoints[c];
    const double min_r2 = params_.min_range * params_.min_range;
    const double max_r = params_.max_range;
    for (const Eigen::Vector3f& pf : cloud.points) {
      if (!std::isfinite(pf.x()) || !std::isfinite(pf.y()) || !std::isfinite(pf.z())) continue;
      const Vec3 p = pf.cast<double>();
      Vec3 d = p - cloud.origin;
      const double r2 = d.squaredNorm();
      if (r2 < min_r2) continue;
      const double r = std::sqrt(r2);
      bool hit = r <= max_r;
      Vec3 end = hit ? p : Vec3(cloud.origin + d * (max_r / r));
      Vec3 a = o, b = (end - origin_) * inv;
      const bool end_inside = (b.array() >= 0.0).all() && (b.array() < nd.array()).all();
      if (!end_inside) {
        hit = false;
        if (!clipToGrid(a, b, nd)) continue;
      } else if (!((a.array() >= 0.0).all() && (a.array() < nd.array()).all())) {
        Vec3 bb = b;
        if (!clipToGrid(a, bb, nd)) continue;
      }
      const int ex = std::clamp(static_cast<int>(std::floor(b.x())), 0, nx_ - 1);
      const int ey = std::clamp(static_cast<int>(std::floor(b.y())), 0, ny_ - 1);
      const int ez = std::clamp(static_cast<int>(std::floor(b.z())), 0, nz_ - 1);
      const std::size_t end_idx = index(ex, ey, ez);
      // Discretized insertion: one ray per (camera, end voxel, hit or not), cast to the end voxel's centre.
      std::uint32_t& mark = ray_mark_[end_idx + (hit ? 0 : total)];
      if (mark == ray_epoch_) continue;
      mark = ray_epoch_;
      // Exact walk from the sensor to the end voxel's centre (discretized insertion: one ray per end voxel).
      const Vec3 target(ex + 0.5, ey + 0.5, ez + 0.5);
      std::uint8_t* flags = flags_.data();
      traverse(a, target, ni, [flags](std::size_t i) {
        flags[i] |= kFree;  // the end voxel of a hit is also marked occupied below, which wins
        return true;
      });
      if (hit) {
        flags_[end_idx] |= kOccupied;
        ends.push_back(static_cast<std::uint32_t>(end_idx));
      }
    }
  }
}

void SeparationMonitor::markRobot(const std::vector<rossini_core::Capsule>& robot,
                                  const std::vector<rossini_core::Capsule>& swept) {
  const double r = params_.resolution;
  impl_->robot_lo = Eigen::Vector3i(nx_, ny_, nz_);
  impl_->robot_hi = Eigen::Vector3i(-1, -1, -1);
  std::vector<rossini_core::Capsule> all(robot);
  all.insert(all.end(), swept.begin(), swept.end());
  for (const auto& cap : all) {
    const double radius = cap.radius + params_.robot_padding;
    const Vec3 lo = cap.a.cwiseMin(cap.b) - Vec3::Constant(radius);
    const Vec3 hi = cap.a.cwiseMax(cap.b) + Vec3::Constant(radius);
    const Eigen::Vector3i l = ((lo - origin_) / r).array().floor().cast<int>().max(0);
    Eigen::Vector3i h = ((hi - origin_) / r).array().floor().cast<int>();
    h = h.cwiseMin(Eigen::Vector3i(nx_ - 1, ny_ - 1, nz_ - 1));
    impl_->robot_lo = impl_->robot_lo.cwiseMin(l);
    impl_->robot_hi = impl_->robot_hi.cwiseMax(h);
    for (int z = l.z(); z <= h.z(); ++z)
      for (int y = l.y(); y <= h.y(); ++y)
        for (int x = l.x(); x <= h.x(); ++x) {
          const Vec3 c = origin_ + (Vec3(x, y, z) + Vec3::Constant(0.5)) * r;
          if (rossini_core::closestPointOnSegment(c, cap.a, cap.b).distance <= radius) flags_[index(x, y, z)] |= kRobot;
        }
  }
}

void SeparationMonitor::accumulateBackground() {
  const bool first = background_count_ == 0;
  for (std::size_t i = 0; i < flags_.size(); ++i) {
    const std::uint8_t f = flags_[i];
    const bool occupied = ((f & kOccupied) && !(f & kRobot)) || static_[i];
    const bool occluded = !(f & (kFree | kOccupied));
    std::uint8_t& b = background_[i];
    if (occupied) b |= kBgOccupied;
    if (first) {
      if (occluded) b |= kBgOccluded;
    } else if (!occluded) {
      b &= static_cast<std::uint8_t>(~kBgOccluded);
    }
  }
  ++background_count_;
  if (background_count_ == params_.background_frames && params_.background_dilation > 0) {
    const int k = params_.background_dilation;
    std::vector<std::uint8_t> src(background_);
    for (int z = 0; z < nz_; ++z)
      for (int y = 0; y < ny_; ++y)
        for (int x = 0; x < nx_; ++x) {
          if (!(src[index(x, y, z)] & kBgOccupied)) continue;
          for (int dz = std::max(0, z - k); dz <= std::min(nz_ - 1, z + k); ++dz)
            for (int dy = std::max(0, y - k); dy <= std::min(ny_ - 1, y + k); ++dy)
              for (int dx = std::max(0, x - k); dx <= std::min(nx_ - 1, x + k); ++dx)
                background_[index(dx, dy, dz)] |= kBgOccupied;
        }
  }
}

void SeparationMonitor::resetBackground() {
  std::fill(background_.begin(), background_.end(), 0);
  background_count_ = 0;
}

std::size_t SeparationMonitor::clearBackground(const Vec3& min, const Vec3& max) {
  if (!min.allFinite() || !max.allFinite())
    throw std::invalid_argument("clear_bbx: a corner is not finite (min " + vecString(min) + ", max " + vecString(max) +
                                ")");
  if ((min.array() > max.array()).any())
    throw std::invalid_argument("clear_bbx: min " + vecString(min) + " exceeds max " + vecString(max) + " on an axis");
  if (!backgroundReady())
    throw std::logic_error("clear_bbx: the background is still being learned (" + std::to_string(background_count_) +
                           " of " + std::to_string(params_.background_frames) + " frames)");
  const double r = params_.resolution;
  // Voxel i's centre is origin + (i + 0.5) r: the indices whose centres lie in [min, max].
  const Eigen::Vector3i lo = ((min - origin_) / r).array().ceil().matrix().cast<int>() - Eigen::Vector3i::Ones();
  const Eigen::Vector3i hi = ((max - origin_) / r).array().floor().matrix().cast<int>();
  // What a learning of the empty box would give there: the static geometry and its dilation (the static voxels
  // are grown by less than a voxel; the dilation covers the depth noise of its surface).
  const int k = params_.background_dilation;
  const auto near_static = [&](int x, int y, int z) {
    for (int dz = std::max(0, z - k); dz <= std::min(nz_ - 1, z + k); ++dz)
      for (int dy = std::max(0, y - k); dy <= std::min(ny_ - 1, y + k); ++dy)
        for (int dx = std::max(0, x - k); dx <= std::min(nx_ - 1, x + k); ++dx)
          if (static_[index(dx, dy, dz)]) return true;
    return false;
  };
  std::size_t cleared = 0;
  for (int z = std::max(0, lo.z()); z <= std::min(nz_ - 1, hi.z()); ++z)
    for (int y = std::max(0, lo.y()); y <= std::min(ny_ - 1, hi.y()); ++y)
      for (int x = std::max(0, lo.x()); x <= std::min(nx_ - 1, hi.x()); ++x) {
        const std::size_t i = index(x, y, z);
        const Eigen::Vector3d c = centre(i).cast<double>();
        if ((c.array() < min.array()).any() || (c.array() > max.array()).any() || !background_[i]) continue;
        const std::uint8_t kept = near_static(x, y, z) ? kBgOccupied : 0;
        if (background_[i] == kept) continue;
        background_[i] = kept;
        ++cleared;
      }
  return cleared;
}

BackgroundSnapshot SeparationMonitor::background() const {
  return {{nx_, ny_, nz_}, params_.resolution, origin_, background_count_, background_};
}

void SeparationMonitor::restoreBackground(const BackgroundSnapshot& snapshot) {
  std::ostringstream why;
  if (snapshot.grid != Eigen::Vector3i(nx_, ny_, nz_))
    why << "grid " << snapshot.grid.transpose() << " voxels, this monitor's is " << nx_ << " " << ny_ << " " << nz_;
  else if (std::abs(snapshot.resolution - params_.resolution) > 1e-9)
    why << "resolution " << snapshot.resolution << " m, this monitor's is " << params_.resolution << " m";
  else if ((snapshot.origin - origin_).norm() > 1e-6)
    why << "origin " << snapshot.origin.transpose() << " m, this monitor's is " << origin_.transpose() << " m";
  else if (snapshot.voxels.size() != background_.size())
    why << snapshot.voxels.size() << " voxels for a grid of " << background_.size();
  else if (snapshot.frames < 0)
    why << snapshot.frames << " learning frames";
  if (!why.str().empty()) throw std::invalid_argument("background of another monitor: " + why.str());
  background_ = snapshot.voxels;
  background_count_ = snapshot.frames;
}

namespace {
constexpr char kBackgroundMagic[8] = {'R', 'S', '4', 'B', 'G', '0', '0', '1'};
}  // namespace

void writeBackgroundFile(const std::string& path, const BackgroundSnapshot& snapshot, const std::string& tag) {
  std::string bytes;
  const auto put = [&](const void* data, std::size_t size) { bytes.append(static_cast<const char*>(data), size); };
  const std::uint64_t tag_size = tag.size(), voxels = snapshot.voxels.size();
  const std::int32_t grid[3] = {snapshot.grid.x(), snapshot.grid.y(), snapshot.grid.z()};
  const std::int32_t frames = snapshot.frames;
  put(kBackgroundMagic, sizeof kBackgroundMagic);
  put(&tag_size, sizeof tag_size);
  put(tag.data(), tag.size());
  put(grid, sizeof grid);
  put(&snapshot.resolution, sizeof snapshot.resolution);
  put(snapshot.origin.data(), 3 * sizeof(double));
  put(&frames, sizeof frames);
  put(&voxels, sizeof voxels);
  put(snapshot.voxels.data(), snapshot.voxels.size());
  rossini_core::writeFileAtomically(path, bytes);
}

std::optional<std::pair<std::string, BackgroundSnapshot>> readBackgroundFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const auto get = [&](void* data, std::size_t size, const char* what) {
    in.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
    if (!in) throw std::runtime_error(path + ": truncated (reading " + std::string(what) + ")");
  };
  char magic[sizeof kBackgroundMagic];
  get(magic, sizeof magic, "the header");
  if (!std::equal(magic, magic + sizeof magic, kBackgroundMagic))
    throw std::runtime_error(path + ": not an RS4 background file");
  std::uint64_t tag_size = 0, voxels = 0;
  get(&tag_size, sizeof tag_size, "the tag size");
  if (tag_size > 4096) throw std::runtime_error(path + ": a tag of " + std::to_string(tag_size) + " bytes");
  std::string tag(tag_size, '\0');
  get(tag.data(), tag_size, "the tag");
  BackgroundSnapshot s;
  std::int32_t grid[3] = {0, 0, 0};
  std::int32_t frames = 0;
  get(grid, sizeof grid, "the grid");
  get(&s.resolution, sizeof s.resolution, "the resolution");
  get(s.origin.data(), 3 * sizeof(double), "the origin");
  get(&frames, sizeof frames, "the frames");
  get(&voxels, sizeof voxels, "the voxel count");
  s.grid = {grid[0], grid[1], grid[2]};
  s.frames = frames;
  if (grid[0] <= 0 || grid[1] <= 0 || grid[2] <= 0 ||
      voxels != static_cast<std::uint64_t>(grid[0]) * static_cast<std::uint64_t>(grid[1]) *
                    static_cast<std::uint64_t>(grid[2]))
    throw std::runtime_error(path + ": " + std::to_string(voxels) + " voxels do not fill a grid of " +
                             std::to_string(grid[0]) + " x " + std::to_string(grid[1]) + " x " +
                             std::to_string(grid[2]));
  s.voxels.resize(voxels);
  get(s.voxels.data(), voxels, "the voxels");
  if (in.peek() != std::char_traits<char>::eof()) throw std::runtime_error(path + ": bytes after the voxels");
  return std::make_pair(tag, s);
}

void SeparationMonitor::learnBackground(const std::vector<CameraCloud>& clouds,
                                        const std::vector<rossini_core::Capsule>& robot) {
  std::vector<const CameraCloud*> use;
  for (const auto& c : clouds) use.push_back(&c);
  resetBackground();
  const int frames = std::max(1, params_.background_frames);
  params_.background_frames = frames;
  for (int f = 0; f < frames; ++f) {
    std::fill(flags_.begin(), flags_.end(), 0);
    fuse(use);
    markRobot(robot);
    accumulateBackground();
  }
}

namespace {
void append(std::ostringstream& reason, const std::string& what) { reason << (reason.tellp() > 0 ? "; " : "") << what; }
}  // namespace

bool SeparationMonitor::frozen(const CameraCloud& c, std::ostringstream& reason) {
  if (params_.frozen_frames == 0) return false;
  auto it = history_.find(c.camera);
  if (it == history_.end())
    it = history_.emplace(c.camera, rossini_core::FrozenInputDetector(params_.frozen_frames)).first;
  rossini_core::FrozenInputDetector& detector = it->second;
  const bool any_finite = std::any_of(c.points.begin(), c.points.end(), [](const auto& p) { return p.allFinite(); });
  // A cloud with no finite point tells nothing either way (fingerprint 0 restarts the count).
  const std::uint64_t f = any_finite ? rossini_core::FrozenInputDetector::fingerprint(
                                           c.points.data(), c.points.size() * sizeof(c.points[0]))
                                     : 0;
  if (!detector.observe(c.stamp, f)) return false;
  std::ostringstream why;
  why << "camera " << c.camera << ": frozen, " << detector.repeats()
      << " clouds in a row with new stamps and identical points (frozen_frames " << params_.frozen_frames
      << "), not fused";
  append(reason, why.str());
  return true;
}

std::vector<const CameraCloud*> SeparationMonitor::freshClouds(const std::vector<CameraCloud>& clouds, double stamp,
                                                               SeparationResult* res, std::ostringstream& reason) {
  std::vector<const CameraCloud*> use;
  double newest = -std::numeric_limits<double>::infinity();
  for (const auto& c : clouds) {
    if (stamp - c.stamp > params_.decay_time) {
      std::ostringstream why;
      why << "camera " << c.camera << ": cloud is " << (stamp - c.stamp) << " s old (decay_time " << params_.decay_time
          << " s), not fused";
      append(reason, why.str());
      continue;
    }
    if (frozen(c, reason)) continue;
    use.push_back(&c);
    newest = std::max(newest, c.stamp);
  }
  if (use.empty())
    append(reason, "no cloud to fuse");
  else
    res->stamp = newest;
  return use;
}

void SeparationMonitor::labelVoxels(SeparationResult* res) {
  auto& candidates = impl_->candidates;
  candidates.clear();
  for (std::size_t i = 0; i < flags_.size(); ++i) {
    const std::uint8_t f = flags_[i];
    const bool observed = f & (kFree | kOccupied);
    if (f & kRobot) {
      label_[i] = static_cast<std::uint8_t>(VoxelLabel::Robot);
      ++res->robot_voxels;
      if (f & kOccupied)
        ++res->occupied_voxels;
      else if (!observed)
        ++res->occluded_voxels;
      continue;
    }
    if (f & kOccupied) {
      ++res->occupied_voxels;
      if (background_[i] & kBgOccupied) {
        label_[i] = static_cast<std::uint8_t>(VoxelLabel::Background);
        ++res->background_voxels;
      } else {
        candidates.push_back(static_cast<std::uint32_t>(i));
      }
    } else if (!observed) {
      ++res->occluded_voxels;
    }
  }
}

void SeparationMonitor::clusterHumans(SeparationResult* res) {
  const auto& candidates = impl_->candidates;
  auto& human_occupied = impl_->human_occupied;
  human_occupied.clear();
  if (candidates.empty()) return;
  // PCL Euclidean clustering of the candidate voxel centres
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->points.reserve(candidates.size());
  for (std::uint32_t i : candidates) {
    const Eigen::Vector3f c = centre(i);
    cloud->points.emplace_back(c.x(), c.y(), c.z());
  }
  cloud->width = static_cast<std::uint32_t>(cloud->points.size());
  cloud->height = 1;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr kd(new pcl::search::KdTree<pcl::PointXYZ>);
  kd->setInputCloud(cloud);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(params_.cluster_tolerance);
  ec.setMinClusterSize(params_.min_cluster_size);
  ec.setMaxClusterSize(std::numeric_limits<int>::max());
  ec.setSearchMethod(kd);
  ec.setInputCloud(cloud);
  ec.extract(clusters);
  res->human_clusters = static_cast<std::uint32_t>(clusters.size());
  for (const auto& cl : clusters)
    for (int k : cl.indices) {
      const std::uint32_t i = candidates[static_cast<std::size_t>(k)];
      label_[i] = static_cast<std::uint8_t>(VoxelLabel::Human);
      human_occupied.push_back(i);
    }
}

void SeparationMonitor::addShadowedVoxels(SeparationResult* res) {
  // Occluded voxels in the shadow of a human voxel, not explained by the background: possibly human.
  auto& human = impl_->human;
  human.clear();
  if (!impl_->human_occupied.empty()) {
    const Vec3 nd(nx_, ny_, nz_);
    const Eigen::Vector3i ni(nx_, ny_, nz_);
    const double far = nd.norm() * 2.0;
    for (std::size_t c = 0; c < impl_->endpoints.size(); ++c) {
      const Vec3& o = impl_->origins[c];
      for (std::uint32_t e : impl_->endpoints[c]) {
        if (label_[e] != static_cast<std::uint8_t>(VoxelLabel::Human)) continue;
        const int x = static_cast<int>(e % nx_), y = static_cast<int>((e / nx_) % ny_),
                  z = static_cast<int>(e / (static_cast<std::size_t>(nx_) * ny_));
        const Vec3 a(x + 0.5, y + 0.5, z + 0.5);
        const Vec3 dir = (a - o).normalized();
        Vec3 aa = a, b = a + dir * far;
        if (!clipToGrid(aa, b, nd)) continue;
        traverse(aa, b, ni, [&](std::size_t i) {
          const std::uint8_t f = flags_[i];
          if (f & (kFree | kOccupied | kRobot | kShadow)) return true;
          if (background_[i] & kBgOccluded) return true;
          flags_[i] |= kShadow;
          label_[i] = static_cast<std::uint8_t>(VoxelLabel::Occluded);
          human.push_back(static_cast<std::uint32_t>(i));
          return true;
        });
      }
    }
  }
  human.insert(human.end(), impl_->human_occupied.begin(), impl_->human_occupied.end());
  res->human_voxels = static_cast<std::uint32_t>(human.size());
}

bool SeparationMonitor::isRobotSurface(int x, int y, int z) const {
  const std::size_t i = index(x, y, z);
  if (!(flags_[i] & kRobot)) return false;
  const std::size_t layer = static_cast<std::size_t>(nx_) * ny_;
  const bool inner = x > 0 && y > 0 && z > 0 && x < nx_ - 1 && y < ny_ - 1 && z < nz_ - 1 && (flags_[i - 1] & kRobot) &&
                     (flags_[i + 1] & kRobot) && (flags_[i - nx_] & kRobot) && (flags_[i + nx_] & kRobot) &&
                     (flags_[i - layer] & kRobot) && (flags_[i + layer] & kRobot);
  return !inner;
}

void SeparationMonitor::closestPoints(SeparationResult* res) const {
  // d_min between the human set and the robot voxels on the robot region's boundary
  res->min_distance = std::numeric_limits<double>::infinity();
  const auto& human = impl_->human;
  if (human.empty() || res->robot_voxels == 0) return;
  pcl::PointCloud<pcl::PointXYZ>::Ptr robot_cloud(new pcl::PointCloud<pcl::PointXYZ>);
  const Eigen::Vector3i& lo = impl_->robot_lo;
  const Eigen::Vector3i& hi = impl_->robot_hi;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        if (!isRobotSurface(x, y, z)) continue;
        const Eigen::Vector3f c = centre(index(x, y, z));
        robot_cloud->points.emplace_back(c.x(), c.y(), c.z());
      }
  robot_cloud->width = static_cast<std::uint32_t>(robot_cloud->points.size());
  robot_cloud->height = 1;
  pcl::KdTreeFLANN<pcl::PointXYZ> kd;
  kd.setInputCloud(robot_cloud);
  std::vector<int> k_idx(1);
  std::vector<float> k_d2(1);
  float best = std::numeric_limits<float>::infinity();
  for (std::uint32_t h : human) {
    const Eigen::Vector3f c = centre(h);
    if (kd.nearestKSearch(pcl::PointXYZ(c.x(), c.y(), c.z()), 1, k_idx, k_d2) < 1) continue;
    if (k_d2[0] < best) {
      best = k_d2[0];
      res->closest_human = c.cast<double>();
      const auto& rp = robot_cloud->points[static_cast<std::size_t>(k_idx[0])];
      res->closest_robot = Vec3(rp.x, rp.y, rp.z);
    }
  }
  if (std::isfinite(best)) {
    res->min_distance = std::sqrt(static_cast<double>(best));
    if (res->min_distance > 0.0) res->direction = (res->closest_human - res->closest_robot) / res->min_distance;
  }
}

void SeparationMonitor::linkClearances(const std::vector<rossini_core::Capsule>& robot, SeparationResult* res) const {
  // Per link, the closest human voxel to the padded capsule (the region markRobot labels robot): the rows of
  // (3.16) need each link's own distance and direction, not only the closest pair of the whole robot.
  res->links.assign(robot.size(), LinkClearance{});
  for (auto& l : res->links) l.distance = std::numeric_limits<double>::infinity();
  for (std::uint32_t h : impl_->human) {
    const Vec3 c = centre(h).cast<double>();
    for (std::size_t k = 0; k < robot.size(); ++k) {
      const auto axis = rossini_core::closestPointOnSegment(c, robot[k].a, robot[k].b);
      const double d = axis.distance - (robot[k].radius + params_.robot_padding);
      if (d >= res->links[k].distance) continue;
      LinkClearance& l = res->links[k];
      l.distance = d;
      l.human_point = c;
      l.direction = axis.distance > 1e-9 ? Vec3((c - axis.closest) / axis.distance) : Vec3::Zero();
      l.robot_point = axis.closest + l.direction * (robot[k].radius + params_.robot_padding);
    }
  }
}

void SeparationMonitor::estimateHumanSpeed(SeparationResult* res) {
  // The human voxels' centroid velocity along -n_RH, first-order filter.
  const auto& human_occupied = impl_->human_occupied;
  if (!human_occupied.empty() && std::isfinite(res->min_distance)) {
    Vec3 centroid = Vec3::Zero();
    for (std::uint32_t h : human_occupied) centroid += centre(h).cast<double>();
    centroid /= static_cast<double>(human_occupied.size());
    const double dt = res->stamp - previous_stamp_;
    if (have_previous_ && dt > 1e-6 && dt < 0.5) {
      const double v = std::max(0.0, -(centroid - previous_centroid_).dot(res->direction) / dt);
      const double alpha = params_.speed_time_constant > 0.0 ? dt / (params_.speed_time_constant + dt) : 1.0;
      filtered_speed_ += alpha * (v - filtered_speed_);
    }
    if (!have_previous_ || dt > 1e-6) {
      previous_centroid_ = centroid;
      previous_stamp_ = res->stamp;
    }
    have_previous_ = true;
  } else {
    have_previous_ = false;
    filtered_speed_ = 0.0;
  }
  res->human_speed = filtered_speed_;
}

void SeparationMonitor::limitSpeed(SeparationResult* res) {
  const double separation =
      std::isfinite(res->min_distance) ? res->min_distance : (params_.bounds.max - params_.bounds.min).norm();
  res->max_robot_speed = rossini_core::maxRobotSpeed(separation, res->human_speed, params_.ssm);
  if (std::isfinite(res->min_distance)) {
    const double release = params_.contact_distance + 0.5 * params_.resolution;
    contact_latched_ =
        res->min_distance <= params_.contact_distance || (contact_latched_ && res->min_distance <= release);
  } else {
    contact_latched_ = false;
  }
  res->contact = contact_latched_;
}

void SeparationMonitor::decide(SeparationResult* res, bool all_fused, bool learning, std::ostringstream& reason) const {
  res->background_ready = backgroundReady();
  if (learning) {
    std::ostringstream why;
    why << "learning the background of the empty cell (" << background_count_ << "/" << params_.background_frames
        << " frames)";
    append(reason, why.str());
  }
  if (!all_fused || learning) {
    res->valid = false;
    res->stop = true;
  } else {
    res->valid = true;
    res->stop = res->contact;
    if (res->contact) reason << "contact: d_min " << res->min_distance << " m <= " << params_.contact_distance << " m";
  }
  res->reason = reason.str();
  res->delta_s = res->stop ? 0.0 : std::clamp(res->max_robot_speed / params_.reference_robot_speed, 0.0, 1.0);
}

const SeparationResult& SeparationMonitor::update(const std::vector<CameraCloud>& clouds,
                                                  const std::vector<rossini_core::Capsule>& robot, double stamp,
                                                  const std::vector<rossini_core::Capsule>& swept) {
  SeparationResult res;
  res.stamp = stamp;
  std::ostringstream reason;
  const std::vector<const CameraCloud*> use = freshClouds(clouds, stamp, &res, reason);
  std::fill(flags_.begin(), flags_.end(), 0);
  std::fill(label_.begin(), label_.end(), 0);
  fuse(use);
  markRobot(robot, swept);
  const bool learning = !backgroundReady();
  if (learning && !use.empty() && use.size() == clouds.size()) accumulateBackground();
  labelVoxels(&res);
  clusterHumans(&res);
  addShadowedVoxels(&res);
  closestPoints(&res);
  linkClearances(robot, &res);
  estimateHumanSpeed(&res);
  limitSpeed(&res);
  tree_stale_ = true;
  decide(&res, !use.empty() && use.size() == clouds.size(), learning, reason);
  result_ = res;
  return result_;
}

std::vector<std::int8_t> binaryMapData(const octomap::OcTree& tree) {
  std::stringstream bytes(std::ios::out | std::ios::binary);
  tree.writeBinaryData(bytes);
  const std::string data = bytes.str();
  return std::vector<std::int8_t>(data.begin(), data.end());
}

const octomap::OcTree& SeparationMonitor::octree() const {
  if (!tree_stale_) return *tree_;
  tree_->clear();
  for (std::size_t i = 0; i < flags_.size(); ++i) {
    const std::uint8_t f = flags_[i];
    if (f & kOccupied) {
      const Eigen::Vector3f c = centre(i);
      tree_->updateNode(tree_->coordToKey(octomap::point3d(c.x(), c.y(), c.z())), true, true);
    } else if (params_.octree_free_space && (f & kFree)) {
      const Eigen::Vector3f c = centre(i);
      tree_->updateNode(tree_->coordToKey(octomap::point3d(c.x(), c.y(), c.z())), false, true);
    }
  }
  tree_->updateInnerOccupancy();
  tree_stale_ = false;
  return *tree_;
}

std::vector<LabelledVoxel> SeparationMonitor::labelledVoxels() const {
  std::vector<LabelledVoxel> out;
  for (std::size_t i = 0; i < label_.size(); ++i)
    if (label_[i] != 0) out.push_back({centre(i), static_cast<VoxelLabel>(label_[i])});
  return out;
}

std::vector<Eigen::Vector3f> SeparationMonitor::humanVoxels() const {
  std::vector<Eigen::Vector3f> out;
  out.reserve(impl_->human.size());
  for (std::uint32_t i : impl_->human) out.push_back(centre(i));
  return out;
}

std::size_t SeparationMonitor::memoryUsage() const {
  return tree_->memoryUsage() + flags_.capacity() + label_.capacity() + background_.capacity() +
         ray_mark_.capacity() * sizeof(std::uint32_t);
}

}  // namespace rossini_rs4
