#include "rossini_execution/time_parametrization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rossini_execution {

namespace {

struct Row {
  double a, b, c;  // a u + b x <= c
};

/// max (wu u + wx x) over the rows; returns false when infeasible. The feasible set is a bounded polygon
/// (every grid point has an acceleration row on u and 0 <= x <= x_max), so an optimum is a vertex.
bool maximize2(const std::vector<Row>& rows, double wu, double wx, double* u_out, double* x_out) {
  double best = -std::numeric_limits<double>::infinity();
  bool found = false;
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = i + 1; j < rows.size(); ++j) {
      const double det = rows[i].a * rows[j].b - rows[i].b * rows[j].a;
      if (std::abs(det) < 1e-14) continue;
      const double u = (rows[i].c * rows[j].b - rows[i].b * rows[j].c) / det;
      const double x = (rows[i].a * rows[j].c - rows[i].c * rows[j].a) / det;
      bool feasible = true;
      for (const auto& r : rows)
        if (r.a * u + r.b * x > r.c + 1e-9 * (1.0 + std::abs(r.c))) {
          feasible = false;
          break;
        }
      if (feasible && wu * u + wx * x > best) {
        best = wu * u + wx * x;
        *u_out = u;
        *x_out = x;
        found = true;
      }
    }
  return found;
}

}  // namespace

TimedPath TimedPath::compute(const rossini_core::BlendedPath& path, const Eigen::VectorXd& qd_max,
                             const Eigen::VectorXd& qdd_max, double ds, double initial_s_dot) {
  const auto n = static_cast<Eigen::Index>(path.dimension());
  if (qd_max.size() != n || qdd_max.size() != n)
    throw std::invalid_argument("TimedPath: one limit per joint is required");
  if (!((qd_max.array() > 0).all() && (qdd_max.array() > 0).all()))
    throw std::invalid_argument("TimedPath: limits must be > 0");
  if (!(ds > 0.0)) throw std::invalid_argument("TimedPath: the grid step must be > 0");
  // Grid: uniform, plus the junctions of the path's pieces (where the curvature jumps), so that every
  // interval lies inside one piece.
  std::vector<double> grid;
  const int uniform = std::max(2, static_cast<int>(std::ceil(path.length() / ds)));
  for (int k = 0; k <= uniform; ++k) grid.push_back(path.length() * k / uniform);
  for (double p : path.pieceStarts()) grid.push_back(p);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end(), [](double a, double b) { return b - a < 1e-9; }), grid.end());
  const int N = static_cast<int>(grid.size()) - 1;
  // Per interval k: tangent and curvature just inside its start and its end (the same piece).
  std::vector<Eigen::VectorXd> d1s(N), d2s(N), d1e(N), d2e(N);
  std::vector<double> x_max(N + 1, std::numeric_limits<double>::infinity());
  auto velocityBound = [&](const Eigen::VectorXd& tangent) {
    double xm = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < n; ++j)
      if (std::abs(tangent(j)) > 1e-12) xm = std::min(xm, std::pow(qd_max(j) / tangent(j), 2));
    return xm;
  };
  for (int k = 0; k < N; ++k) {
    const double eps = std::min(1e-9, (grid[k + 1] - grid[k]) / 4);
    d1s[k] = path.tangent(grid[k] + eps);
    d2s[k] = path.curvature(grid[k] + eps);
    d1e[k] = path.tangent(grid[k + 1] - eps);
    d2e[k] = path.curvature(grid[k + 1] - eps);
    x_max[k] = std::min(x_max[k], velocityBound(d1s[k]));
    x_max[k + 1] = std::min(x_max[k + 1], velocityBound(d1e[k]));
  }
  // Rows on (u, x_k) of interval k: the acceleration limits at its start (x = x_k) and at its end
  // (x = x_k + 2 h u), and the velocity bound at its start.
  auto rowsAt = [&](int k) {
    const double h = grid[k + 1] - grid[k];
    std::vector<Row> rows;
    for (Eigen::Index j = 0; j < n; ++j) {
      rows.push_back({d1s[k](j), d2s[k](j), qdd_max(j)});
      rows.push_back({-d1s[k](j), -d2s[k](j), qdd_max(j)});
      rows.push_back({d1e[k](j) + 2 * h * d2e[k](j), d2e[k](j), qdd_max(j)});
      rows.push_back({-d1e[k](j) - 2 * h * d2e[k](j), -d2e[k](j), qdd_max(j)});
    }
    rows.push_back({0.0, 1.0, x_max[k]});
    rows.push_back({0.0, -1.0, 0.0});
    return rows;
  };
  // Backward pass: K[k] = the largest x at s_k from which the path end is reachable at rest.
  std::vector<double> K(N + 1, 0.0);
  for (int k = N - 1; k >= 0; --k) {
    const double h = grid[k + 1] - grid[k];
    auto rows = rowsAt(k);
    rows.push_back({2 * h, 1.0, std::min(K[k + 1], x_max[k + 1])});
    rows.push_back({-2 * h, -1.0, 0.0});
    double u, x;
    K[k] = maximize2(rows, 0.0, 1.0, &u, &x) ? std::max(0.0, x) : 0.0;
  }
  // Forward pass from the initial speed: the largest u that keeps x_{k+1} controllable.
  TimedPath out(path);
  if (!std::isfinite(initial_s_dot) || initial_s_dot < 0.0)
    throw std::invalid_argument("TimedPath: initial speed must be >= 0");
  double x = initial_s_dot * initial_s_dot, t = 0.0;
  if (x > K[0] + 1e-12) {
    x = K[0];
    out.initial_lowered_ = true;
  }
  for (int k = 0; k < N; ++k) {
    const double h = grid[k + 1] - grid[k];
    double lo = -x / (2 * h), hi = (std::min(K[k + 1], x_max[k + 1]) - x) / (2 * h);
    for (const Row& r : rowsAt(k)) {
      if (std::abs(r.a) < 1e-12) continue;
      const double bound = (r.c - r.b * x) / r.a;  // r.a u <= r.c - r.b x
      if (r.a > 0)
        hi = std::min(hi, bound);
      else
        lo = std::max(lo, bound);
    }
    const double u = hi >= lo ? hi : lo;  // the largest feasible u (lo if rounding crossed them)
    const double x_next = std::max(0.0, x + 2 * h * u);
    out.samples_.push_back({t, grid[k], std::sqrt(x), u});
    const double v = std::sqrt(x) + std::sqrt(x_next);
    if (v < 1e-12)
      throw std::runtime_error("TimedPath: the path cannot be traversed at s = " + std::to_string(grid[k]));
    t += 2 * h / v;
    x = x_next;
  }
  out.samples_.push_back({t, path.length(), std::sqrt(x), 0.0});
  return out;
}

