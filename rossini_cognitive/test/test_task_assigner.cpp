// The task assignment MILP (2.3): the thesis' schedules, optimality by enumeration, job-quality bounds,
// infeasibility diagnosis and the `assign` command line.
#include "rossini_cognitive/task_assigner.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

using rossini_cognitive::Agent;
using rossini_cognitive::Assignment;
using rossini_cognitive::Job;
using rossini_cognitive::TaskAssigner;

namespace {

const std::string kJobs = ROSSINI_JOBS_DIR;

std::set<std::string> tasksOf(const Assignment& a, Agent agent) {
  std::set<std::string> out;
  for (const auto& l : a.levels)
    for (const auto& t : agent == Agent::Human ? l.human : l.robot) out.insert(t);
  return out;
}

void expectPrecedencesHold(const Job& job, const Assignment& a) {
  for (const auto& [i, j] : job.precedences)
    EXPECT_LT(a.placement(job.tasks[i].id).second, a.placement(job.tasks[j].id).second)
        << job.tasks[i].id << " -> " << job.tasks[j].id;
}

/// Brute force over every (agent, level) placement: the optimum of (2.3).
double enumerateOptimum(const Job& job, std::size_t levels) {
  const std::size_t n = job.tasks.size(), options = 2 * levels;
  std::vector<std::size_t> code(n, 0);
  double best = std::numeric_limits<double>::infinity();
  for (;;) {
    std::vector<std::pair<Agent, std::size_t>> placement(n);
    for (std::size_t i = 0; i < n; ++i) placement[i] = {code[i] % 2 ? Agent::Robot : Agent::Human, code[i] / 2};
    double g;
    if (TaskAssigner::evaluate(job, placement, levels, &g, nullptr)) best = std::min(best, g);
    std::size_t k = 0;
    while (k < n && ++code[k] == options) code[k++] = 0;
    if (k == n) break;
  }
  return best;
}

/// n random tasks (costs 0.1-1, times 5-30 s) and an edge i -> j (i < j) with probability 1 / edge_one_in. A
/// third of the tasks only one agent can do: such tasks make layouts with more levels pay (a human task before
/// a robot task, twice, is a pipeline of three levels, not two).
void addRandomTasks(Job& job, std::size_t n, unsigned edge_one_in, std::mt19937& rng) {
  std::uniform_real_distribution<double> cost(0.1, 1.0), time(5.0, 30.0);
  for (std::size_t i = 0; i < n; ++i) {
    rossini_cognitive::Task t;
    t.id = std::to_string(i + 1);
    const unsigned kind = rng() % 6;
    t.human = {kind != 0, cost(rng), time(rng)};
    t.robot = {kind != 1, cost(rng), time(rng)};
    if (!t.human.capable) t.human.time = 0.0;
    if (!t.robot.capable) t.robot.time = 0.0;
    job.tasks.push_back(t);
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (rng() % edge_one_in == 0) job.precedences.emplace_back(i, j);
}

/// The default (levels = 0) against the brute force over every placement with up to N levels (every level
/// count): its objective, precedences and levels. Returns whether more levels than the chain are cheaper.
bool expectOptimumOverLevelCounts(const Job& job) {
  const Assignment a = TaskAssigner().assign(job);
  EXPECT_EQ(a.status, Assignment::Status::Optimal) << job.name << ": " << a.message;
  if (!a.ok()) return false;
  const double best = enumerateOptimum(job, job.tasks.size());
  EXPECT_NEAR(a.objective, best, 1e-6) << job.name;
  expectPrecedencesHold(job, a);
  EXPECT_EQ(a.levels.size(), a.level_count);
  for (const auto& l : a.levels) EXPECT_FALSE(l.human.empty() && l.robot.empty()) << job.name << ": an empty level";
  if (best >= enumerateOptimum(job, job.longestChain()) - 1e-9) return false;
  EXPECT_GT(a.level_count, job.longestChain()) << job.name;
  EXPECT_NE(a.message.find("more levels than the longest chain"), std::string::npos) << a.message;
  return true;
}

std::string run(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int rc = pclose(p);
  *status = WEXITSTATUS(rc);
  return out;
}

}  // namespace

TEST(TaskAssigner, J1OfTable22) {
  const Job job = rossini_cognitive::loadJob(kJobs + "/j1.yaml");
  const Assignment a = TaskAssigner().assign(job);
  ASSERT_EQ(a.status, Assignment::Status::Optimal) << a.message;
  // Human: 7, 8, 9 and one of the identical weights; robot: 1, 2, 3, 4 and the other (thesis: H {5,7,8,9}).
  const auto h = tasksOf(a, Agent::Human), r = tasksOf(a, Agent::Robot);
  EXPECT_TRUE(h.count("7") && h.count("8") && h.count("9"));
  EXPECT_TRUE(r.count("1") && r.count("2") && r.count("3") && r.count("4"));
  EXPECT_EQ(h.count("5") + h.count("6"), 1u);
  EXPECT_EQ(r.count("5") + r.count("6"), 1u);
  EXPECT_NEAR(a.objective, 6.3, 1e-6);
  EXPECT_NEAR(a.cycle_time, 85.0, 1e-6);
  EXPECT_EQ(a.levels.size(), 2u);
  expectPrecedencesHold(job, a);
  ASSERT_EQ(a.job_quality.size(), 1u);
  EXPECT_LE(a.job_quality[0], 1.1 + 1e-9);
}

TEST(TaskAssigner, LabJobOfTable42) {
  const Job job = rossini_cognitive::loadJob(kJobs + "/lab.yaml");
  const Assignment a = TaskAssigner().assign(job);
  ASSERT_TRUE(a.ok()) << a.message;
  // Thesis: S_H = {[2, 3, 8], [1]}, S_R = {[6, 7, 9], [4, 5]}; T1-T3 and T8/T9 are interchangeable.
  const auto h = tasksOf(a, Agent::Human), r = tasksOf(a, Agent::Robot);
  EXPECT_TRUE(h.count("1") && h.count("2") && h.count("3"));
  EXPECT_TRUE(r.count("4") && r.count("5") && r.count("6") && r.count("7"));
  EXPECT_EQ(h.count("8") + h.count("9"), 1u);
  EXPECT_EQ(a.placement("6").second, 0u);
  EXPECT_EQ(a.placement("4").second, 1u);
  EXPECT_NEAR(a.objective, 2.9 + 85.0 / 25.0, 1e-6);
  EXPECT_NEAR(enumerateOptimum(job, 2), a.objective, 1e-6);
}

TEST(TaskAssigner, DatalogicWhirlpoolSchindlerIma) {
  const TaskAssigner assigner;
  {
    const Job job = rossini_cognitive::loadJob(kJobs + "/datalogic.yaml");
    const Assignment a = assigner.assign(job);
    ASSERT_TRUE(a.ok()) << a.message;
    // Thesis: S_H = {[1, 2], [5, 6]}, S_R = {[3, 4], [7, 8]}: two juices each per box.
    ASSERT_EQ(a.levels.size(), 2u);
    for (const auto& l : a.levels) {
      EXPECT_EQ(l.human.size(), 2u);
      EXPECT_EQ(l.robot.size(), 2u);
    }
    expectPrecedencesHold(job, a);
    EXPECT_NEAR(a.cycle_time, 60.0, 1e-6);
  }
  auto expectAgents = [&](const std::string& file, std::set<std::string> human, std::set<std::string> robot) {
    const Job job = rossini_cognitive::loadJob(kJobs + "/" + file);
    const Assignment a = assigner.assign(job);
    ASSERT_TRUE(a.ok()) << file << ": " << a.message;
    EXPECT_EQ(tasksOf(a, Agent::Human), human) << file;
    EXPECT_EQ(tasksOf(a, Agent::Robot), robot) << file;
    expectPrecedencesHold(job, a);
  };
  expectAgents("whirlpool.yaml", {"5"}, {"1", "2", "3", "4", "6"});
  expectAgents("schindler.yaml", {"1", "7", "8"}, {"2", "3", "4", "5", "6"});
  expectAgents("ima.yaml", {"1", "3"}, {"2"});
}

TEST(TaskAssigner, OptimalAgainstEnumerationOnRandomSmallJobs) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> cost(0.1, 1.0), time(5.0, 30.0);
  const TaskAssigner assigner;
  for (int trial = 0; trial < 12; ++trial) {
    Job job;
    job.name = "random" + std::to_string(trial);
    const std::size_t n = 5;
    for (std::size_t i = 0; i < n; ++i) {
      rossini_cognitive::Task t;
      t.id = std::to_string(i + 1);
      t.human = {true, cost(rng), time(rng)};
      t.robot = {rng() % 5 != 0, cost(rng), time(rng)};
      if (!t.robot.capable) t.robot.time = 0.0;
      job.tasks.push_back(t);
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (rng() % 4 == 0) job.precedences.emplace_back(i, j);
    if (trial % 3 == 0) {  // a summed and an average metric
      job.metrics = {{"lift", rossini_cognitive::Metric::Type::Summed, 2.0},
                     {"noise", rossini_cognitive::Metric::Type::Average, 0.5}};
      job.shift.assign(2, {});
      for (auto& t : job.tasks) t.quality_weights = {double(rng() % 2), double(rng() % 3) * 0.5};
    } else {
      for (auto& t : job.tasks) t.quality_weights.clear();
    }
    const std::size_t levels = std::max<std::size_t>(job.longestChain(), 2);
    TaskAssigner::Options o;
    o.levels = levels;
    const Assignment a = assigner.assign(job, o);
    const double best = enumerateOptimum(job, levels);
    if (std::isinf(best)) {
      EXPECT_EQ(a.status, Assignment::Status::Infeasible) << job.name;
    } else {
      ASSERT_EQ(a.status, Assignment::Status::Optimal) << job.name << ": " << a.message;
      EXPECT_NEAR(a.objective, best, 1e-6) << job.name;
      expectPrecedencesHold(job, a);
    }
  }
}

TEST(TaskAssigner, APipelineNeedsMoreLevelsThanItsLongestChain) {
  // Human-only A before robot-only B, human-only C before robot-only D, 10 s each. With the chain's two levels
  // the human does A and C in level 1 and the robot B and D in level 2: sum c_l = 20 + 20 s. Three levels
  // pipeline them, A | C with B | D: 10 + 10 + 10 s.
  Job job;
  job.name = "pipeline";
  for (const char* id : {"A", "B", "C", "D"}) {
    rossini_cognitive::Task t;
    t.id = id;
    const bool human = t.id == "A" || t.id == "C";
    t.human = {human, 0.1, human ? 10.0 : 0.0};
    t.robot = {!human, 0.1, human ? 0.0 : 10.0};
    job.tasks.push_back(t);
  }
  job.precedences = {{0, 1}, {2, 3}};
  ASSERT_EQ(job.longestChain(), 2u);
  TaskAssigner::Options two;
  two.levels = 2;
  const Assignment fixed = TaskAssigner().assign(job, two);
  ASSERT_TRUE(fixed.ok()) << fixed.message;
  EXPECT_NEAR(fixed.cycle_time, 40.0, 1e-6);
  const Assignment best = TaskAssigner().assign(job);
  ASSERT_EQ(best.status, Assignment::Status::Optimal) << best.message;
  EXPECT_EQ(best.level_count, 3u);
  EXPECT_NEAR(best.cycle_time, 30.0, 1e-6);
  EXPECT_NEAR(best.objective, enumerateOptimum(job, 4), 1e-6);
  EXPECT_LT(best.objective, fixed.objective - 0.1);
  EXPECT_NE(best.message.find("more levels than the longest chain (2)"), std::string::npos) << best.message;
  expectPrecedencesHold(job, best);
}

TEST(TaskAssigner, DefaultLevelCountIsTheOptimumOverEveryLevelCount) {
  // Random 4-6-task jobs: the default (levels = 0) against a brute force over every placement with up to N
  // levels (which covers every level count). Some jobs are cheaper with more levels than the longest chain;
  // the test needs at least one of them, or it would not show what it is for (the test below has one by hand).
  std::mt19937 rng(11);
  int more_levels_cheaper = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Job job;
    job.name = "random" + std::to_string(trial);
    const std::size_t n = trial % 10 == 9 ? 6 : 4 + static_cast<std::size_t>(trial % 2);
    addRandomTasks(job, n, 3, rng);
    more_levels_cheaper += expectOptimumOverLevelCounts(job);
  }
  EXPECT_GE(more_levels_cheaper, 1);
  std::printf("[ task_assigner ] %d of 40 random jobs are cheaper with more levels than their longest chain\n",
              more_levels_cheaper);
}

