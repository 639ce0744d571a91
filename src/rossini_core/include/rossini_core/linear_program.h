/// @file linear_program.h
/// A small builder over GLPK for linear and mixed-integer linear programs (used by the task assignment
/// MILP of eq. 2.3 and to cross-check closed-form solutions).
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace rossini_core {

/// min / max  c^T x  s.t.  row_lb <= A x <= row_ub,  lb <= x <= ub,  x_j integer for integer columns.
class LinearProgram {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  enum class Sense { Minimize, Maximize };
  enum class Status {
    Optimal,     ///< proven optimal
    Feasible,    ///< time limit hit; `x` is the best incumbent
    Infeasible,  ///< no point satisfies the constraints
    Unbounded,   ///< the objective is unbounded
    NoSolution,  ///< time limit hit before any feasible point, or a solver error
  };

  struct Result {
    Status status = Status::NoSolution;
    double objective = 0.0;
    std::vector<double> x;
    double solve_seconds = 0.0;
    std::string message;  ///< solver diagnostics for non-optimal outcomes
  };

  explicit LinearProgram(Sense sense = Sense::Minimize) : sense_(sense) {}

  /// Adds a column and returns its index. Throws std::invalid_argument for lb > ub or NaN.
  std::size_t addVariable(double lb, double ub, double cost, bool integer = false, std::string name = {});
  /// Adds a row lb <= sum(coef * x) <= ub (either bound may be infinite) and returns its index.
  std::size_t addConstraint(const std::vector<std::pair<std::size_t, double>>& terms, double lb, double ub,
                            std::string name = {});
  std::size_t variableCount() const { return columns_.size(); }
  std::size_t constraintCount() const { return rows_.size(); }
  const std::string& constraintName(std::size_t row) const { return rows_.at(row).name; }

  /// Solves with GLPK (simplex, then branch-and-cut when there are integer columns).
  /// time_limit_seconds <= 0 means no limit.
  Result solve(double time_limit_seconds = 0.0) const;
  /// For LPs without integer columns: finish with GLPK's exact (rational arithmetic) simplex, for
  /// cross-checking closed-form solutions (the floating-point simplex with presolve may end slightly
  /// outside narrow rows).
  void setExact(bool exact) { exact_ = exact; }

 private:
  struct Column {
    double lb, ub, cost;
    bool integer;
    std::string name;
  };
  struct Row {
    std::vector<std::pair<std::size_t, double>> terms;
    double lb, ub;
    std::string name;
  };
  Sense sense_;
  bool exact_ = false;
  std::vector<Column> columns_;
  std::vector<Row> rows_;
};

const char* toString(LinearProgram::Status status);

}  // namespace rossini_core
