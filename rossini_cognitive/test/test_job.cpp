// Job files: the thesis' jobs load with the documented precedence readings; bad files are refused with
// an error naming the file, the key and the reason.
#include "rossini_cognitive/job.h"

#include "rossini_core/yaml_field.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using rossini_cognitive::loadJob;
using rossini_core::DescriptionError;
namespace fs = std::filesystem;

namespace {

const std::string kJobs = ROSSINI_JOBS_DIR;

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("rossini_job_" + std::to_string(::getpid()) + "_" + name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

const char* kHeader = "job: {name: t}\nmetrics:\n  - {name: weight, type: summed, max: 10}\ntasks:\n";

DescriptionError errorOf(const std::string& tasks) {
  const std::string path = writeTemp("bad", std::string(kHeader) + tasks);
  try {
    loadJob(path);
  } catch (const DescriptionError& e) {
    EXPECT_EQ(e.file(), path);
    return e;
  }
  ADD_FAILURE() << "loaded:\n" << tasks;
  return DescriptionError(path, "", "");
}

}  // namespace

TEST(JobFiles, ThesisJobsLoadWithTheirPrecedenceReadings) {
  const auto j1 = loadJob(kJobs + "/j1.yaml");
  EXPECT_EQ(j1.tasks.size(), 9u);
  EXPECT_EQ(j1.longestChain(), 2u);
  // Table 2.2 lists successors: T3 and T4 come before T1 and T2.
  EXPECT_EQ(j1.successors(j1.taskIndex("3")).size(), 2u);
  EXPECT_EQ(j1.predecessors(j1.taskIndex("1")).size(), 2u);
  EXPECT_FALSE(j1.tasks[j1.taskIndex("7")].robot.capable);
  EXPECT_DOUBLE_EQ(j1.maxNominalTime(), 25.0);
  ASSERT_EQ(j1.metrics.size(), 1u);
  EXPECT_EQ(j1.metrics[0].type, rossini_cognitive::Metric::Type::Average);

  const auto lab = loadJob(kJobs + "/lab.yaml");
  EXPECT_EQ(lab.predecessors(lab.taskIndex("4")).size(), 2u);  // T6, T7 before T4, T5
  const auto datalogic = loadJob(kJobs + "/datalogic.yaml");
  EXPECT_EQ(datalogic.predecessors(datalogic.taskIndex("8")).size(), 4u);  // Table 4.5 read as predecessors
  const auto whirlpool = loadJob(kJobs + "/whirlpool.yaml");
  EXPECT_EQ(whirlpool.longestChain(), 6u);                           // rows 5 and 6 read as "4" and "5": a chain 1..6
  EXPECT_EQ(loadJob(kJobs + "/schindler.yaml").longestChain(), 7u);  // 1-2-3-4-5-6-8
  EXPECT_EQ(loadJob(kJobs + "/ima.yaml").longestChain(), 3u);
  EXPECT_EQ(loadJob(kJobs + "/j2.yaml").tasks.size(), 6u);
}

TEST(JobFiles, ValidationErrorsNameTaskAndField) {
  const std::string ok = "  - {id: 1, robot: {cost: 1, time: 2}, human: {cost: 1, time: 2}}\n";
  struct Case {
    std::string tasks, key, reason;
  };
  const std::vector<Case> cases = {
      {ok + "  - {id: 2, robot: {cost: 1, time: 2}, human: {cost: 1, time: 2}, successors: [7]}\n",
       "tasks[1].successors", "unknown task id '7'"},
      {ok + "  - {id: 2, robot: {cost: 1, time: 2}, human: {cost: 1}}\n", "tasks[1].human", "needs a nominal time"},
      {ok + "  - {id: 2, robot: {cost: -1, time: 2}, human: {cost: 1, time: 2}}\n", "tasks[1].robot.cost",
       "must be > 0"},
      {ok + "  - {id: 2, robot: {cost: 1, time: 2}, human: {cost: 1, time: 2}, quality: {noise: 1}}\n",
       "tasks[1].quality.noise", "is not a metric"},
      {ok + "  - {id: 1, robot: {cost: 1, time: 2}, human: {cost: 1, time: 2}}\n", "tasks[1].id", "duplicate task id"},
      {ok + "  - {id: 2, robot: {cost: 1, capable: false}, human: {cost: 1, capable: false}}\n", "tasks[1]",
       "neither agent"},
      {ok + "  - {id: 2, robot: {cost: 1, time: 2}, human: {cost: 1, time: 2}, predecessors: [2]}\n",
       "tasks[1].predecessors", "names itself"},
      {ok + "  - {id: 2, robot: {cost: 1, time: 2}, human: {cost: 1, time: 2}, colour: red}\n", "tasks[1].colour",
       "unknown key"},
      {ok + "  - {id: 2, robot: {cost: 1, time: .nan}, human: {cost: 1, time: 2}}\n", "tasks[1].robot.time",
       "must be finite"},
  };
  for (const auto& c : cases) {
    const auto e = errorOf(c.tasks);
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.reason().find(c.reason), std::string::npos) << e.what();
  }
}

TEST(JobFiles, CyclesAreRefusedNamingTheCycle) {
  const auto e = errorOf(
      "  - {id: a, robot: {cost: 1, time: 2}, human: {cost: 1, time: 2}, successors: [b]}\n"
      "  - {id: b, robot: {cost: 1, time: 2}, human: {cost: 1, time: 2}, successors: [c]}\n"
      "  - {id: c, robot: {cost: 1, time: 2}, human: {cost: 1, time: 2}, successors: [a]}\n");
  EXPECT_NE(e.reason().find("cycle: a -> b -> c -> a"), std::string::npos) << e.what();
}

TEST(JobFiles, UpdateShiftStateImplementsEq22WithRealTimes) {
  // Section 2.7: after J1 the human did T5 in 15 s, the real cycle time was 79 s: K_1,av = 15 * 9 / 79 = 1.7.
  const auto j1 = loadJob(kJobs + "/j1.yaml");
  const auto next = rossini_cognitive::updateShiftState(j1, {{"7", 25}, {"8", 26}, {"5", 15}, {"9", 24}}, 79.0);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_NEAR(next[0].K0, 15.0 * 9.0 / 79.0, 1e-12);
  EXPECT_NEAR(next[0].K0, 1.7, 0.01);
  EXPECT_DOUBLE_EQ(next[0].t_e, 79.0);
  EXPECT_DOUBLE_EQ(next[0].t_m, 79.0);
}