TEST(TaskAssigner, InterchangeableTasksKeepTheOptimumOverEveryLevelCount) {
  // Random 4-task jobs as in the test above, each with a copy of one task (same data, same predecessors and
  // successors: every model of the assigner orders the two), against the brute force over
  // every placement with up to N levels. Some must need the search (cheaper with more levels than the chain),
  // or the ordering of identical tasks in it would go untested.
  std::mt19937 rng(5);
  int more_levels_cheaper = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Job job;
    job.name = "copies" + std::to_string(trial);
    const std::size_t n = 4;
    addRandomTasks(job, n, 2, rng);
    const std::size_t original = rng() % n;
    rossini_cognitive::Task copy = job.tasks[original];
    copy.id = "copy of " + copy.id;
    job.tasks.push_back(copy);
    const auto edges = job.precedences;
    for (const auto& [i, j] : edges) {
      if (i == original) job.precedences.emplace_back(n, j);
      if (j == original) job.precedences.emplace_back(i, n);
    }

    more_levels_cheaper += expectOptimumOverLevelCounts(job);
  }
  EXPECT_GE(more_levels_cheaper, 1);
  std::printf("[ task_assigner ] %d of 60 jobs with a copied task are cheaper with more levels than their chain\n",
              more_levels_cheaper);
}

