#include "rossini_core/link_capsules.h"

#include "rossini_core/yaml_field.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rossini_core {

Capsule enclosingCapsule(const std::vector<Vec3>& points) {
  if (points.empty()) throw std::invalid_argument("enclosingCapsule: no points");
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("enclosingCapsule: a non-finite point");
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) cov += (p - mean) * (p - mean).transpose();
  // The eigenvector of the largest eigenvalue (Eigen sorts them in increasing order) is the principal axis.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Vec3 axis = eig.eigenvectors().col(2);
  if (!(axis.norm() > 0.5)) axis = Vec3::UnitZ();  // all points equal
  axis.normalize();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, radius = 0.0;
  for (const Vec3& p : points) {
    const double s = (p - mean).dot(axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    radius = std::max(radius, ((p - mean) - s * axis).norm());
  }
  // Every point projects into [lo, hi] within `radius` of the axis: inside the cylinder part of the capsule.
  return {mean + lo * axis, mean + hi * axis, radius};
}

Capsule boxCapsule(const Vec3& size) {
  Eigen::Index longest = 0;
  size.cwiseAbs().maxCoeff(&longest);
  Vec3 half = size.cwiseAbs() / 2.0;
  const double length = half[longest];
  half[longest] = 0.0;
  // The box's points lie within `length` along the longest edge and within its half cross-diagonal of that axis.
  const Vec3 axis = Vec3::Unit(longest);
  return {-length * axis, length * axis, half.norm()};
}

namespace {

std::vector<Vec3> asciiStl(const std::string& text, const std::string& path) {
  std::vector<Vec3> out;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (word != "vertex") continue;
    Vec3 v;
    if (!(in >> v.x() >> v.y() >> v.z())) throw std::runtime_error(path + ": malformed ASCII STL vertex");
    out.push_back(v);
  }
  return out;
}

}  // namespace

std::vector<Vec3> readStlVertices(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the STL mesh");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Vec3> out;
  // Binary: an 80-byte header, a uint32 triangle count, 50 bytes per triangle (normal, 3 vertices, attribute).
  std::uint32_t triangles = 0;
  if (data.size() >= 84) std::memcpy(&triangles, data.data() + 80, sizeof triangles);
  if (data.size() >= 84 && data.size() == 84 + 50 * static_cast<std::size_t>(triangles)) {
    for (std::uint32_t t = 0; t < triangles; ++t) {
      const char* tri = data.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;
      for (int k = 0; k < 3; ++k) {
        float xyz[3];
        std::memcpy(xyz, tri + 12 * k, sizeof xyz);
        out.emplace_back(xyz[0], xyz[1], xyz[2]);
      }
    }
  } else if (data.compare(0, 5, "solid") == 0) {
    out = asciiStl(data, path);
  } else {
    throw std::runtime_error(path + ": not an STL mesh (neither binary nor ASCII)");
  }
  if (out.empty()) throw std::runtime_error(path + ": the STL mesh has no vertex");
  for (const Vec3& v : out)
    if (!v.allFinite()) throw std::runtime_error(path + ": the STL mesh has a non-finite vertex");
  return out;
}

CapsuleSource loadCapsuleFile(const std::string& path) {
  const Field root = loadYamlFile(path);
  root.allowKeys({"capsules", "sources"});
  CapsuleSource s;
  s.kind = CapsuleSource::Kind::SideFile;
  s.side_file = path;
  for (const Field& c : root["capsules"].list()) {
    c.allowKeys({"link", "a", "b", "radius"});
    s.side.push_back({c["link"].id(), c["a"].vec3(), c["b"].vec3(), c["radius"].positive()});
  }
  if (s.side.empty()) root["capsules"].fail("lists no capsule");
  return s;
}

}  // namespace rossini_core
