#include "rossini_cognitive/task_assigner.h"

#include "rossini_core/linear_program.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace rossini_cognitive {

using rossini_core::LinearProgram;

const char* toString(Assignment::Status s) {
  switch (s) {
    case Assignment::Status::Optimal: return "optimal";
    case Assignment::Status::Feasible: return "feasible";
    case Assignment::Status::Infeasible: return "infeasible";
    case Assignment::Status::Error: return "error";
  }
  return "unknown";
}

std::pair<Agent, std::size_t> Assignment::placement(const std::string& task) const {
  for (std::size_t l = 0; l < levels.size(); ++l) {
    if (std::count(levels[l].human.begin(), levels[l].human.end(), task)) return {Agent::Human, l};
    if (std::count(levels[l].robot.begin(), levels[l].robot.end(), task)) return {Agent::Robot, l};
  }
  throw std::out_of_range("task '" + task + "' is not in the assignment");
}

namespace {

constexpr Agent kAgents[] = {Agent::Human, Agent::Robot};

struct Model {
  LinearProgram lp;
  // x[a][i][l]
  std::vector<std::vector<std::vector<std::size_t>>> x;
  std::vector<std::size_t> c;
};

enum Families : unsigned { kPrecedence = 1u, kQuality = 2u };

/// Builds (2.3). `families` selects the optional constraint families (for diagnosing infeasibility);
/// `only_metric` >= 0 keeps a single quality constraint.
/// Level window of every task: a task with a chain of d tasks up to and including it cannot be placed
/// before level d, and one with a chain of h tasks from it to a sink not after level L - h + 1 (1-based).
/// Fixing x to 0 outside the window removes no feasible point but shrinks the branch-and-bound tree.
std::vector<std::pair<std::size_t, std::size_t>> levelWindows(const Job& job, std::size_t L) {
  const std::size_t N = job.tasks.size();
  std::vector<std::size_t> depth(N, 0), height(N, 0);
  std::function<std::size_t(std::size_t)> d = [&](std::size_t i) -> std::size_t {
    if (depth[i]) return depth[i];
    std::size_t best = 1;
    for (std::size_t p : job.predecessors(i)) best = std::max(best, d(p) + 1);
    return depth[i] = best;
  };
  std::function<std::size_t(std::size_t)> h = [&](std::size_t i) -> std::size_t {
    if (height[i]) return height[i];
    std::size_t best = 1;
    for (std::size_t s : job.successors(i)) best = std::max(best, h(s) + 1);
    return height[i] = best;
  };
  std::vector<std::pair<std::size_t, std::size_t>> w(N);
  for (std::size_t i = 0; i < N; ++i) w[i] = {d(i) - 1, L >= h(i) ? L - h(i) : 0};  // 0-based, inclusive
  return w;
}

Model build(const Job& job, std::size_t L, unsigned families, int only_metric = -1) {
  Model m;
  const std::size_t N = job.tasks.size();
  const auto window = levelWindows(job, L);
  const double inv_tmax = 1.0 / job.maxNominalTime();
  m.x.assign(2, std::vector<std::vector<std::size_t>>(N, std::vector<std::size_t>(L)));
  for (Agent a : kAgents) {
    for (std::size_t i = 0; i < N; ++i) {
      const AgentTaskData& d = job.tasks[i].agent(a);
      for (std::size_t l = 0; l < L; ++l)
        m.x[static_cast<int>(a)][i][l] =
            m.lp.addVariable(0, d.capable && l >= window[i].first && l <= window[i].second ? 1 : 0, d.cost, true,
                             "x_" + std::string(toString(a)) + "_" + job.tasks[i].id + "_" + std::to_string(l + 1));
    }
  }
  for (std::size_t l = 0; l < L; ++l)
    m.c.push_back(m.lp.addVariable(0, LinearProgram::kInf, inv_tmax, false, "c_" + std::to_string(l + 1)));

  for (std::size_t i = 0; i < N; ++i) {
    std::vector<std::pair<std::size_t, double>> t;
    for (Agent a : kAgents)
      for (std::size_t l = 0; l < L; ++l) t.emplace_back(m.x[static_cast<int>(a)][i][l], 1.0);
    m.lp.addConstraint(t, 1, 1, "assignment of task " + job.tasks[i].id);
  }
  for (Agent a : kAgents) {
    for (std::size_t l = 0; l < L; ++l) {
      std::vector<std::pair<std::size_t, double>> t;
      for (std::size_t i = 0; i < N; ++i)
        if (job.tasks[i].agent(a).capable) t.emplace_back(m.x[static_cast<int>(a)][i][l], job.tasks[i].agent(a).time);
      t.emplace_back(m.c[l], -1.0);
      m.lp.addConstraint(t, -LinearProgram::kInf, 0,
                         "cycle time of level " + std::to_string(l + 1) + " (" + toString(a) + ")");
    }
  }
  if (families & kPrecedence) {
    for (const auto& [i, j] : job.precedences) {
      std::vector<std::pair<std::size_t, double>> t;
      for (Agent a : kAgents)
        for (std::size_t l = 0; l < L; ++l) {
          t.emplace_back(m.x[static_cast<int>(a)][i][l], double(l + 1));
          t.emplace_back(m.x[static_cast<int>(a)][j][l], -double(l + 1));
        }
      m.lp.addConstraint(t, -LinearProgram::kInf, -1, "precedence " + job.tasks[i].id + " -> " + job.tasks[j].id);
    }
  }
  if (families & kQuality) {
    for (std::size_t k = 0; k < job.metrics.size(); ++k) {
      if (only_metric >= 0 && static_cast<std::size_t>(only_metric) != k) continue;
      const Metric& metric = job.metrics[k];
      const MetricState& s = job.shift[k];
      std::vector<std::pair<std::size_t, double>> t;
      const int h = static_cast<int>(Agent::Human);
      if (metric.type == Metric::Type::Summed) {
        for (std::size_t i = 0; i < N; ++i)
          for (std::size_t l = 0; l < L; ++l)
            if (job.tasks[i].human.capable) t.emplace_back(m.x[h][i][l], job.tasks[i].quality_weights[k]);
        m.lp.addConstraint(t, -LinearProgram::kInf, metric.max - s.K0,
                           "job-quality bound of metric '" + metric.name + "' (eq. 2.1)");
      } else {
        for (std::size_t i = 0; i < N; ++i)
          for (std::size_t l = 0; l < L; ++l)
            if (job.tasks[i].human.capable)
              t.emplace_back(m.x[h][i][l], job.tasks[i].human.time * job.tasks[i].quality_weights[k]);
        for (std::size_t l = 0; l < L; ++l) t.emplace_back(m.c[l], -metric.max);
        m.lp.addConstraint(t, -LinearProgram::kInf, metric.max * s.t_m - s.t_e * s.K0,
                           "job-quality bound of metric '" + metric.name + "' (eq. 2.2)");
      }
    }
  }
  return m;
}

std::vector<double> estimateQuality(const Job& job, const std::vector<bool>& by_human, double cycle_time) {
  std::vector<double> out;
  for (std::size_t k = 0; k < job.metrics.size(); ++k) {
    double summed = 0.0, timed = 0.0;
    for (std::size_t i = 0; i < job.tasks.size(); ++i)
      if (by_human[i]) {
        summed += job.tasks[i].quality_weights[k];
        timed += job.tasks[i].human.time * job.tasks[i].quality_weights[k];
      }
    const MetricState& s = job.shift[k];
    if (job.metrics[k].type == Metric::Type::Summed) {
      out.push_back(s.K0 + summed);
    } else {
      const double frame = s.t_m + cycle_time;
      out.push_back(frame > 0.0 ? (s.t_e * s.K0 + timed) / frame : 0.0);
    }
  }
  return out;
}

}  // namespace