TEST(TaskAssigner, InterchangeableTasksHaveTheSameDataAndPrecedences) {
  using Classes = std::vector<std::vector<std::size_t>>;
  EXPECT_EQ(rossini_cognitive::interchangeableTasks(rossini_cognitive::loadJob(kJobs + "/j2.yaml")),
            (Classes{{0, 1}, {2, 3}, {4, 5}}));
  EXPECT_EQ(rossini_cognitive::interchangeableTasks(rossini_cognitive::loadJob(kJobs + "/datalogic.yaml")),
            (Classes{{0, 1, 2, 3}, {4, 5, 6, 7}}));
  // J1: 1 and 2 (successors of 3 and 4), 3 and 4, 5 and 6, the human-only 7, 8 and 9.
  EXPECT_EQ(rossini_cognitive::interchangeableTasks(rossini_cognitive::loadJob(kJobs + "/j1.yaml")),
            (Classes{{0, 1}, {2, 3}, {4, 5}, {6, 7, 8}}));
  // Same data; A before C, B free, D a successor of A and of B: no two have the same predecessors and
  // successors. E differs from C in one time only, F in its quality weight.
  Job job;
  job.name = "twins";
  job.metrics = {{"weight", rossini_cognitive::Metric::Type::Summed, 100.0}};
  job.shift = {{}};
  for (const char* id : {"A", "B", "C", "D", "E", "F"}) {
    rossini_cognitive::Task t;
    t.id = id;
    t.human = {true, 0.1, 10.0};
    t.robot = {true, 0.2, 12.0};
    t.quality_weights = {1.0};
    job.tasks.push_back(t);
  }
  job.tasks[4].robot.time = 12.5;
  job.tasks[5].quality_weights = {2.0};
  job.precedences = {{0, 2}, {0, 3}, {1, 3}, {0, 4}, {0, 5}};
  EXPECT_EQ(rossini_cognitive::interchangeableTasks(job), (Classes{{0}, {1}, {2}, {3}, {4}, {5}}));
  job.tasks[4].robot.time = 12.0;  // now E is C's copy
  EXPECT_EQ(rossini_cognitive::interchangeableTasks(job), (Classes{{0}, {1}, {2, 4}, {3}, {5}}));
}

