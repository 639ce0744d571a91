// The dynamic schedulers against the scenarios of sections 2.7 and 4.3, and properties that must hold
// for every variant on random jobs: each task done once by a capable agent, precedences respected.
#include "rossini_cognitive/job_simulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace rossini_cognitive;
using Msg = DynamicScheduler::HumanMessage;

namespace {

const std::string kJobs = ROSSINI_JOBS_DIR;

Job load(const std::string& name) { return loadJob(kJobs + "/" + name + ".yaml"); }

/// Every job task succeeded exactly once, by a capable agent, after all its predecessors ended.
void expectValidExecution(const Job& job, const SimulationResult& r) {
  ASSERT_TRUE(r.completed) << r.error;
  std::map<std::string, const ExecutedTask*> done;
  for (const auto& e : r.record) {
    if (!e.success || e.task == kHomeTask) continue;
    EXPECT_FALSE(done.count(e.task)) << "task " << e.task << " done twice";
    done[e.task] = &e;
    EXPECT_TRUE(job.tasks[job.taskIndex(e.task)].agent(e.agent).capable) << e.task << " by an incapable agent";
  }
  EXPECT_EQ(done.size(), job.tasks.size());
  for (const auto& [i, j] : job.precedences) {
    const auto& a = job.tasks[i].id;
    const auto& b = job.tasks[j].id;
    if (done.count(a) && done.count(b)) {
      EXPECT_LE(done[a]->end, done[b]->start + 1e-9) << a << " -> " << b;
    }
  }
  // An agent does one thing at a time.
  for (Agent agent : {Agent::Human, Agent::Robot}) {
    std::vector<std::pair<double, double>> spans;
    for (const auto& e : r.record)
      if (e.agent == agent) spans.emplace_back(e.start, e.end);
    std::sort(spans.begin(), spans.end());
    for (std::size_t k = 1; k < spans.size(); ++k) EXPECT_LE(spans[k - 1].second, spans[k].first + 1e-9);
  }
}

std::string agentOf(const SimulationResult& r, const std::string& task) {
  for (const auto& e : r.record)
    if (e.task == task && e.success) return toString(e.agent);
  return "none";
}

}  // namespace

TEST(DynamicScheduler, NominalExecutionMatchesTheAssignment) {
  const Job job = load("j1");
  const Assignment a = TaskAssigner().assign(job);
  for (auto v : {SchedulerVariant::Baseline, SchedulerVariant::Rescheduling, SchedulerVariant::Penalty}) {
    const auto r = simulateJob(job, a, v, {}, {});
    expectValidExecution(job, r);
    EXPECT_NEAR(r.makespan, a.cycle_time, 1e-9) << toString(v);
  }
}

TEST(DynamicScheduler, SlowHumanInTheLabJob) {
  // Section 4.3.1: the human is slow; the baseline waits for each level, the proposed schedulers move work
  // to the robot (thesis: 110 s -> 100 s, KPI 9 %).
  const Job job = load("lab");
  const Assignment a = TaskAssigner().assign(job);
  HumanBehaviour slow;
  slow.slowdown = 1.4;
  const auto base = simulateJob(job, a, SchedulerVariant::Baseline, slow, {});
  const auto resched = simulateJob(job, a, SchedulerVariant::Rescheduling, slow, {});
  const auto penalty = simulateJob(job, a, SchedulerVariant::Penalty, slow, {});
  expectValidExecution(job, base);
  expectValidExecution(job, resched);
  expectValidExecution(job, penalty);
  EXPECT_LT(penalty.makespan, base.makespan - 5.0);
  EXPECT_LE(resched.makespan, base.makespan);  // the lab job has no level to fill from (Alg. 2 needs one)
  EXPECT_LT(penalty.robot_idle, base.robot_idle);
  // The robot helps with a human task (thesis: T8 is rescheduled to the robot).
  int robot_did_human_task = 0;
  for (const auto& e : penalty.record)
    if (e.agent == Agent::Robot && e.success && e.task != kHomeTask && a.placement(e.task).first == Agent::Human)
      ++robot_did_human_task;
  EXPECT_GE(robot_did_human_task, 1);
  RecordProperty("baseline_makespan", std::to_string(base.makespan));
  RecordProperty("penalty_makespan", std::to_string(penalty.makespan));
  std::printf("lab, human x1.4: baseline %.1f s, rescheduling %.1f s, penalty %.1f s, KPI %.1f %%\n", base.makespan,
              resched.makespan, penalty.makespan, 100.0 * (base.makespan - penalty.makespan) / penalty.makespan);
}