Assignment TaskAssigner::assign(const Job& job, const Options& options) const {
  Assignment out;
  const std::size_t chain = job.longestChain();
  const std::size_t L = options.levels ? options.levels : chain;
  out.level_count = L;
  if (L < chain) {
    const auto ids = job.longestChainIds();
    std::string c;
    for (const auto& id : ids) c += (c.empty() ? "" : " -> ") + id;
    out.status = Assignment::Status::Infeasible;
    out.message = "precedence: the chain " + c + " needs " + std::to_string(chain) + " levels, the model has " +
                  std::to_string(L);
    return out;
  }

  Model model = build(job, L, kPrecedence | kQuality);
  const auto r = model.lp.solve(options.time_limit);
  out.solve_ms = r.solve_seconds * 1000.0;
  if (r.status == LinearProgram::Status::Infeasible || r.status == LinearProgram::Status::NoSolution) {
    out.status =
        r.status == LinearProgram::Status::Infeasible ? Assignment::Status::Infeasible : Assignment::Status::Error;
    out.message = r.message;
    if (r.status == LinearProgram::Status::Infeasible) {
      // Find the family that makes it so: every metric bound alone, then the precedences.
      std::string culprits;
      for (std::size_t k = 0; k < job.metrics.size(); ++k) {
        const auto without = build(job, L, kPrecedence | kQuality, static_cast<int>(k)).lp.solve(options.time_limit);
        if (without.status == LinearProgram::Status::Infeasible)
          culprits += (culprits.empty() ? "" : "; ") + std::string("job-quality bound of metric '") +
                      job.metrics[k].name + "' (max " + std::to_string(job.metrics[k].max) + ")";
      }
      if (culprits.empty()) {
        const auto no_quality = build(job, L, kPrecedence).lp.solve(options.time_limit);
        culprits = no_quality.status == LinearProgram::Status::Infeasible
                       ? "precedence constraints with " + std::to_string(L) + " levels"
                       : "the job-quality bounds taken together";
      }
      out.message = "infeasible: " + culprits;
    }
    return out;
  }
  if (r.status != LinearProgram::Status::Optimal && r.status != LinearProgram::Status::Feasible) {
    out.status = Assignment::Status::Error;
    out.message = std::string("GLPK: ") + rossini_core::toString(r.status) + " " + r.message;
    return out;
  }
  out.status = r.status == LinearProgram::Status::Optimal ? Assignment::Status::Optimal : Assignment::Status::Feasible;
  out.message = r.message;
  out.objective = r.objective;
  std::vector<bool> by_human(job.tasks.size(), false);
  out.levels.resize(L);
  for (std::size_t l = 0; l < L; ++l) {
    AssignmentLevel& level = out.levels[l];
    level.cycle_time = r.x[model.c[l]];
    for (std::size_t i = 0; i < job.tasks.size(); ++i) {
      if (r.x[model.x[0][i][l]] > 0.5) {
        level.human.push_back(job.tasks[i].id);
        level.human_busy += job.tasks[i].human.time;
        by_human[i] = true;
      }
      if (r.x[model.x[1][i][l]] > 0.5) {
        level.robot.push_back(job.tasks[i].id);
        level.robot_busy += job.tasks[i].robot.time;
      }
    }
    out.cycle_time += level.cycle_time;
  }
  out.job_quality = estimateQuality(job, by_human, out.cycle_time);
  return out;
}