TEST(TaskAssigner, LinkedEdgesBoundTheLevelCount) {
  // J2 (3, 4 before 1, 2) and Datalogic (1-4 before 5-8): every target of an edge follows every source, so no
  // two edges can link and the chain's 2 levels are enough (the count of tasks with a successor allows 3 and 5).
  for (const char* name : {"j2.yaml", "datalogic.yaml"}) {
    const Assignment a = TaskAssigner().assign(rossini_cognitive::loadJob(kJobs + "/" + name));
    ASSERT_EQ(a.status, Assignment::Status::Optimal) << name << ": " << a.message;
    EXPECT_EQ(a.levels_searched, 2u) << name;
  }
  // The pipeline A -> B, C -> D: B and C may share a level, so A -> B, C -> D link: up to 3 levels.
  Job job;
  job.name = "pipeline";
  for (const char* id : {"A", "B", "C", "D"}) {
    rossini_cognitive::Task t;
    t.id = id;
    t.human = {true, 0.1, 10.0};
    t.robot = {true, 0.1, 10.0};
    job.tasks.push_back(t);
  }
  job.precedences = {{0, 1}, {2, 3}};
  EXPECT_EQ(TaskAssigner().assign(job).levels_searched, 3u);
}

TEST(TaskAssigner, J2AfterJ1RespectsTheAverageWeightBound) {
  // Section 2.7: after J1 (human did T5 in 15 s, c = 79 s) K_1,0 = 1.7; J2 must keep K_1,av <= 1.1, so the
  // human gets no weight task.
  Job j1 = rossini_cognitive::loadJob(kJobs + "/j1.yaml");
  Job j2 = rossini_cognitive::loadJob(kJobs + "/j2.yaml");
  j2.shift = rossini_cognitive::updateShiftState(j1, {{"7", 25}, {"8", 25}, {"5", 15}, {"9", 14}}, 79.0);
  const Assignment a = TaskAssigner().assign(j2);
  ASSERT_TRUE(a.ok()) << a.message;
  const auto h = tasksOf(a, Agent::Human), r = tasksOf(a, Agent::Robot);
  EXPECT_FALSE(h.count("5") || h.count("6"));
  EXPECT_LE(a.job_quality[0], 1.1 + 1e-9);
  // Thesis: S_H = {[3], [1, 2]}, S_R = {[4], [5, 6]} (T3/T4 are interchangeable).
  EXPECT_TRUE(h.count("1") && h.count("2") && r.count("5") && r.count("6"));
  EXPECT_EQ(h.count("3") + h.count("4"), 1u);
  EXPECT_NEAR(a.cycle_time, 65.0, 1e-6);
  EXPECT_NEAR(enumerateOptimum(j2, 2), a.objective, 1e-6);
}

