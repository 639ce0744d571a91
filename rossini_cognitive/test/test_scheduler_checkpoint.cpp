// The scheduler's checkpoint (issue 21 item 3): a scheduler restored from its YAML at any decision continues
// exactly as one that never stopped; a checkpoint that does not fit the job, or a malformed file, is refused
// naming what is wrong; the file is replaced atomically.
#include "rossini_cognitive/job_simulation.h"
#include "rossini_cognitive/scheduler_checkpoint.h"

#include "rossini_core/yaml_field.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace rossini_cognitive;
using Msg = DynamicScheduler::HumanMessage;

namespace {

const std::string kJobs = ROSSINI_JOBS_DIR;

Job load(const std::string& name) { return loadJob(kJobs + "/" + name + ".yaml"); }

/// Takes the scheduler's snapshot through a checkpoint's YAML text and restores it.
void checkpointAndRestore(DynamicScheduler& s, const Assignment& a) {
  SchedulerCheckpoint c;
  c.run_id = "test";
  c.scheduler = toString(s.variant());
  c.jobs = {s.job().name};
  c.job_start = 12.5;
  c.assignment = a;
  c.schedule = s.snapshot();
  if (s.robotTask()) c.robot_request = "test/1";
  const SchedulerCheckpoint back = checkpointFromYaml(toYaml(c), "checkpoint.yaml");
  ASSERT_TRUE(back.schedule);
  ASSERT_TRUE(back.assignment);
  EXPECT_EQ(back.assignment->levels.size(), a.levels.size());
  EXPECT_EQ(back.assignment->cycle_time, a.cycle_time);
  EXPECT_EQ(back.job_start, 12.5);
  s.restore(*back.schedule);
}

void expectSameRecord(const std::vector<ExecutedTask>& a, const std::vector<ExecutedTask>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("record entry " + std::to_string(i));
    EXPECT_EQ(a[i].task, b[i].task);
    EXPECT_EQ(a[i].agent, b[i].agent);
    EXPECT_EQ(a[i].level, b[i].level);
    EXPECT_EQ(a[i].start, b[i].start);  // exact: doubles are written with 17 digits
    EXPECT_EQ(a[i].end, b[i].end);
    EXPECT_EQ(a[i].success, b[i].success);
    EXPECT_EQ(a[i].detail, b[i].detail);
  }
}

struct Scenario {
  std::string job;
  HumanBehaviour human;
  RobotBehaviour robot;
};

std::vector<Scenario> scenarios() {
  std::vector<Scenario> out;
  Scenario slow{"lab", {}, {}};
  slow.human.slowdown = 1.4;
  out.push_back(slow);
  Scenario failures{"lab", {}, {}};
  failures.robot.fails_in_human_area = true;
  out.push_back(failures);
  Scenario swaps{"j1", {}, {}};
  swaps.human.messages.push_back({20.0, Msg::Delegate, "5"});
  swaps.human.messages.push_back({60.0, Msg::Reassign, "2"});
  out.push_back(swaps);
  Scenario retried{"datalogic", {}, {}};
  retried.human.slowdown = 1.3;
  retried.robot.failures["2"] = 2;
  out.push_back(retried);
  return out;
}

}  // namespace

TEST(SchedulerCheckpoint, ARestoreAtEveryDecisionChangesNothing) {
  int restores = 0;
  for (const Scenario& sc : scenarios()) {
    const Job job = load(sc.job);
    const Assignment a = TaskAssigner().assign(job);
    ASSERT_TRUE(a.ok()) << a.message;
    for (auto v : {SchedulerVariant::Baseline, SchedulerVariant::Rescheduling, SchedulerVariant::Penalty}) {
      SCOPED_TRACE(sc.job + ", " + toString(v));
      const SimulationResult plain = simulateJob(job, a, v, sc.human, sc.robot);
      const SimulationResult restored =
          simulateJob(job, a, v, sc.human, sc.robot, {}, [&](DynamicScheduler& s, double) {
            checkpointAndRestore(s, a);
            ++restores;
          });
      EXPECT_EQ(plain.completed, restored.completed);
      EXPECT_EQ(plain.error, restored.error);
      EXPECT_EQ(plain.makespan, restored.makespan);
      expectSameRecord(plain.record, restored.record);
      ASSERT_EQ(plain.events.size(), restored.events.size());
      for (std::size_t i = 0; i < plain.events.size(); ++i) {
        EXPECT_EQ(plain.events[i].kind, restored.events[i].kind);
        EXPECT_EQ(plain.events[i].tasks, restored.events[i].tasks);
        EXPECT_EQ(plain.events[i].what, restored.events[i].what);
      }
    }
  }
  EXPECT_GT(restores, 100);
}

TEST(SchedulerCheckpoint, AResumedSchedulerLogsItWithItsActiveTasks) {
  const Job job = load("lab");
  const Assignment a = TaskAssigner().assign(job);
  DynamicScheduler s(job, a, SchedulerVariant::Penalty);
  const auto first = s.step(0.0);
  ASSERT_TRUE(first.robot_start);
  ASSERT_TRUE(first.human_start);
  DynamicScheduler fresh(job, a, SchedulerVariant::Penalty);
  fresh.restore(s.snapshot());
  fresh.noteResumed(3.0, "resumed");
  ASSERT_FALSE(fresh.events().empty());
  const SchedulerEvent& e = fresh.events().back();
  EXPECT_EQ(e.kind, SchedulerEvent::Kind::Resumed);
  EXPECT_EQ(e.tasks, (std::vector<std::string>{*first.human_start, *first.robot_start}));
  // The restored scheduler does not start its active tasks again.
  const auto next = fresh.step(3.0);
  EXPECT_FALSE(next.robot_start);
  EXPECT_FALSE(next.human_start);
  fresh.robotFinished(true, 4.0);
  EXPECT_EQ(fresh.record()[1].end, 4.0);
}