bool TaskAssigner::evaluate(const Job& job, const std::vector<std::pair<Agent, std::size_t>>& placement,
                            std::size_t levels, double* objective, std::vector<double>* cycle_times) {
  if (placement.size() != job.tasks.size()) throw std::invalid_argument("evaluate: one placement per task is required");
  std::vector<double> busy_h(levels, 0.0), busy_r(levels, 0.0);
  std::vector<bool> by_human(job.tasks.size(), false);
  double cost = 0.0;
  for (std::size_t i = 0; i < placement.size(); ++i) {
    const auto [a, l] = placement[i];
    const AgentTaskData& d = job.tasks[i].agent(a);
    if (!d.capable || l >= levels) return false;
    cost += d.cost;
    (a == Agent::Human ? busy_h : busy_r)[l] += d.time;
    by_human[i] = a == Agent::Human;
  }
  for (const auto& [i, j] : job.precedences)
    if (placement[i].second >= placement[j].second) return false;
  std::vector<double> c(levels);
  double total = 0.0;
  for (std::size_t l = 0; l < levels; ++l) total += c[l] = std::max(busy_h[l], busy_r[l]);
  // Average metrics may need a pause: the smallest total cycle time that meets every bound.
  for (std::size_t k = 0; k < job.metrics.size(); ++k) {
    const Metric& m = job.metrics[k];
    const MetricState& s = job.shift[k];
    double summed = 0.0, timed = 0.0;
    for (std::size_t i = 0; i < job.tasks.size(); ++i)
      if (by_human[i]) {
        summed += job.tasks[i].quality_weights[k];
        timed += job.tasks[i].human.time * job.tasks[i].quality_weights[k];
      }
    if (m.type == Metric::Type::Summed) {
      if (s.K0 + summed > m.max + 1e-9) return false;
    } else {
      const double needed = (s.t_e * s.K0 + timed) / m.max - s.t_m;
      if (needed > total) {
        if (levels) c[levels - 1] += needed - total;
        total = needed;
      }
    }
  }
  if (objective) *objective = cost + total / job.maxNominalTime();
  if (cycle_times) *cycle_times = c;
  return true;
}

}  // namespace rossini_cognitive