TEST(TaskAssigner, AverageBoundIsMetThroughAPause) {
  // One heavy task only the human can do (10 s, k = 9) and a bound of 1.1: eq. 2.2 needs c >= 90 / 1.1,
  // far above the busy time, so the assignment schedules a pause.
  Job job;
  job.name = "pause";
  job.metrics = {{"weight", rossini_cognitive::Metric::Type::Average, 1.1}};
  job.shift.assign(1, {});
  job.tasks.push_back({"heavy", "", {true, 0.5, 10.0}, {false, 1000, 0.0}, {9.0}, ""});
  job.tasks.push_back({"light", "", {true, 0.5, 10.0}, {true, 0.1, 12.0}, {0.0}, ""});
  const Assignment a = TaskAssigner().assign(job);
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_NEAR(a.cycle_time, 90.0 / 1.1, 1e-6);
  double busy = 0.0;
  for (const auto& l : a.levels) busy += std::max(l.human_busy, l.robot_busy);
  EXPECT_LT(busy, a.cycle_time - 50.0);
  EXPECT_NEAR(a.job_quality[0], 1.1, 1e-9);
}

TEST(TaskAssigner, InfeasibilityNamesTheConstraintFamily) {
  Job job = rossini_cognitive::loadJob(kJobs + "/j1.yaml");
  TaskAssigner::Options one_level;
  one_level.levels = 1;
  Assignment a = TaskAssigner().assign(job, one_level);
  EXPECT_EQ(a.status, Assignment::Status::Infeasible);
  EXPECT_NE(a.message.find("precedence"), std::string::npos) << a.message;
  // A summed bound no assignment can meet: T7-T9 are human-only and weigh 1 each, the bound is 2.
  job.metrics.push_back({"strain", rossini_cognitive::Metric::Type::Summed, 2.0});
  job.shift.push_back({});
  for (auto& t : job.tasks) t.quality_weights.push_back(t.robot.capable ? 0.0 : 1.0);
  a = TaskAssigner().assign(job);
  EXPECT_EQ(a.status, Assignment::Status::Infeasible);
  EXPECT_NE(a.message.find("metric 'strain'"), std::string::npos) << a.message;
}

