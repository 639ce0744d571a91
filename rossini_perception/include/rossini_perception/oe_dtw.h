/// @file oe_dtw.h
/// Incremental open-end dynamic time warping (OE-DTW; P. Tormene, T. Giorgino, S. Quaglini, M. Stefanelli,
/// "Matching incomplete time series with dynamic time warping", Artif. Intell. Med. 45, 2009), used for the
/// task progress of section 2.7: the growing query (the human's wrist trajectory since the task started)
/// is aligned with every prefix of a complete reference, and the best prefix end gives %_compl.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace rossini_perception {

/// A multivariate trajectory sampled at a fixed period: one column per sample.
struct Trajectory {
  double period = 0.02;     ///< [s] sampling period
  Eigen::MatrixXd samples;  ///< features x samples (units of the features, here [m])
  std::size_t size() const { return static_cast<std::size_t>(samples.cols()); }
};

/// Open-end DTW against one reference. Each step() adds one query sample and updates the last column
/// of the cumulative cost matrix in O(m) time and memory (m = reference length).
///
/// Recurrence (symmetric, unit weights): D(i, j) = d(x_i, y_j) + min(D(i-1, j), D(i, j-1), D(i-1, j-1)),
/// D(0, 0) = d(x_0, y_0), d = Euclidean distance. The open end is j* = argmin_j D(n, j), the cumulative
/// cost itself as in Tormene et al.: every reference sample the alignment runs ahead costs its distance,
/// so a periodic or resting reference cannot be skipped for free (a cost normalised by n + j can, which
/// made the completion jump to 1 on the simulator's periodic work template). The completion is (j* + 1) / m.
class OpenEndDtw {
 public:
  OpenEndDtw() = default;
  /// Throws std::invalid_argument for an empty reference.
  explicit OpenEndDtw(Trajectory reference);

  /// Forgets the query (a new execution of the task starts).
  void reset();
  /// Adds one query sample (same number of features as the reference; throws std::invalid_argument otherwise).
  void step(const Eigen::VectorXd& x);

  std::size_t querySize() const { return n_; }
  std::size_t referenceSize() const { return reference_.size(); }
  /// Index j* of the reference sample matched by the last query sample (0 before the first step).
  std::size_t matchIndex() const { return match_; }
  /// [-] (j* + 1) / m in (0, 1]; 0 before the first step.
  double completion() const;
  /// Mean cost D(n, j*) / n of the best alignment per query sample [feature units].
  double cost() const { return best_cost_; }
  const Trajectory& reference() const { return reference_; }

 private:
  Trajectory reference_;
  std::vector<double> column_;  ///< D(n, j), j = 0..m-1
  std::size_t n_ = 0;
  std::size_t match_ = 0;
  double best_cost_ = 0.0;
};

}  // namespace rossini_perception
