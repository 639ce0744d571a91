// bench_cognitive: assignment time (MILP 2.3, GLPK) for the thesis' jobs and for random DAGs, and the cost
// of one rescheduling decision (DynamicScheduler::step with Alg. 6 penalties). Prints a table. Run by
// `./rossini bench`; not a test.
#include "rossini_cognitive/andor_scheduler.h"
#include "rossini_cognitive/dynamic_scheduler.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace rossini_cognitive;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
  double median, p90, max;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 9 / 10)], v.back()};
}

Job randomDag(std::size_t n, std::mt19937& rng) {
  std::uniform_real_distribution<double> cost(0.1, 1.0), time(5.0, 30.0);
  Job job;
  job.name = "random" + std::to_string(n);
  for (std::size_t i = 0; i < n; ++i) {
    Task t;
    t.id = std::to_string(i + 1);
    t.human = {true, cost(rng), time(rng)};
    t.robot = {rng() % 4 != 0, cost(rng), time(rng)};
    t.area = std::to_string(1 + rng() % 3);
    job.tasks.push_back(t);
  }
  // Sparse precedences (about 1.5 predecessors per task), as in assembly jobs.
  for (std::size_t j = 1; j < n; ++j)
    for (int k = 0; k < 2; ++k)
      if (rng() % 4 != 0) job.precedences.emplace_back(rng() % j, j);
  std::sort(job.precedences.begin(), job.precedences.end());
  job.precedences.erase(std::unique(job.precedences.begin(), job.precedences.end()), job.precedences.end());
  return job;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string jobs_dir = argc > 1 ? argv[1] : ROSSINI_JOBS_DIR;
  const TaskAssigner assigner;
  std::printf("\n## Task assignment (MILP 2.3, GLPK, the default: optimum over every level count), %s\n\n",
              "ms per assignment (L = the chain, the lower bound, the search over more levels: 0.5 s at most)");
  std::printf(
      "| job | tasks | levels of the result | levels searched | status | median [ms] | p90 [ms] | max [ms] "
      "|\n|---|---|---|---|---|---|---|---|\n");
  for (const char* name : {"j1", "j2", "lab", "datalogic", "whirlpool", "schindler", "ima"}) {
    const Job job = loadJob(jobs_dir + "/" + name + ".yaml");
    std::vector<double> ms;
    Assignment a;
    for (int k = 0; k < 30; ++k) {
      a = assigner.assign(job);
      ms.push_back(a.solve_ms);
    }
    const Stats s = stats(ms);
    std::printf("| %s | %zu | %zu | %zu | %s | %.2f | %.2f | %.2f |\n", name, job.tasks.size(), a.level_count,
                a.levels_searched, toString(a.status), s.median, s.p90, s.max);
  }
  std::mt19937 rng(2022);
  for (std::size_t n : {10, 20, 30}) {
    std::vector<double> ms;
    std::size_t levels = 0, searched = 0, optimal = 0;
    const int samples = 10;
    for (int k = 0; k < samples; ++k) {
      const Job job = randomDag(n, rng);
      TaskAssigner::Options o;
      o.time_limit = 10.0;
      const Assignment a = assigner.assign(job, o);
      ms.push_back(a.solve_ms);
      levels = std::max(levels, a.level_count);
      searched = std::max(searched, a.levels_searched);
      optimal += a.status == Assignment::Status::Optimal;
    }
    const Stats s = stats(ms);
    std::printf("| random DAG (%d samples) | %zu | <= %zu | <= %zu | %zu/%d optimal | %.2f | %.2f | %.2f |\n", samples,
                n, levels, searched, optimal, samples, s.median, s.p90, s.max);
  }

  std::printf("\n## Rescheduling decision (DynamicScheduler::step, penalty variant, eq. 4.2 over all open tasks)\n\n");
  std::printf("| job | tasks | median [us] | p90 [us] | max [us] |\n|---|---|---|---|---|\n");
  auto decision = [&](const Job& job, const std::string& label) {
    const Assignment a = assigner.assign(job);
    std::vector<double> us;
    for (int k = 0; k < 200; ++k) {
      DynamicScheduler s(job, a, SchedulerVariant::Penalty);
      s.step(0.0);
      s.robotFinished(true, 10.0);  // the robot is free: a full Gamma_R evaluation follows
      const auto t0 = Clock::now();
      s.step(10.0);
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    const Stats st = stats(us);
    std::printf("| %s | %zu | %.1f | %.1f | %.1f |\n", label.c_str(), job.tasks.size(), st.median, st.p90, st.max);
  };
  decision(loadJob(jobs_dir + "/lab.yaml"), "lab");
  for (std::size_t n : {10, 20, 30}) decision(randomDag(n, rng), "random DAG");

  std::printf("\n## Resilient AND/OR scheduler (chapter 5): one scheduling step (Alg. 7 lines 8-16)\n\n");
  std::printf(
      "| graph | tasks | OR nodes | load + equivalences [ms] | step median [us] | step p90 [us] | step max [us] |\n"
      "|---|---|---|---|---|---|---|\n");
  for (int n : {20, 100, 500}) {
    const auto t0 = Clock::now();
    const AndOrGraph g = randomAndOrGraph(7 + static_cast<unsigned>(n), n);
    const double load_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    int ors = 0;
    for (const auto& t : g.tasks()) ors += t.precedence.alternatives.size() > 1;
    std::vector<double> us;
    AndOrScheduler s(g, {{"operator", ActorKind::Human, 2}, {"robot", ActorKind::Robot, 0}});
    for (int guard = 0; guard < 10 * n && !s.finished(); ++guard) {
      const auto a = Clock::now();
      const auto assigned = s.step();
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
      for (const auto& x : assigned) s.taskResult(x.task, AndOrScheduler::Result::Executed);
    }
    const Stats st = stats(us);
    std::printf("| random well-formed | %zu | %d | %.1f | %.1f | %.1f | %.1f |\n", g.tasks().size(), ors, load_ms,
                st.median, st.p90, st.max);
  }
  return 0;
}
