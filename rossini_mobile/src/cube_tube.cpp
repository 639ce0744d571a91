#include <rossini_mobile/cube_tube.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rossini_mobile {

namespace {

std::string format(const Vec3& p) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

/// The path with points inserted so that consecutive points are at most `spacing` apart (every input point kept).
std::vector<Vec3> resample(const std::vector<Vec3>& path, double spacing) {
  std::vector<Vec3> out{path.front()};
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec3 a = path[k - 1], b = path[k];
    const auto steps = static_cast<std::size_t>(std::ceil((b - a).norm() / spacing));
    for (std::size_t s = 1; s < steps; ++s) out.push_back(a + (b - a) * (static_cast<double>(s) / steps));
    out.push_back(b);
  }
  return out;
}

}  // namespace

bool Cube::contains(const Vec3& p, double margin) const {
  return ((p - centre).cwiseAbs().array() <= edge / 2.0 - margin + 1e-12).all();
}

Eigen::Matrix<double, 6, 3> Cube::faceNormals() const {
  Eigen::Matrix<double, 6, 3> a = Eigen::Matrix<double, 6, 3>::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    a(2 * axis, axis) = -1.0;
    a(2 * axis + 1, axis) = 1.0;
  }
  return a;
}

Eigen::Matrix<double, 6, 1> Cube::faceOffsets() const {
  // -x <= -(x_c - l/2) and x <= x_c + l/2 per axis. (6.4) prints the lower faces' offsets as x_c - l/2 without the
  // sign; these are the cube's own faces (the test checks A x <= b against contains()).
  Eigen::Matrix<double, 6, 1> b;
  for (int axis = 0; axis < 3; ++axis) {
    b(2 * axis) = -(centre(axis) - edge / 2.0);
    b(2 * axis + 1) = centre(axis) + edge / 2.0;
  }
  return b;
}

ObstacleBox obstacleBox(const rossini_core::GeometrySpec& g) {
  const Eigen::Matrix3d r = g.pose.isometry().linear();
  Vec3 half;
  if (g.type == rossini_core::GeometrySpec::Type::Box) {
    half = r.cwiseAbs() * (g.size / 2.0);  // the rotated box's extent along each world axis
  } else {
    const Vec3 axis = r.col(2);
    for (int i = 0; i < 3; ++i)
      half(i) = std::abs(axis(i)) * g.length / 2.0 + g.radius * std::sqrt(std::max(0.0, 1.0 - axis(i) * axis(i)));
  }
  return ObstacleBox{g.id, rossini_core::Aabb{g.pose.xyz - half, g.pose.xyz + half}};
}

std::vector<ObstacleBox> obstacleBoxes(const rossini_core::CellDescription& cell) {
  std::vector<ObstacleBox> out;
  for (const auto& g : cell.static_geometry) out.push_back(obstacleBox(g));
  return out;
}

double boxDistance(const Vec3& min_a, const Vec3& max_a, const Vec3& min_b, const Vec3& max_b) {
  const Vec3 gap = (min_b - max_a).cwiseMax(min_a - max_b).cwiseMax(Vec3::Zero());
  return gap.norm();
}

void CubeTubeOptions::validate() const {
  const auto bad = [](const std::string& field, const std::string& why) {
    throw std::invalid_argument("cube tube option " + field + ": " + why);
  };
  if (!(max_edge > 0.0) || !std::isfinite(max_edge)) bad("max_edge", "lambda_h must be > 0 m and finite");
  if (!(min_edge > 0.0) || !(min_edge <= max_edge)) bad("min_edge", "must be > 0 m and <= max_edge");
  if (!(clearance >= 0.0) || !std::isfinite(clearance)) bad("clearance", "must be >= 0 m and finite");
  if (!(shrink > 0.0 && shrink < 1.0)) bad("shrink", "must be in (0, 1)");
  if (!(overlap > 0.0 && overlap < 0.5)) bad("overlap", "must be in (0, 0.5)");
}

std::vector<std::vector<Vec3>> linkCentrePaths(const rossini_core::KinematicChain& chain, const Eigen::VectorXd& q_a,
                                               const Eigen::VectorXd& q_b, int samples) {
  if (samples < 1) throw std::invalid_argument("link centre paths: samples must be >= 1");
  std::vector<std::vector<Vec3>> paths(chain.linkCapsules().size());
  for (int k = 0; k <= samples; ++k) {
    const auto capsules = chain.capsules(q_a + (q_b - q_a) * (static_cast<double>(k) / samples));
    for (std::size_t l = 0; l < paths.size(); ++l) paths[l].push_back((capsules[l].a + capsules[l].b) / 2.0);
  }
  return paths;
}

CubeTube buildCubeTube(const std::vector<Vec3>& path, const std::vector<ObstacleBox>& obstacles,
                       const CubeTubeOptions& options) {
  options.validate();
  if (path.empty()) throw std::invalid_argument("cube tube: the path has no point");
  for (std::size_t k = 0; k < path.size(); ++k)
    if (!path[k].allFinite())
      throw std::invalid_argument("cube tube: path point " + std::to_string(k) + " is not finite");

  // Spacing below the smallest cube's inner half-width, so that every new cube lets the walk advance.
  const double spacing = options.min_edge * (0.5 - options.overlap) / 2.0;
  CubeTube tube;
  tube.path = resample(path, spacing);

  const auto closest = [&](const Vec3& centre, double edge) {
    const Vec3 lo = (centre.array() - edge / 2.0).matrix(), hi = (centre.array() + edge / 2.0).matrix();
    std::pair<double, const ObstacleBox*> best{std::numeric_limits<double>::infinity(), nullptr};
    for (const auto& o : obstacles) {
      const double d = boxDistance(lo, hi, o.box.min, o.box.max);
      if (d < best.first) best = {d, &o};
    }
    return best;
  };
  const auto freeCube = [&](const Vec3& centre) {
    for (double edge = options.max_edge; edge > options.min_edge; edge *= options.shrink)
      if (closest(centre, edge).first > options.clearance) return Cube{centre, edge};
    const auto [d, o] = closest(centre, options.min_edge);
    if (d > options.clearance) return Cube{centre, options.min_edge};
    throw std::runtime_error("cube tube: no cube of " + std::to_string(options.min_edge) + " m around the path point " +
                             format(centre) + " keeps " + std::to_string(options.clearance) + " m from obstacle '" +
                             o->id + "' (distance " + std::to_string(d) +
                             " m): the planned path passes too close to it");
  };

  const std::size_t n = tube.path.size();
  tube.cubes.push_back(freeCube(tube.path.front()));
  tube.point_cube.assign(n, 0);
  std::size_t i = 0;
  while (true) {
    const Cube& cube = tube.cubes.back();
    const double margin = options.overlap * cube.edge;
    std::size_t j = i;
    while (j + 1 < n && cube.contains(tube.path[j + 1], margin)) ++j;
    for (std::size_t m = i + 1; m <= j; ++m) tube.point_cube[m] = tube.cubes.size() - 1;
    if (j + 1 >= n) break;
    if (j == i) {  // cannot happen with the spacing above; guards the loop against a numerical corner
      if (!cube.contains(tube.path[j + 1])) throw std::logic_error("cube tube: the walk did not advance");
      ++j;
      tube.point_cube[j] = tube.cubes.size() - 1;
    }
    // The next cube is centred on the last point deep inside this one: both contain a box around it of half-depth
    // min(overlap * edge, next edge / 2).
    tube.cubes.push_back(freeCube(tube.path[j]));
    i = j;
  }
  return tube;
}

}  // namespace rossini_mobile