TEST(DynamicScheduler, SlowHumanInTheDatalogicJob) {
  // Section 4.3.2: the human is late on T1 and T5; the robot takes T2 and T6 (thesis: 75 s -> 60 s, 25 %).
  const Job job = load("datalogic");
  const Assignment a = TaskAssigner().assign(job);
  HumanBehaviour late;
  for (const auto& l : a.levels)
    if (!l.human.empty()) late.durations[l.human.front()] = 30.0;  // the first human task of each box is late
  const auto base = simulateJob(job, a, SchedulerVariant::Baseline, late, {});
  const auto penalty = simulateJob(job, a, SchedulerVariant::Penalty, late, {});
  expectValidExecution(job, base);
  expectValidExecution(job, penalty);
  EXPECT_LT(penalty.makespan, base.makespan);
  // As the thesis narrates: both start with the nominal schedule, and the robot takes T2 and T6 only once the
  // human is late. (With a projection that ignored the precedences, the robot took T2 at t = 0: the second
  // box's tasks looked as if they could start before the first box was full.)
  const auto first_robot = std::find_if(penalty.record.begin(), penalty.record.end(),
                                        [](const ExecutedTask& e) { return e.agent == Agent::Robot; });
  ASSERT_NE(first_robot, penalty.record.end());
  EXPECT_EQ(first_robot->task, a.levels[0].robot.front());
  EXPECT_EQ(agentOf(penalty, "2"), "robot");
  EXPECT_EQ(agentOf(penalty, "6"), "robot");
  EXPECT_EQ(agentOf(base, "2"), "human");
  std::printf("datalogic, late human: baseline %.1f s, penalty %.1f s, KPI %.1f %%\n", base.makespan, penalty.makespan,
              100.0 * (base.makespan - penalty.makespan) / penalty.makespan);
}

TEST(DynamicScheduler, RescheduleFillsTheHumansRemainingTime) {
  // Alg. 2: the robot finishes its level while the human is still busy; with t_res > t_R of a future task
  // whose precedences are done, the robot anticipates it. Level 1: human A (20 s), robot B (10 s); level 2:
  // robot C (15 s, after B), human D (5 s, after A). The human takes 40 s for A.
  Job job;
  job.name = "fill";
  job.tasks.push_back({"A", "", {true, 0.1, 20}, {false, 1000, 0}, {}, "1"});
  job.tasks.push_back({"B", "", {false, 1000, 0}, {true, 0.1, 10}, {}, "2"});
  job.tasks.push_back({"C", "", {false, 1000, 0}, {true, 0.1, 15}, {}, "2"});
  job.tasks.push_back({"D", "", {true, 0.1, 5}, {false, 1000, 0}, {}, "1"});
  job.precedences = {{1, 2}, {0, 3}};
  const Assignment a = TaskAssigner().assign(job);
  ASSERT_TRUE(a.ok());
  ASSERT_EQ(a.placement("C").second, 1u);
  HumanBehaviour slow;
  slow.durations["A"] = 40.0;
  const auto r = simulateJob(job, a, SchedulerVariant::Rescheduling, slow, {});
  const auto base = simulateJob(job, a, SchedulerVariant::Baseline, slow, {});
  expectValidExecution(job, r);
  expectValidExecution(job, base);
  bool anticipated = false;
  for (const auto& e : r.events)
    anticipated |= e.kind == SchedulerEvent::Kind::Reassigned && e.tasks == std::vector<std::string>{"C"} &&
                   e.agent == Agent::Robot;
  EXPECT_TRUE(anticipated);
  EXPECT_NEAR(base.makespan, 55.0, 1e-9);
  EXPECT_NEAR(r.makespan, 45.0, 1e-9);
  // Without monitoring, t_res = t_H - elapsed = 10 s < t_RC: the delay is invisible and nothing moves.
  slow.monitored = false;
  EXPECT_NEAR(simulateJob(job, a, SchedulerVariant::Rescheduling, slow, {}).makespan, 55.0, 1e-9);
  // C in the area the human works in (isHA): not anticipated, the robot waits for the level as the baseline does.
  slow.monitored = true;
  Job shared = job;
  shared.tasks[2].area = "1";
  const auto in_area = simulateJob(shared, a, SchedulerVariant::Rescheduling, slow, {});
  expectValidExecution(shared, in_area);
  for (const auto& e : in_area.events)
    EXPECT_FALSE(e.kind == SchedulerEvent::Kind::Reassigned && e.agent == Agent::Robot) << e.what;
  EXPECT_NEAR(in_area.makespan, 55.0, 1e-9);
}

