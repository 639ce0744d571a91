#include "rossini_cognitive/job.h"

#include "rossini_core/yaml_field.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>

namespace rossini_cognitive {

using rossini_core::DescriptionError;
using rossini_core::Field;

const char* toString(Agent a) { return a == Agent::Human ? "human" : "robot"; }

namespace {

AgentTaskData readAgent(const Field& f) {
  f.allowKeys({"capable", "cost", "time"});
  AgentTaskData d;
  d.capable = f.has("capable") ? f["capable"].boolean() : true;
  d.cost = f["cost"].positive();
  if (d.capable) {
    if (!f.has("time"))
      f.fail("a capable agent needs a nominal time (key 'time'); write 'capable: false' if it cannot do the task");
    d.time = f["time"].positive();
  } else if (f.has("time")) {
    f["time"].fail("an incapable agent has no time; remove it or set capable: true");
  }
  return d;
}

std::vector<MetricState> readShift(const Field& shift, const std::vector<Metric>& metrics) {
  std::vector<MetricState> out(metrics.size());
  for (const auto& [name, f] : shift.entries()) {
    auto it = std::find_if(metrics.begin(), metrics.end(), [&](const Metric& m) { return m.name == name; });
    if (it == metrics.end()) f.fail("is not a metric of the job");
    f.allowKeys({"K0", "t_e", "t_m"});
    MetricState& s = out[static_cast<std::size_t>(it - metrics.begin())];
    s.K0 = f.has("K0") ? f["K0"].nonNegative() : 0.0;
    s.t_e = f.has("t_e") ? f["t_e"].nonNegative() : 0.0;
    s.t_m = f.has("t_m") ? f["t_m"].nonNegative() : 0.0;
  }
  return out;
}

}  // namespace

std::size_t Job::taskIndex(const std::string& id) const {
  for (std::size_t i = 0; i < tasks.size(); ++i)
    if (tasks[i].id == id) return i;
  throw std::out_of_range("job '" + name + "' has no task '" + id + "'");
}

std::vector<std::size_t> Job::predecessors(std::size_t task) const {
  std::vector<std::size_t> out;
  for (const auto& [i, j] : precedences)
    if (j == task) out.push_back(i);
  return out;
}

std::vector<std::size_t> Job::successors(std::size_t task) const {
  std::vector<std::size_t> out;
  for (const auto& [i, j] : precedences)
    if (i == task) out.push_back(j);
  return out;
}

std::vector<std::string> Job::longestChainIds() const {
  // The graph is acyclic (checked at load): longest path by memoized depth-first search.
  std::vector<int> depth(tasks.size(), -1), next(tasks.size(), -1);
  std::function<int(std::size_t)> visit = [&](std::size_t i) -> int {
    if (depth[i] >= 0) return depth[i];
    int best = 1;
    for (std::size_t j : successors(i)) {
      const int d = visit(j) + 1;
      if (d > best) {
        best = d;
        next[i] = static_cast<int>(j);
      }
    }
    return depth[i] = best;
  };
  std::size_t start = 0;
  for (std::size_t i = 0; i < tasks.size(); ++i)
    if (visit(i) > visit(start)) start = i;
  std::vector<std::string> chain;
  for (int i = tasks.empty() ? -1 : static_cast<int>(start); i >= 0; i = next[static_cast<std::size_t>(i)])
    chain.push_back(tasks[static_cast<std::size_t>(i)].id);
  return chain;
}

std::size_t Job::longestChain() const { return longestChainIds().size(); }

double Job::maxNominalTime() const {
  double t = 0.0;
  for (const auto& task : tasks) {
    if (task.human.capable) t = std::max(t, task.human.time);
    if (task.robot.capable) t = std::max(t, task.robot.time);
  }
  return t;
}

Job loadJob(const std::string& path) {
  const Field root = rossini_core::loadYamlFile(path);
  root.allowKeys({"job", "metrics", "shift", "tasks"});
  Job job;
  job.file = path;
  const Field head = root["job"];
  head.allowKeys({"name", "description", "cell", "source"});
  job.name = head["name"].str();
  job.description = head.has("description") ? head["description"].str() : "";
  job.cell = head.has("cell") ? head["cell"].str() : "";

  if (auto metrics = root.optional("metrics")) {
    for (const Field& m : metrics->list()) {
      m.allowKeys({"name", "type", "max"});
      Metric metric;
      metric.name = m["name"].str();
      const std::string type = m["type"].str();
      if (type == "summed")
        metric.type = Metric::Type::Summed;
      else if (type == "average")
        metric.type = Metric::Type::Average;
      else
        m["type"].fail("must be summed (eq. 2.1) or average (eq. 2.2), got '" + type + "'");
      metric.max = m["max"].positive();
      if (std::any_of(job.metrics.begin(), job.metrics.end(), [&](const Metric& o) { return o.name == metric.name; }))
        m["name"].fail("duplicate metric '" + metric.name + "'");
      job.metrics.push_back(metric);
    }
  }
  job.shift.assign(job.metrics.size(), MetricState{});
  if (auto shift = root.optional("shift")) job.shift = readShift(*shift, job.metrics);

  const Field tasks = root["tasks"];
  const auto items = tasks.list();
  if (items.empty()) tasks.fail("a job needs at least one task");
  std::vector<std::vector<std::string>> succ_ids(items.size()), pred_ids(items.size());
  std::vector<Field> succ_fields, pred_fields;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const Field& f = items[k];
    f.allowKeys({"id", "description", "human", "robot", "quality", "successors", "predecessors", "area"});
    Task t;
    t.id = f["id"].id();
    if (std::any_of(job.tasks.begin(), job.tasks.end(), [&](const Task& o) { return o.id == t.id; }))
      f["id"].fail("duplicate task id '" + t.id + "'");
    t.description = f.has("description") ? f["description"].str() : "";
    t.human = readAgent(f["human"]);
    t.robot = readAgent(f["robot"]);
    if (!t.human.capable && !t.robot.capable) f.fail("task '" + t.id + "' can be done by neither agent");
    t.quality_weights.assign(job.metrics.size(), 0.0);
    if (auto q = f.optional("quality")) {
      for (const auto& [name, w] : q->entries()) {
        auto it = std::find_if(job.metrics.begin(), job.metrics.end(), [&](const Metric& m) { return m.name == name; });
        if (it == job.metrics.end()) w.fail("is not a metric of the job (declare it under metrics)");
        t.quality_weights[static_cast<std::size_t>(it - job.metrics.begin())] = w.nonNegative();
      }
    }
    if (f.has("area")) t.area = f["area"].id();
    if (f.has("successors")) {
      for (const Field& s : f["successors"].list()) succ_ids[k].push_back(s.id());
    }
    if (f.has("predecessors")) {
      for (const Field& s : f["predecessors"].list()) pred_ids[k].push_back(s.id());
    }
    job.tasks.push_back(t);
  }
  // Edges, with unknown ids named where they were written.
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t k = 0; k < items.size(); ++k) {
    auto resolve = [&](const std::string& id, const char* key) {
      for (std::size_t j = 0; j < job.tasks.size(); ++j)
        if (job.tasks[j].id == id) {
          if (j == k) items[k][key].fail("task '" + id + "' names itself");
          return j;
        }
      items[k][key].fail("unknown task id '" + id + "'");
    };
    for (const auto& id : succ_ids[k]) edges.insert({k, resolve(id, "successors")});
    for (const auto& id : pred_ids[k]) edges.insert({resolve(id, "predecessors"), k});
  }
  job.precedences.assign(edges.begin(), edges.end());

  // Cycle check (depth-first search with colours); report the cycle.
  std::vector<int> colour(job.tasks.size(), 0);
  std::vector<std::size_t> stack;
  std::function<void(std::size_t)> dfs = [&](std::size_t i) {
    colour[i] = 1;
    stack.push_back(i);
    for (std::size_t j : job.successors(i)) {
      if (colour[j] == 1) {
        std::string cycle;
        auto from = std::find(stack.begin(), stack.end(), j);
        for (auto it = from; it != stack.end(); ++it) cycle += job.tasks[*it].id + " -> ";
        throw DescriptionError(path, "tasks", "the precedence graph has a cycle: " + cycle + job.tasks[j].id);
      }
      if (colour[j] == 0) dfs(j);
    }
    stack.pop_back();
    colour[i] = 2;
  };
  for (std::size_t i = 0; i < job.tasks.size(); ++i)
    if (colour[i] == 0) dfs(i);
  return job;
}

void loadShiftState(Job& job, const std::string& path) {
  const Field root = rossini_core::loadYamlFile(path);
  root.allowKeys({"shift"});
  job.shift = readShift(root["shift"], job.metrics);
}

std::vector<MetricState> updateShiftState(const Job& job, const std::vector<ExecutedHumanTask>& human_tasks,
                                          double cycle_time) {
  std::vector<MetricState> next = job.shift;
  for (std::size_t m = 0; m < job.metrics.size(); ++m) {
    double summed = 0.0, timed = 0.0;
    for (const auto& e : human_tasks) {
      const double k = job.tasks[job.taskIndex(e.id)].quality_weights[m];
      summed += k;
      timed += e.duration * k;
    }
    MetricState& s = next[m];
    if (job.metrics[m].type == Metric::Type::Summed) {
      s.K0 += summed;  // eq. 2.1
    } else {
      const double frame = s.t_m + cycle_time;
      s.K0 = frame > 0.0 ? (s.t_e * s.K0 + timed) / frame : 0.0;  // eq. 2.2 with real times
      s.t_e = frame;
    }
    s.t_m += cycle_time;
  }
  return next;
}

}  // namespace rossini_cognitive
