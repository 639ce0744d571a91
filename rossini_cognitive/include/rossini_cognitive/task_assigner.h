/// @file task_assigner.h
/// The task assignment of section 2.5: the MILP (2.3) solved with GLPK.
///
///   min  G = sum_{a,i,l} w_ai x_ail + (1 / t_max) sum_l c_l
///   s.t. sum_{a,l} x_ail = 1                                  for every task i            ("assignment")
///        sum_i t_ai x_ail <= c_l                              for every level l, agent a  ("cycle")
///        sum_{a,l} l x_ail + 1 <= sum_{a,l} l x_ajl           for every edge i -> j       ("precedence")
///        K_0 + sum_{i,l} x_Hil k_im <= K_max                  summed metrics, eq. 2.1    ("quality")
///        t_e K_0 + sum_{i,l} x_Hil t_Hi k_im <= K_max (t_m + sum_l c_l)   average, eq. 2.2 ("quality")
///   x_ail in {0, 1} (fixed to 0 when agent a cannot do task i), c_l >= 0.
/// The strict precedence of (2.3) becomes "+1 <=" because level indices are integers; the average
/// constraint is eq. 2.2 multiplied by its (positive) denominator, which keeps it linear.
#pragma once

#include "rossini_cognitive/job.h"

#include <string>
#include <vector>

namespace rossini_cognitive {

struct AssignmentLevel {
  std::vector<std::string> human;  ///< S_H(l), in task-file order
  std::vector<std::string> robot;  ///< S_R(l)
  double cycle_time = 0.0;         ///< [s] c_l (may exceed the busy time when a quality bound needs a pause)
  double human_busy = 0.0;         ///< [s] sum of the human's nominal times in the level
  double robot_busy = 0.0;         ///< [s]
};

struct Assignment {
  enum class Status { Optimal, Feasible, Infeasible, Error };
  Status status = Status::Error;
  std::string message;      ///< for Infeasible: which constraint family (and which member) made it so
  double objective = 0.0;   ///< G of eq. 2.3
  double cycle_time = 0.0;  ///< [s] sum of c_l
  std::vector<AssignmentLevel> levels;
  std::vector<double> job_quality;  ///< estimated K_m after the job (eq. 2.1 / 2.2 with nominal times)
  double solve_ms = 0.0;
  std::size_t level_count = 0;  ///< L: the levels of the result (the model's L when it was given)
  std::size_t levels_searched =
      0;  ///< the most levels considered (levels = 0: 1 + min(with successor, with predecessor))

  bool ok() const { return status == Status::Optimal || status == Status::Feasible; }
  /// Agent and level of a task, or throws std::out_of_range.
  std::pair<Agent, std::size_t> placement(const std::string& task) const;
};
const char* toString(Assignment::Status s);

/// Classes of interchangeable tasks (indices into job.tasks), each in index order, classes in the order of their
/// first task: tasks with the same data for both agents (capability, cost, time), the same quality weights and the
/// same predecessors and successors. Every constraint of (2.3) maps onto itself when two of them swap places, so
/// every model of the assigner orders them (symmetry breaking).
std::vector<std::vector<std::size_t>> interchangeableTasks(const Job& job);

class TaskAssigner {
 public:
  struct Options {
    /// L; 0 = the optimum of (2.3) over every level count. Merging adjacent levels never raises sum c_l, but
    /// precedences may forbid it, and a layout with more levels than the longest chain can then be cheaper.
    /// Solved with L = the longest chain (the thesis' layout, kept on a tie); then, unless a layout-free lower
    /// bound shows it optimal, with up to 1 + min(tasks with a successor, tasks with a predecessor) levels
    /// (some optimal layout has no mergeable adjacent levels; empty levels last and dropped) and a cutoff at
    /// the chain's G. `Assignment::message` says when more levels won.
    std::size_t levels = 0;
    double time_limit = 10.0;  ///< [s] GLPK time limit; the best incumbent is returned with status Feasible
    /// [s] budget of the search over more levels than the chain (levels = 0). When it runs out, the better
    /// of the chain's result and the search's incumbent is returned as Feasible, and `message` says that the
    /// level count was searched only so far.
    double level_search_time_limit = 0.5;
  };

  Assignment assign(const Job& job) const { return assign(job, Options{}); }
  Assignment assign(const Job& job, const Options& options) const;

  /// G of eq. 2.3 for a given placement (agent, level) per task, and whether it satisfies every
  /// constraint; `cycle_times` receives the smallest feasible c_l. Used to check optimality by enumeration.
  static bool evaluate(const Job& job, const std::vector<std::pair<Agent, std::size_t>>& placement, std::size_t levels,
                       double* objective, std::vector<double>* cycle_times);
};

}  // namespace rossini_cognitive