TEST(DynamicScheduler, DelegateAndReassignOfSection27) {
  // The human delegates its weight task to the robot after two USB packagings, and at the end takes T2
  // back from the robot.
  const Job job = load("j1");
  const Assignment a = TaskAssigner().assign(job);
  std::string weight;
  for (const auto& l : a.levels)
    for (const auto& t : l.human)
      if (t == "5" || t == "6") weight = t;
  ASSERT_FALSE(weight.empty());
  HumanBehaviour h;
  h.messages.push_back({0.0, Msg::Delegate, weight});
  h.messages.push_back({0.0, Msg::Reassign, "2"});
  const auto r = simulateJob(job, a, SchedulerVariant::Rescheduling, h, {});
  expectValidExecution(job, r);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(agentOf(r, weight), "robot");
  EXPECT_EQ(agentOf(r, "2"), "human");
  // The events say so in their typed fields (the scheduler node publishes REASSIGNED from these).
  auto reassigned = [&](const std::string& task, Agent to) {
    return std::count_if(r.events.begin(), r.events.end(), [&](const SchedulerEvent& e) {
      return e.kind == SchedulerEvent::Kind::Reassigned && e.tasks == std::vector<std::string>{task} && e.agent == to;
    });
  };
  EXPECT_EQ(reassigned(weight, Agent::Robot), 1);
  EXPECT_EQ(reassigned("2", Agent::Human), 1);
}

TEST(DynamicScheduler, ReassignAbortsTheRobotAndSendsItHome) {
  const Job job = load("j1");
  const Assignment a = TaskAssigner().assign(job);
  DynamicScheduler s(job, a, SchedulerVariant::Rescheduling);
  const auto first = s.step(0.0);
  ASSERT_TRUE(first.robot_start);
  const std::string robot_task = *first.robot_start;
  EXPECT_EQ(s.humanMessage(Msg::Reassign, robot_task, 1.0), "");
  const auto next = s.step(1.0);
  EXPECT_TRUE(next.abort_robot);
  ASSERT_TRUE(next.robot_start);
  EXPECT_EQ(*next.robot_start, kHomeTask);
  const auto sched = s.remainingSchedule();
  EXPECT_TRUE(std::count(sched[0].human.begin(), sched[0].human.end(), robot_task));
}

TEST(DynamicScheduler, InvalidHumanMessagesAreRefusedWithAReason) {
  const Job job = load("j1");
  const Assignment a = TaskAssigner().assign(job);
  DynamicScheduler s(job, a, SchedulerVariant::Rescheduling);
  s.step(0.0);
  EXPECT_NE(s.humanMessage(Msg::Delegate, "42", 0.0).find("unknown task"), std::string::npos);
  EXPECT_NE(s.humanMessage(Msg::Delegate, "7", 0.0).find("robot cannot execute"), std::string::npos);
  EXPECT_NE(s.humanMessage(Msg::Reassign, "8", 0.0).find("not in the robot's schedule"), std::string::npos);
  const std::string robot_task = a.levels[0].robot.front();
  EXPECT_NE(s.humanMessage(Msg::Delegate, robot_task, 0.0).find("not in the human's schedule"), std::string::npos);
  DynamicScheduler b(job, a, SchedulerVariant::Baseline);
  b.step(0.0);
  EXPECT_NE(b.humanMessage(Msg::Reassign, robot_task, 0.0).find("baseline"), std::string::npos);
  DynamicScheduler idle(job, a, SchedulerVariant::Penalty);
  EXPECT_NE(idle.humanFinished(0.0).find("no task in progress"), std::string::npos);
}

TEST(DynamicScheduler, RobotFailureIsDelegatedToTheHumanWithHoming) {
  // Alg. 3 lines 15-19: the robot cannot complete a task the human can do.
  const Job job = load("j1");
  const Assignment a = TaskAssigner().assign(job);
  RobotBehaviour rb;
  const std::string victim = a.levels[0].robot.front();
  rb.failures[victim] = 5;
  const auto r = simulateJob(job, a, SchedulerVariant::Rescheduling, {}, rb);
  expectValidExecution(job, r);
  EXPECT_EQ(agentOf(r, victim), "human");
  EXPECT_EQ(agentOf(r, kHomeTask), "robot");
  EXPECT_TRUE(std::any_of(r.events.begin(), r.events.end(), [&](const SchedulerEvent& e) {
    return e.kind == SchedulerEvent::Kind::Reassigned && e.tasks == std::vector<std::string>{victim} &&
           e.agent == Agent::Human;
  }));
}