TEST(AssignCli, PrintsYamlAndHonoursLevels) {
  int status = -1;
  std::string out = run(std::string(ASSIGN_EXE) + " " + kJobs + "/j1.yaml", &status);
  ASSERT_EQ(status, 0) << out;
  YAML::Node y = YAML::Load(out);
  EXPECT_EQ(y["status"].as<std::string>(), "optimal");
  EXPECT_NEAR(y["objective"].as<double>(), 6.3, 1e-6);
  EXPECT_NEAR(y["cycle_time"].as<double>(), 85.0, 1e-6);
  EXPECT_EQ(y["levels"].size(), 2u);
  EXPECT_TRUE(y["levels"][0]["human"].IsSequence());
  EXPECT_TRUE(y["job_quality"]["weight"]);
  EXPECT_TRUE(y["solve_ms"]);

  out = run(std::string(ASSIGN_EXE) + " " + kJobs + "/j1.yaml --levels 3", &status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_EQ(YAML::Load(out)["levels"].size(), 3u);

  out = run(std::string(ASSIGN_EXE) + " " + kJobs + "/j1.yaml --levels 1", &status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_EQ(YAML::Load(out)["status"].as<std::string>(), "infeasible");

  out = run(std::string(ASSIGN_EXE) + " /nonexistent/job.yaml", &status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("/nonexistent/job.yaml"), std::string::npos) << out;
  out = run(std::string(ASSIGN_EXE) + " " + kJobs + "/j1.yaml --levels zero", &status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("--levels"), std::string::npos) << out;

  // --shift-state: the state after J1 keeps the weights away from the human in J2.
  const auto shift = std::filesystem::temp_directory_path() / "rossini_shift_after_j1.yaml";
  std::ofstream(shift) << "shift:\n  weight: {K0: 1.709, t_e: 79, t_m: 79}\n";
  out = run(std::string(ASSIGN_EXE) + " " + kJobs + "/j2.yaml --shift-state " + shift.string(), &status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_LE(YAML::Load(out)["job_quality"]["weight"].as<double>(), 1.1 + 1e-9);
}
