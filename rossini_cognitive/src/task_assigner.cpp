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

enum Families : unsigned { kPrecedence = 1u, kQuality = 2u, kCompact = 4u, kWorkload = 8u, kSymmetry = 16u };

/// The tasks reachable from each task through precedences (its descendants), or leading to it (ancestors).
std::vector<std::vector<std::size_t>> reachable(const Job& job, bool forward) {
  const std::size_t N = job.tasks.size();
  std::vector<std::vector<std::size_t>> out(N);
  for (std::size_t i = 0; i < N; ++i) {
    std::vector<bool> seen(N, false);
    std::vector<std::size_t> stack = forward ? job.successors(i) : job.predecessors(i);
    while (!stack.empty()) {
      const std::size_t j = stack.back();
      stack.pop_back();
      if (seen[j]) continue;
      seen[j] = true;
      out[i].push_back(j);
      for (std::size_t k : forward ? job.successors(j) : job.predecessors(j)) stack.push_back(k);
    }
  }
  return out;
}

std::vector<std::size_t> descendantCounts(const Job& job) {
  std::vector<std::size_t> out;
  for (const auto& d : reachable(job, true)) out.push_back(d.size());
  return out;
}

/// Builds (2.3). `families` selects the optional constraint families (for diagnosing infeasibility);
/// `only_metric` >= 0 keeps a single quality constraint.
/// Level window of every task: a task with a chain of d tasks up to and including it cannot be placed
/// before level d, and one with a chain of h tasks from it to a sink not after level L - h + 1 (1-based).
/// Fixing x to 0 outside the window removes no feasible point but shrinks the branch-and-bound tree.
/// With kCompact (the non-empty levels come first) a task cannot stand after level N - D (1-based), D = its
/// descendants: every level before it holds at least one task that is neither it nor one of them.
std::vector<std::pair<std::size_t, std::size_t>> levelWindows(const Job& job, std::size_t L, bool compact) {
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
  const std::vector<std::size_t> desc = compact ? descendantCounts(job) : std::vector<std::size_t>(N, 0);
  std::vector<std::pair<std::size_t, std::size_t>> w(N);
  for (std::size_t i = 0; i < N; ++i) {
    std::size_t last = L >= h(i) ? L - h(i) : 0;  // 0-based, inclusive
    if (compact) last = std::min(last, N - 1 - desc[i]);
    w[i] = {d(i) - 1, last};
  }
  return w;
}

}  // namespace