TEST(DynamicScheduler, PenaltyAvoidsTheHumansAreaAndTheFailedArea) {
  // Section 4.3.1, scenarios 2 and 3: the planner fails while the human is in the task's area. The penalty
  // scheduler sets isFA / isHA and sends the robot elsewhere; the baseline keeps retrying.
  const Job job = load("lab");
  const Assignment a = TaskAssigner().assign(job);
  HumanBehaviour slow;
  slow.slowdown = 1.2;
  RobotBehaviour blocked;
  blocked.fails_in_human_area = true;
  blocked.failure_time = 4.0;
  const auto base = simulateJob(job, a, SchedulerVariant::Baseline, slow, blocked);
  const auto penalty = simulateJob(job, a, SchedulerVariant::Penalty, slow, blocked);
  expectValidExecution(job, base);
  expectValidExecution(job, penalty);
  EXPECT_LE(penalty.robot_failures, base.robot_failures);
  EXPECT_LT(penalty.makespan, base.makespan);
  // isHA: the penalty scheduler never starts a robot task in the area the human occupies at that moment,
  // unless nothing else is left; count its starts inside the human's area.
  int starts_in_human_area = 0;
  for (const auto& e : penalty.record) {
    if (e.agent != Agent::Robot || e.task == kHomeTask) continue;
    for (const auto& h : penalty.record)
      if (h.agent == Agent::Human && h.start <= e.start && e.start < h.end &&
          job.tasks[job.taskIndex(h.task)].area == job.tasks[job.taskIndex(e.task)].area)
        ++starts_in_human_area;
  }
  EXPECT_EQ(starts_in_human_area, penalty.robot_failures);
  EXPECT_LE(starts_in_human_area, 1);
}

TEST(DynamicScheduler, PenaltyCostsFollowEq42) {
  const Job job = load("lab");
  const Assignment a = TaskAssigner().assign(job);
  DynamicScheduler s(job, a, SchedulerVariant::Penalty);
  s.step(0.0);
  const auto gamma = s.penaltyCosts(0.0);
  // Tasks whose predecessors are not done carry +M per unfinished predecessor.
  EXPECT_GT(gamma.at("4"), 1000.0);
  EXPECT_LT(gamma.at("8") < gamma.at("9") ? gamma.at("8") : gamma.at("9"), 1000.0);
  // isHA adds exactly 1.
  const std::string human_area = job.tasks[job.taskIndex(*s.humanTask())].area;
  std::string in_area;
  for (const auto& [t, g] : gamma)
    if (job.tasks[job.taskIndex(t)].area == human_area && g < 1000.0) in_area = t;
  if (!in_area.empty()) {
    const double before = gamma.at(in_area);
    s.setHumanMonitoring(std::nullopt, {human_area});
    EXPECT_NEAR(s.penaltyCosts(0.0).at(in_area) - before, 1.0, 1e-9);
  }
}

TEST(DynamicScheduler, EveryVariantExecutesRandomJobsCorrectly) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> cost(0.1, 1.0), time(5.0, 30.0), slow(0.7, 2.0);
  int runs = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Job job;
    job.name = "random";
    const std::size_t n = 4 + rng() % 6;
    for (std::size_t i = 0; i < n; ++i) {
      Task t;
      t.id = std::to_string(i + 1);
      t.human = {rng() % 6 != 0, cost(rng), time(rng)};
      t.robot = {!t.human.capable || rng() % 5 != 0, cost(rng), time(rng)};
      t.area = std::to_string(1 + rng() % 3);
      job.tasks.push_back(t);
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (rng() % 5 == 0) job.precedences.emplace_back(i, j);
    const Assignment a = TaskAssigner().assign(job);
    ASSERT_TRUE(a.ok()) << a.message;
    HumanBehaviour h;
    h.slowdown = slow(rng);
    RobotBehaviour r;
    r.fails_in_human_area = rng() % 2;
    for (auto v : {SchedulerVariant::Baseline, SchedulerVariant::Rescheduling, SchedulerVariant::Penalty}) {
      const auto result = simulateJob(job, a, v, h, r);
      SCOPED_TRACE(std::string(toString(v)) + " trial " + std::to_string(trial));
      if (!result.completed && result.error.find("robot-only task") != std::string::npos)
        continue;  // legitimately stuck
      expectValidExecution(job, result);
      ++runs;
    }
  }
  EXPECT_GT(runs, 60);
}

