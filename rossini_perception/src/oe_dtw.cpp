#include "rossini_perception/oe_dtw.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace rossini_perception {

OpenEndDtw::OpenEndDtw(Trajectory reference) : reference_(std::move(reference)) {
  if (reference_.size() == 0 || reference_.samples.rows() == 0)
    throw std::invalid_argument("OpenEndDtw: empty reference");
  column_.assign(reference_.size(), 0.0);
}

void OpenEndDtw::reset() {
  n_ = 0;
  match_ = 0;
  best_cost_ = 0.0;
  std::fill(column_.begin(), column_.end(), 0.0);
}

void OpenEndDtw::step(const Eigen::VectorXd& x) {
  const Eigen::MatrixXd& y = reference_.samples;
  if (x.size() != y.rows())
    throw std::invalid_argument("OpenEndDtw::step: sample has " + std::to_string(x.size()) +
                                " features, the reference " + std::to_string(y.rows()));
  const std::size_t m = column_.size();
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_j = 0;
  if (n_ == 0) {
    // First row: D(0, j) = sum_{k<=j} d(x_0, y_k).
    double acc = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      acc += (y.col(static_cast<Eigen::Index>(j)) - x).norm();
      column_[j] = acc;
    }
  } else {
    double diag = column_[0];  // D(n-1, j-1) for the next j
    column_[0] += (y.col(0) - x).norm();
    for (std::size_t j = 1; j < m; ++j) {
      const double up = column_[j];  // D(n-1, j)
      const double d = (y.col(static_cast<Eigen::Index>(j)) - x).norm();
      column_[j] = d + std::min({up, column_[j - 1], diag});
      diag = up;
    }
  }
  ++n_;
  for (std::size_t j = 0; j < m; ++j) {
    if (column_[j] < best) {
      best = column_[j];
      best_j = j;
    }
  }
  match_ = best_j;
  best_cost_ = best / static_cast<double>(n_);
}

double OpenEndDtw::completion() const {
  if (n_ == 0) return 0.0;
  return static_cast<double>(match_ + 1) / static_cast<double>(column_.size());
}

}  // namespace rossini_perception
