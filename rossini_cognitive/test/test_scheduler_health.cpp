// The schedulers' diagnostics (scheduler_health.h): what is an error (no execution layer, a stopped shift), what a
// warning (the operator's HumanState missing, stale or invalid; no clock), and what is fine.
#include "rossini_cognitive/scheduler_health.h"

#include <gtest/gtest.h>

#include <algorithm>

using rossini_cognitive::SchedulerHealth;
using rossini_cognitive::SchedulerStatusInputs;
using Level = SchedulerHealth::Level;

namespace {

SchedulerStatusInputs running() {
  SchedulerStatusInputs s;
  s.scheduler = "penalty";
  s.jobs = 2;
  s.job = "j1";
  s.execution_connected = true;
  s.robot_task = "3";
  s.human_task = "5";
  s.human_state_age = 0.05;
  s.human_state_valid = true;
  s.human_state_timeout = 1.0;
  s.job_time = 12.5;
  return s;
}

std::string value(const SchedulerHealth& h, const std::string& key) {
  const auto it = std::find_if(h.values.begin(), h.values.end(), [&](const auto& kv) { return kv.first == key; });
  return it == h.values.end() ? "(missing)" : it->second;
}

TEST(SchedulerHealth, ARunningJobIsOkAndNamesTheTasks) {
  const SchedulerHealth h = rossini_cognitive::schedulerHealth(running());
  EXPECT_EQ(h.level, Level::Ok) << h.message;
  EXPECT_EQ(h.message, "job 'j1': robot on task 3, human on task 5");
  EXPECT_EQ(value(h, "job of shift"), "1 of 2");
  EXPECT_EQ(value(h, "execution layer"), "connected");
  EXPECT_EQ(value(h, "job time [s]"), "12.50");
}

TEST(SchedulerHealth, WithoutTheExecutionLayerItIsAnError) {
  SchedulerStatusInputs s = running();
  s.execution_connected = false;
  const SchedulerHealth h = rossini_cognitive::schedulerHealth(s);
  EXPECT_EQ(h.level, Level::Error);
  EXPECT_NE(h.message.find("ExecuteTask action server is not connected"), std::string::npos) << h.message;
  EXPECT_NE(h.message.find("robot task 3 in flight"), std::string::npos) << h.message;
  s.job.clear();  // before the first job: still an error, the shift cannot start
  s.robot_task.reset();
  EXPECT_EQ(rossini_cognitive::schedulerHealth(s).level, Level::Error);
}

TEST(SchedulerHealth, TheOperatorsStateMissingStaleOrInvalidIsAWarning) {
  SchedulerStatusInputs s = running();
  s.human_state_age.reset();
  EXPECT_EQ(rossini_cognitive::schedulerHealth(s).level, Level::Warn);
  EXPECT_NE(rossini_cognitive::schedulerHealth(s).message.find("no HumanState"), std::string::npos);
  s.human_state_age = 1.5;
  EXPECT_EQ(rossini_cognitive::schedulerHealth(s).level, Level::Warn);
  EXPECT_NE(rossini_cognitive::schedulerHealth(s).message.find("stale (1.50 s > 1.00 s)"), std::string::npos);
  s.human_state_age = 0.1;
  s.human_state_valid = false;
  EXPECT_NE(rossini_cognitive::schedulerHealth(s).message.find("invalid"), std::string::npos);
  EXPECT_EQ(rossini_cognitive::schedulerHealth(s).level, Level::Warn);
}

TEST(SchedulerHealth, AStoppedShiftIsAnErrorAndAFinishedOneIsOk) {
  SchedulerStatusInputs s = running();
  s.shift_over = true;
  s.stopped = "job 'j1' cannot be assigned (infeasible)";
  EXPECT_EQ(rossini_cognitive::schedulerHealth(s).level, Level::Error);
  EXPECT_EQ(rossini_cognitive::schedulerHealth(s).message, "shift stopped: job 'j1' cannot be assigned (infeasible)");
  s.stopped.clear();
  s.execution_connected = false;  // after the shift the execution layer may go
  const SchedulerHealth h = rossini_cognitive::schedulerHealth(s);
  EXPECT_EQ(h.level, Level::Ok) << h.message;
  EXPECT_EQ(h.message, "shift over (2 jobs)");
}

// The AND/OR scheduler reads no HumanState (only the operator's DONE), and an AND/OR job can go on without its robot
// (actor removed): then neither the operator's state nor the execution layer is judged.
TEST(SchedulerHealth, AnAndOrSchedulerIsJudgedOnlyOnWhatItUses) {
  SchedulerStatusInputs s = running();
  s.scheduler = "and_or";
  s.reads_human_state = false;
  s.human_state_age.reset();
  SchedulerHealth h = rossini_cognitive::schedulerHealth(s);
  EXPECT_EQ(h.level, Level::Ok) << h.message;
  EXPECT_EQ(value(h, "human state age [s]"), "(missing)");
  s.execution_connected = false;
  EXPECT_EQ(rossini_cognitive::schedulerHealth(s).level, Level::Error) << "with its robot it needs the execution layer";
  s.robot_present = false;
  s.robot_task.reset();
  h = rossini_cognitive::schedulerHealth(s);
  EXPECT_EQ(h.level, Level::Ok) << h.message;
  EXPECT_EQ(value(h, "execution layer"), "not needed (no robot)");
  EXPECT_EQ(h.message, "job 'j1': robot idle, human on task 5");
}

}  // namespace