TEST(DynamicScheduler, UnknownVariantIsRefused) {
  EXPECT_THROW(schedulerVariantFromString("magic"), std::invalid_argument);
  EXPECT_EQ(schedulerVariantFromString("penalty"), SchedulerVariant::Penalty);
}

namespace {

/// A strategy that is none of the three: the robot does its level's tasks last first, and a failure is
/// left to the common rule. It shows what the SchedulingStrategy interface decides and what it does not.
class LastFirstStrategy : public SchedulingStrategy {
 public:
  SchedulerVariant variant() const override { return SchedulerVariant::Baseline; }
  std::optional<std::string> pickRobotTask(ScheduleState& s, double) const override {
    auto& own = s.levels[s.level].robot;
    if (own.empty()) return std::nullopt;
    std::string t = own.back();
    own.pop_back();
    return t;
  }
  bool robotFailed(ScheduleState&, const std::string&, int, const std::string&, double) const override { return false; }
};

}  // namespace

TEST(DynamicScheduler, AStrategyChoosesTheRobotsNextTaskAndTheCommonRulesStay) {
  Job job = load("j1");
  const Assignment a = TaskAssigner().assign(job);
  ASSERT_TRUE(a.ok());
  std::size_t l = 0;
  while (l < a.levels.size() && a.levels[l].robot.size() < 2) ++l;
  ASSERT_LT(l, a.levels.size()) << "j1 has no level with two robot tasks";
  DynamicScheduler s(job, a, std::make_unique<LastFirstStrategy>(), DynamicScheduler::Params{});
  // Run the levels before l nominally, then look at the robot's first task of level l.
  double now = 0.0;
  std::optional<std::string> first_in_level;
  for (int guard = 0; guard < 100 && !first_in_level; ++guard) {
    const auto act = s.step(now);
    if (act.robot_start && s.level() == l) first_in_level = act.robot_start;
    now += 1.0;
    if (s.humanTask()) s.humanFinished(now);
    if (s.robotTask() && !first_in_level) s.robotFinished(true, now);
  }
  ASSERT_TRUE(first_in_level.has_value());
  EXPECT_EQ(*first_in_level, a.levels[l].robot.back());
  // A failure is left to the common rule: the task goes to the back of the robot's queue (where this
  // strategy takes it again at once), and after max_robot_attempts the job is stuck.
  const std::string failing = *first_in_level;
  const int attempts = DynamicScheduler::Params{}.max_robot_attempts;
  for (int k = 1; k <= attempts; ++k) {
    ASSERT_TRUE(s.robotTask() && *s.robotTask() == failing);
    s.robotFinished(false, now, "planner failed");
    if (k < attempts) {
      EXPECT_FALSE(s.stuck());
      const auto act = s.step(now);
      ASSERT_TRUE(act.robot_start.has_value());
      EXPECT_EQ(*act.robot_start, failing);
    }
  }
  EXPECT_TRUE(s.stuck());
  EXPECT_NE(s.stuckReason().find(failing), std::string::npos);
}

TEST(DynamicScheduler, AHomingThatKeepsFailingIsDroppedAndTheJobGoesOn) {
  // Alg. 3: the robot fails a task the human can do: delegated, with T_home first. If homing fails every time
  // (the operator stands in the way), it is dropped after max_robot_attempts and the robot goes on.
  const Job job = load("j1");
  const Assignment a = TaskAssigner().assign(job);
  DynamicScheduler s(job, a, SchedulerVariant::Rescheduling);
  double now = 0.0;
  auto act = s.step(now);
  ASSERT_TRUE(act.robot_start.has_value());
  const std::string failed = *act.robot_start;
  s.robotFinished(false, now += 1.0, "no plan");
  const int attempts = DynamicScheduler::Params{}.max_robot_attempts;
  for (int k = 0; k < attempts; ++k) {
    act = s.step(now);
    ASSERT_TRUE(act.robot_start.has_value());
    ASSERT_EQ(*act.robot_start, kHomeTask) << "attempt " << k + 1;
    s.robotFinished(false, now += 1.0, "the human stays within the protective separation distance");
  }
  act = s.step(now);
  ASSERT_TRUE(act.robot_start.has_value()) << "the robot stands still after homing failed " << attempts << " times";
  EXPECT_NE(*act.robot_start, kHomeTask);
  EXPECT_NE(*act.robot_start, failed);  // the failed task went to the human
  EXPECT_FALSE(s.stuck());
  EXPECT_TRUE(std::any_of(s.events().begin(), s.events().end(),
                          [](const SchedulerEvent& e) { return e.what.find("dropped") != std::string::npos; }));
}