std::size_t TimedPath::segment(double t) const {
  auto it = std::upper_bound(samples_.begin(), samples_.end(), t, [](double v, const Sample& s) { return v < s.t; });
  if (it == samples_.begin()) return 0;
  return std::min(static_cast<std::size_t>(it - samples_.begin()) - 1, samples_.size() - 2);
}

double TimedPath::s(double t) const {
  if (t >= duration()) return path_.length();
  if (t <= 0.0) return 0.0;
  const Sample& a = samples_[segment(t)];
  const double tau = t - a.t;
  return std::min(path_.length(), a.s + a.s_dot * tau + 0.5 * a.u * tau * tau);
}

double TimedPath::sDot(double t) const {
  if (t >= duration() || t <= 0.0) return t <= 0.0 ? samples_.front().s_dot : samples_.back().s_dot;
  const Sample& a = samples_[segment(t)];
  return std::max(0.0, a.s_dot + a.u * (t - a.t));
}

double TimedPath::sDotAtS(double s) const {
  s = std::clamp(s, 0.0, path_.length());
  auto it = std::upper_bound(samples_.begin(), samples_.end(), s, [](double v, const Sample& x) { return v < x.s; });
  const std::size_t k =
      it == samples_.begin()
          ? 0
          : std::min<std::size_t>(static_cast<std::size_t>(it - samples_.begin()) - 1, samples_.size() - 2);
  const Sample& a = samples_[k];
  return std::sqrt(std::max(0.0, a.s_dot * a.s_dot + 2 * a.u * (s - a.s)));
}

Eigen::VectorXd TimedPath::position(double t) const { return path_.position(s(t)); }
Eigen::VectorXd TimedPath::velocity(double t) const { return path_.tangent(s(t)) * sDot(t); }
Eigen::VectorXd TimedPath::acceleration(double t) const {
  const double sd = sDot(t);
  const double u = (t <= 0.0 || t >= duration()) ? 0.0 : samples_[segment(t)].u;
  const double sv = s(t);
  return path_.tangent(sv) * u + path_.curvature(sv) * sd * sd;
}

}  // namespace rossini_execution