TEST(SchedulerCheckpoint, ASnapshotThatDoesNotFitTheJobIsRefusedNamingWhy) {
  const Job job = load("lab");
  const Assignment a = TaskAssigner().assign(job);
  DynamicScheduler s(job, a, SchedulerVariant::Penalty);
  s.step(0.0);
  const SchedulerSnapshot good = s.snapshot();
  auto refusal = [&](const SchedulerSnapshot& bad) -> std::string {
    DynamicScheduler target(job, a, SchedulerVariant::Penalty);
    try {
      target.restore(bad);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(refusal(good), "accepted");
  SchedulerSnapshot unknown = good;
  unknown.levels.back().robot.push_back("42");
  EXPECT_NE(refusal(unknown).find("unknown task '42'"), std::string::npos) << refusal(unknown);
  SchedulerSnapshot twice = good;
  twice.done.insert(twice.levels.back().human.empty() ? twice.levels.back().robot.front()
                                                      : twice.levels.back().human.front());
  EXPECT_NE(refusal(twice).find("is both"), std::string::npos) << refusal(twice);
  SchedulerSnapshot lost = good;
  lost.human_task.reset();
  EXPECT_NE(refusal(lost).find("neither planned, active nor done"), std::string::npos) << refusal(lost);
  SchedulerSnapshot no_record = good;
  no_record.robot_record = 99;
  EXPECT_NE(refusal(no_record).find("no open record entry"), std::string::npos) << refusal(no_record);
  SchedulerSnapshot level = good;
  level.level = level.levels.size() + 1;
  EXPECT_NE(refusal(level).find("level"), std::string::npos) << refusal(level);
}

TEST(SchedulerCheckpoint, AMalformedFileIsRefusedNamingTheKey) {
  const Job job = load("lab");
  const Assignment a = TaskAssigner().assign(job);
  DynamicScheduler s(job, a, SchedulerVariant::Penalty);
  s.step(0.0);
  s.noteResumed(0.0, "resumed");
  SchedulerCheckpoint c;
  c.run_id = "r";
  c.scheduler = "penalty";
  c.jobs = {"lab"};
  c.assignment = a;
  c.schedule = s.snapshot();
  c.robot_request = "r/1";
  const std::string good = toYaml(c);
  EXPECT_NO_THROW(checkpointFromYaml(good, "state.yaml"));
  auto error = [&](const std::string& text) -> std::string {
    try {
      checkpointFromYaml(text, "state.yaml");
    } catch (const rossini_core::DescriptionError& e) {
      return e.what();
    }
    return "accepted";
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
    return t;
  };
  EXPECT_NE(error("run_id: [").find("YAML syntax error"), std::string::npos);
  EXPECT_NE(error("- 1").find("must be a mapping"), std::string::npos);
  const std::string typo = error(replaced("job_index:", "job_idx:"));
  EXPECT_NE(typo.find("job_idx"), std::string::npos) << typo;
  EXPECT_NE(typo.find("state.yaml"), std::string::npos) << typo;
  EXPECT_NE(error(replaced("job_index: 0", "job_index: 3")).find("beyond the shift"), std::string::npos);
  EXPECT_NE(error(replaced("robot_request: r/1", "robot_request: \"\"")).find("robot_request is empty"),
            std::string::npos);
  EXPECT_NE(error(replaced("agent: robot", "agent: dog")).find("got 'dog'"), std::string::npos);
  EXPECT_NE(error(replaced("kind: resumed", "kind: party")).find("unknown event kind"), std::string::npos);
}

TEST(SchedulerCheckpoint, TheFileIsReplacedAtomically) {
  const auto dir = std::filesystem::temp_directory_path() / ("rossini_checkpoint_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string path = (dir / "sub" / "state.yaml").string();
  EXPECT_FALSE(readCheckpoint(path));
  SchedulerCheckpoint c;
  c.run_id = "r1";
  c.scheduler = "baseline";
  c.jobs = {"lab", "lab"};
  c.job_index = 1;
  c.shift = {{0.5, 10.0, 20.0}};
  writeFileAtomically(path, toYaml(c));
  c.run_id = "r2";
  writeFileAtomically(path, toYaml(c));
  const auto back = readCheckpoint(path);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->run_id, "r2");
  EXPECT_EQ(back->job_index, 1u);
  ASSERT_EQ(back->shift.size(), 1u);
  EXPECT_EQ(back->shift[0].t_m, 20.0);
  EXPECT_FALSE(back->schedule);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::create_directories(dir / "blocked.yaml.tmp");  // a directory where the temporary file goes
  try {
    writeFileAtomically((dir / "blocked.yaml").string(), "x: 1\n");
    ADD_FAILURE() << "written through a directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("blocked.yaml.tmp"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}