std::vector<std::vector<std::size_t>> interchangeableTasks(const Job& job) {
  const auto same_agent = [](const AgentTaskData& a, const AgentTaskData& b) {
    return a.capable == b.capable && a.cost == b.cost && a.time == b.time;
  };
  const auto sorted = [](std::vector<std::size_t> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  std::vector<std::vector<std::size_t>> classes;
  for (std::size_t i = 0; i < job.tasks.size(); ++i) {
    const Task& t = job.tasks[i];
    auto it = std::find_if(classes.begin(), classes.end(), [&](const std::vector<std::size_t>& c) {
      const Task& u = job.tasks[c.front()];
      return same_agent(t.human, u.human) && same_agent(t.robot, u.robot) && t.quality_weights == u.quality_weights &&
             sorted(job.predecessors(i)) == sorted(job.predecessors(c.front())) &&
             sorted(job.successors(i)) == sorted(job.successors(c.front()));
    });
    if (it == classes.end())
      classes.push_back({i});
    else
      it->push_back(i);
  }
  return classes;
}

namespace {

Model build(const Job& job, std::size_t L, unsigned families, int only_metric = -1) {
  Model m;
  const std::size_t N = job.tasks.size();
  // Without precedences (the layout-free lower bound below) every level is open to every task.
  const auto window = families & kPrecedence ? levelWindows(job, L, families & kCompact)
                                             : std::vector<std::pair<std::size_t, std::size_t>>(N, {0, L - 1});
  const double inv_tmax = 1.0 / job.maxNominalTime();
  m.x.assign(2, std::vector<std::vector<std::size_t>>(N, std::vector<std::size_t>(L)));
  const auto open = [&](Agent a, std::size_t i, std::size_t l) {
    return job.tasks[i].agent(a).capable && l >= window[i].first && l <= window[i].second;
  };
  for (Agent a : kAgents) {
    for (std::size_t i = 0; i < N; ++i) {
      for (std::size_t l = 0; l < L; ++l)
        m.x[static_cast<int>(a)][i][l] =
            m.lp.addVariable(0, open(a, i, l) ? 1 : 0, job.tasks[i].agent(a).cost, true,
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
  // kSymmetry: of interchangeable tasks i < j (interchangeableTasks), 2l + a of i's placement (a = 0 human,
  // 1 robot) is at most j's. Any solution sorted so within each class is a solution of the same G: the optimum
  // stays, the symmetric copies branch and bound would visit go (Datalogic: two classes of four; its bound took
  // 16 ms without, its model with L = the chain 2.6 ms against 0.9 ms with). Every thesis job's layout is the
  // one it was without (assign on the job files, diffed).
  if (families & kSymmetry) {
    for (const auto& cls : interchangeableTasks(job)) {
      for (std::size_t k = 0; k + 1 < cls.size(); ++k) {
        std::vector<std::pair<std::size_t, double>> t;
        for (Agent a : kAgents)
          for (std::size_t l = 0; l < L; ++l) {
            const double key = 2.0 * double(l) + (a == Agent::Human ? 0.0 : 1.0);
            if (key == 0.0 || !open(a, cls[k], l)) continue;  // the class shares its windows
            t.emplace_back(m.x[static_cast<int>(a)][cls[k]][l], key);
            t.emplace_back(m.x[static_cast<int>(a)][cls[k + 1]][l], -key);
          }
        if (!t.empty())
          m.lp.addConstraint(
              t, -LinearProgram::kInf, 0,
              "task " + job.tasks[cls[k]].id + " placed before the same task " + job.tasks[cls[k + 1]].id);
      }
    }
  }
  if (families & kCompact) {
    // Symmetry breaking for the search over level counts: level l + 1 holds a task only when level l does (empty levels
    // last).
    for (std::size_t l = 0; l + 1 < L; ++l) {
      std::vector<std::pair<std::size_t, double>> t;
      for (Agent a : kAgents)
        for (std::size_t i = 0; i < N; ++i) {
          t.emplace_back(m.x[static_cast<int>(a)][i][l + 1], 1.0);
          t.emplace_back(m.x[static_cast<int>(a)][i][l], -double(N));
        }
      m.lp.addConstraint(t, -LinearProgram::kInf, 0, "level " + std::to_string(l + 2) + " after a non-empty level");
    }
  }
  if (families & kWorkload) {
    // Only with L = 1 (the lower bound). In any layout let s_j = sum of c_l up to the last level of task j's
    // ancestors A_j. Those levels hold A_j, so s_j >= each agent's time on A_j; every task k with A_k
    // containing A_j (j, its descendants, its "siblings") stands in a later level, so sum c_l - s_j >= each
    // agent's time on them; an edge i -> j gives s_j >= s_i + t_i.
    const auto anc = reachable(job, false);
    std::vector<std::vector<bool>> is_anc(N, std::vector<bool>(N, false));
    for (std::size_t j = 0; j < N; ++j)
      for (std::size_t i : anc[j]) is_anc[j][i] = true;
    const auto after_set = [&](std::size_t j) {
      std::vector<std::size_t> k_set;
      for (std::size_t k = 0; k < N; ++k)
        if (std::all_of(anc[j].begin(), anc[j].end(), [&](std::size_t i) { return is_anc[k][i]; })) k_set.push_back(k);
      return k_set;
    };
    std::vector<std::size_t> start(N);
    for (std::size_t j = 0; j < N; ++j)
      start[j] = m.lp.addVariable(0, LinearProgram::kInf, 0.0, false, "s_" + job.tasks[j].id);
    const auto work = [&](Agent a, std::size_t i) {
      return std::make_pair(m.x[static_cast<int>(a)][i][0], job.tasks[i].agent(a).time);
    };
    for (std::size_t j = 0; j < N; ++j) {
      const std::vector<std::size_t> later = after_set(j);
      for (Agent a : kAgents) {
        std::vector<std::pair<std::size_t, double>> before{{start[j], -1.0}}, after{{start[j], 1.0}, {m.c[0], -1.0}};
        for (std::size_t i : anc[j]) before.push_back(work(a, i));
        for (std::size_t k : later) after.push_back(work(a, k));
        m.lp.addConstraint(before, -LinearProgram::kInf, 0, "work of the agents before task " + job.tasks[j].id);
        m.lp.addConstraint(after, -LinearProgram::kInf, 0, "work of the agents from task " + job.tasks[j].id);
      }
    }
    for (const auto& [i, j] : job.precedences) {
      std::vector<std::pair<std::size_t, double>> t{{start[i], 1.0}, {start[j], -1.0}};
      for (Agent a : kAgents) t.push_back(work(a, i));
      m.lp.addConstraint(t, -LinearProgram::kInf, 0, "path " + job.tasks[i].id + " -> " + job.tasks[j].id);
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

/// Keeps only layouts with G below `bound` (by 1e-6): the incumbent of the search over level counts, so that
/// branch and bound prunes every node that cannot beat it.
void addObjectiveCutoff(const Job& job, Model& m, double bound) {
  std::vector<std::pair<std::size_t, double>> t;
  for (Agent a : kAgents)
    for (std::size_t i = 0; i < job.tasks.size(); ++i)
      for (std::size_t x : m.x[static_cast<int>(a)][i]) t.emplace_back(x, job.tasks[i].agent(a).cost);
  for (std::size_t c : m.c) t.emplace_back(c, 1.0 / job.maxNominalTime());
  m.lp.addConstraint(t, -LinearProgram::kInf, bound - 1e-6, "objective below the incumbent");
}

/// (2.3) with L levels. `compact` (the search over level counts) puts the empty levels last, drops them, keeps
/// only layouts cheaper than `better_than`, and reports Infeasible without a diagnosis when there is none.
Assignment solveWithLevels(const Job& job, std::size_t L, double time_limit, bool compact,
                           double better_than = LinearProgram::kInf) {
  Assignment out;
  const std::size_t chain = job.longestChain();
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

  Model model = build(job, L, kPrecedence | kQuality | kSymmetry | (compact ? kCompact : 0u));
  if (compact && std::isfinite(better_than)) addObjectiveCutoff(job, model, better_than);
  const auto r = model.lp.solve(time_limit);
  out.solve_ms = r.solve_seconds * 1000.0;
  if (compact && r.status == LinearProgram::Status::Infeasible) {
    out.status = Assignment::Status::Infeasible;
    out.message = "no layout is cheaper than the incumbent";
    return out;
  }
  if (r.status == LinearProgram::Status::Infeasible || r.status == LinearProgram::Status::NoSolution) {
    out.status =
        r.status == LinearProgram::Status::Infeasible ? Assignment::Status::Infeasible : Assignment::Status::Error;
    out.message = r.message;
    if (r.status == LinearProgram::Status::Infeasible) {
      // Find the family that makes it so: every metric bound alone, then the precedences.
      std::string culprits;
      for (std::size_t k = 0; k < job.metrics.size(); ++k) {
        const auto without = build(job, L, kPrecedence | kQuality, static_cast<int>(k)).lp.solve(time_limit);
        if (without.status == LinearProgram::Status::Infeasible)
          culprits += (culprits.empty() ? "" : "; ") + std::string("job-quality bound of metric '") +
                      job.metrics[k].name + "' (max " + std::to_string(job.metrics[k].max) + ")";
      }
      if (culprits.empty()) {
        const auto no_quality = build(job, L, kPrecedence).lp.solve(time_limit);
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
  if (compact) {
    // Empty levels are last; a pause (c_l above the busy times, eq. 2.2) GLPK put in one moves to the last
    // level with tasks, which leaves sum c_l unchanged.
    while (out.levels.size() > 1 && out.levels.back().human.empty() && out.levels.back().robot.empty()) {
      const double pause = out.levels.back().cycle_time;
      out.levels.pop_back();
      out.levels.back().cycle_time += pause;
    }
    out.level_count = out.levels.size();
  }
  out.job_quality = estimateQuality(job, by_human, out.cycle_time);
  return out;
}

constexpr std::size_t kLinkedEdgeBudget = 20000;  ///< DFS steps of linkedEdgeLevels before it gives up

/// The most levels an optimal layout needs, or `cap` when that is smaller or the search needs more than `budget`
/// steps. Merged neighbours (see TaskAssigner::assign) leave an optimal layout in which every pair of adjacent
/// levels l, l+1 holds an edge e_l = a_l -> b_l+1 with a_l in l and b_l+1 in l+1; in a middle level l, b_l and
/// a_l are the same task or neither precedes the other (they share a level). So L - 1 is at most the longest
/// sequence of distinct edges so linked, searched depth first with one level per task and every assigned
/// ancestor in an earlier level than its descendant.
std::size_t linkedEdgeLevels(const Job& job, std::size_t cap, std::size_t budget) {
  const std::size_t N = job.tasks.size();
  if (job.precedences.empty()) return std::min<std::size_t>(cap, 1);
  std::vector<std::vector<bool>> reach(N, std::vector<bool>(N, false));
  const auto desc = reachable(job, true);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j : desc[i]) reach[i][j] = true;
  std::vector<long> level(N, -1);
  std::size_t steps = 0, longest = 0;  // longest: edges in the longest sequence found
  // Gives `task` level `l` if it fits: unassigned and ordered with every assigned task, or already there.
  const auto place = [&](std::size_t task, long l, std::vector<std::size_t>& placed) {
    if (level[task] >= 0) return level[task] == l;
    for (std::size_t u = 0; u < N; ++u)
      if (level[u] >= 0 && ((reach[u][task] && level[u] >= l) || (reach[task][u] && level[u] <= l))) return false;
    level[task] = l;
    placed.push_back(task);
    return true;
  };
  bool gave_up = false;
  std::function<void(std::size_t, std::size_t)> extend = [&](std::size_t last, std::size_t edges) {
    longest = std::max(longest, edges);
    if (longest + 1 >= cap || gave_up) return;
    const std::size_t b = job.precedences[last].second;
    for (std::size_t f = 0; f < job.precedences.size(); ++f) {
      if (++steps > budget) {
        gave_up = true;
        return;
      }
      const auto [c, d] = job.precedences[f];
      if (c != b && (reach[b][c] || reach[c][b])) continue;  // b and c would share a level
      std::vector<std::size_t> placed;
      if (place(c, level[b], placed) && place(d, level[b] + 1, placed)) extend(f, edges + 1);
      for (std::size_t t : placed) level[t] = -1;
    }
  };
  for (std::size_t e = 0; e < job.precedences.size() && !gave_up; ++e) {
    std::vector<std::size_t> placed;
    place(job.precedences[e].first, 0, placed);
    place(job.precedences[e].second, 1, placed);
    extend(e, 1);
    for (std::size_t t : placed) level[t] = -1;
  }
  return gave_up ? cap : std::min(cap, longest + 1);
}

}  // namespace

Assignment TaskAssigner::assign(const Job& job, const Options& options) const {
  if (options.levels) {
    Assignment fixed = solveWithLevels(job, options.levels, options.time_limit, false);
    fixed.levels_searched = options.levels;
    return fixed;
  }
  // The optimum of (2.3) over every level count. Two adjacent levels with no precedence from the first to the
  // second merge into one at no cost (c = max of the summed busy times <= c_l + c_l+1; a pause keeps sum c_l
  // for eq. 2.2), so some optimal layout has, in every level but the last, a task with a successor in the
  // next, and in every level but the first a task with a predecessor: L <= 1 + the fewer of the tasks with a
  // successor and those with a predecessor (and <= N). L = the longest chain is the thesis' layout and is
  // kept on a tie, so that its schedules stay what the thesis prints when they are optimal. Tighter, when it
  // can be searched: linkedEdgeLevels.
  const std::size_t chain = job.longestChain(), N = job.tasks.size();
  std::size_t with_successor = 0, with_predecessor = 0;
  for (std::size_t i = 0; i < N; ++i) {
    with_successor += !job.successors(i).empty();
    with_predecessor += !job.predecessors(i).empty();
  }
  const std::size_t most =
      linkedEdgeLevels(job, std::min(N, 1 + std::min(with_successor, with_predecessor)), kLinkedEdgeBudget);
  Assignment by_chain = solveWithLevels(job, chain, options.time_limit, false);
  by_chain.levels_searched = most;  // up to `most` levels are covered by the bound or by the search below
  if (!by_chain.ok() || most <= chain) return by_chain;
  // A lower bound over every layout: (2.3) with one level (c_1 = sum_l c_l) and the precedences relaxed to the
  // work each agent must do before and after every task (kWorkload), with every quality bound. When the
  // chain's result reaches it, no layout is cheaper and the search over more levels is not needed.
  const auto bound = build(job, 1, kQuality | kWorkload | kSymmetry).lp.solve(options.time_limit);
  by_chain.solve_ms += bound.solve_seconds * 1000.0;
  if (by_chain.status == Assignment::Status::Optimal && bound.status == LinearProgram::Status::Optimal &&
      by_chain.objective <= bound.objective + 1e-9)
    return by_chain;
  const double left = std::min(options.level_search_time_limit, options.time_limit - by_chain.solve_ms / 1000.0);
  if (!(left > 0.0)) {
    by_chain.status = Assignment::Status::Feasible;
    by_chain.message =
        "optimal for " + std::to_string(chain) + " levels; no time left to search up to " + std::to_string(most);
    return by_chain;
  }
  Assignment any = solveWithLevels(job, most, left, true, by_chain.objective);
  any.solve_ms += by_chain.solve_ms;
  any.levels_searched = most;
  by_chain.solve_ms = any.solve_ms;
  if (any.status == Assignment::Status::Infeasible) return by_chain;  // no layout beats the chain's: optimal
  if (any.ok() && any.objective < by_chain.objective - 1e-9) {
    any.message =
        "more levels than the longest chain (" + std::to_string(chain) +
        ") are cheaper: " + std::to_string(any.level_count) + " levels" +
        (any.status == Assignment::Status::Optimal ? ""
                                                   : "; the search over up to " + std::to_string(most) +
                                                         " levels hit its " + std::to_string(left) + " s limit");
    return any;
  }
  if (any.status != Assignment::Status::Optimal) {
    // The search over level counts did not finish: the result is optimal for L = chain only.
    by_chain.status = Assignment::Status::Feasible;
    by_chain.message =
        "optimal for " + std::to_string(chain) + " levels; the search over up to " + std::to_string(most) + " levels " +
        (any.ok() || any.status == Assignment::Status::Error ? "hit its " + std::to_string(left) + " s limit"
                                                             : std::string("failed: ") + any.message);
  }
  return by_chain;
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
