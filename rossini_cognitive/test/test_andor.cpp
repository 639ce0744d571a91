// The resilient AND/OR scheduler of chapter 5: the four situations of section 5.8, validation of job
// files, and properties on random AND/OR graphs.
#include "rossini_cognitive/andor_scheduler.h"

#include "rossini_core/yaml_field.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

using namespace rossini_cognitive;

namespace {

const std::string kJobs = ROSSINI_JOBS_DIR;

struct JobRun {
  std::vector<std::string> executed;  // in completion order
  bool finished = false;
  int max_parallel = 0;
};

/// Runs the scheduler to the end: tasks complete in assignment order, one per round; `fail` says how many
/// times a task fails before it succeeds. Checks on the way that every assignment's precedence holds.
JobRun execute(AndOrScheduler& s, std::map<std::string, int> fail = {}) {
  JobRun r;
  std::vector<std::string> queue;
  for (int guard = 0; guard < 1000 && !s.finished(); ++guard) {
    for (const auto& a : s.step()) {
      EXPECT_TRUE(s.graph().task(a.task).precedence.satisfiedBy(s.done())) << a.task << " assigned too early";
      queue.push_back(a.task);
    }
    r.max_parallel = std::max<int>(r.max_parallel, static_cast<int>(s.running().size()));
    if (queue.empty()) break;
    const std::string t = queue.front();
    queue.erase(queue.begin());
    if (fail[t] > 0) {
      --fail[t];
      s.taskResult(t, AndOrScheduler::Result::Failed);
    } else {
      s.taskResult(t, AndOrScheduler::Result::Executed);
      r.executed.push_back(t);
    }
  }
  r.finished = s.finished();
  return r;
}

bool ran(const JobRun& r, const std::string& t) { return std::count(r.executed.begin(), r.executed.end(), t) > 0; }

std::vector<Actor> team(int human_level, bool robot = true) {
  std::vector<Actor> a{{"operator", ActorKind::Human, human_level}};
  if (robot) a.push_back({"panda", ActorKind::Robot, 0});
  return a;
}

}  // namespace

TEST(Precedence, ParsesAndOrExpressions) {
  const auto p = parsePrecedence("(T3 & T4) | T5");
  ASSERT_EQ(p.alternatives.size(), 2u);
  EXPECT_EQ(p.alternatives[0], (std::set<std::string>{"T3", "T4"}));
  EXPECT_EQ(p.alternatives[1], (std::set<std::string>{"T5"}));
  EXPECT_TRUE(p.satisfiedBy({"T5"}));
  EXPECT_FALSE(p.satisfiedBy({"T3"}));
  EXPECT_TRUE(p.satisfiedBy({"T3", "T4"}));
  // AND distributes over OR.
  EXPECT_EQ(parsePrecedence("A & (B | C)").alternatives.size(), 2u);
  EXPECT_EQ(parsePrecedence("a and b or c").alternatives.size(), 2u);
  EXPECT_TRUE(parsePrecedence("  ").empty());
  EXPECT_THROW(parsePrecedence("(A & B"), std::invalid_argument);
  EXPECT_THROW(parsePrecedence("A & | B"), std::invalid_argument);
  try {
    parsePrecedence("A & & B");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("position 5"), std::string::npos) << e.what();
  }
}

TEST(AndOrGraph, EquivalentTasksOfTable51) {
  const auto g = loadAndOrJob(kJobs + "/andor_table51.yaml");
  EXPECT_EQ(g.finalTask(), "T15");
  // The first tasks of the two phase-1 paths and of the two wiring paths are equivalent.
  EXPECT_TRUE(g.equivalents("T3").count("T7"));
  EXPECT_TRUE(g.equivalents("T7").count("T3"));
  EXPECT_TRUE(g.equivalents("T10").count("T14"));
  EXPECT_FALSE(g.equivalents("T4").count("T8"));  // not a first task
  EXPECT_EQ(g.branch("T15", 1), (std::set<std::string>{"T14"}));
}

TEST(AndOrScheduler, DifferentSkills) {
  // Section 5.8.1: a novice gets the step-by-step wiring, an expert the single task.
  AndOrScheduler novice(loadAndOrJob(kJobs + "/andor_table51.yaml"), team(1));
  const JobRun n = execute(novice);
  ASSERT_TRUE(n.finished);
  for (const char* t : {"T1", "T2", "T3", "T4", "T5", "T6", "T10", "T11", "T12", "T13", "T15"})
    EXPECT_TRUE(ran(n, t)) << t;
  for (const char* t : {"T7", "T8", "T9", "T14"}) EXPECT_FALSE(ran(n, t)) << t;

  AndOrScheduler expert(loadAndOrJob(kJobs + "/andor_table51.yaml"), team(2));
  const JobRun e = execute(expert);
  ASSERT_TRUE(e.finished);
  EXPECT_TRUE(ran(e, "T14"));
  for (const char* t : {"T10", "T11", "T12", "T13"}) EXPECT_FALSE(ran(e, t)) << t;
}

TEST(AndOrScheduler, TheOperatorLevelRisesAndIsPersisted) {
  const auto file = std::filesystem::temp_directory_path() / ("rossini_skills_" + std::to_string(::getpid()) + ".yaml");
  std::filesystem::remove(file);
  HumanSkills skills(/*successes_per_level=*/8);
  skills.load(file.string());
  EXPECT_EQ(skills.level("anna"), 1);
  std::vector<bool> used_expert_path;
  for (int job = 0; job < 3; ++job) {
    AndOrScheduler s(loadAndOrJob(kJobs + "/andor_table51.yaml"),
                     {{"anna", ActorKind::Human, skills.level("anna")}, {"panda", ActorKind::Robot, 0}});
    const JobRun r = execute(s);
    ASSERT_TRUE(r.finished);
    used_expert_path.push_back(ran(r, "T14"));
    for (const auto& t : r.executed)
      if (s.graph().task(t).actor == ActorKind::Human) skills.recordSuccess("anna", s.graph().task(t).level);
    skills.save(file.string());
    skills.load(file.string());  // persisted per operator
  }
  // 7 human tasks at level 1 per novice job: level 2 after the second job, so the third job is an expert's.
  EXPECT_EQ(used_expert_path, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(skills.level("anna"), 2);
  std::filesystem::remove(file);
}

TEST(AndOrScheduler, ActorSubstitution) {
  // Section 5.8.2: without the robot the only human path (yellow) runs.
  AndOrScheduler s(loadAndOrJob(kJobs + "/andor_table51.yaml"), team(1, /*robot=*/false));
  const JobRun r = execute(s);
  ASSERT_TRUE(r.finished);
  for (const char* t : {"T7", "T8", "T9"}) EXPECT_TRUE(ran(r, t)) << t;
  for (const char* t : {"T3", "T4", "T5", "T6"}) EXPECT_FALSE(ran(r, t)) << t;
}

TEST(AndOrScheduler, RobotRemovedDuringItsTaskFallsBackToTheHumanPath) {
  AndOrScheduler s(loadAndOrJob(kJobs + "/andor_table51.yaml"), team(1));
  std::vector<std::string> started;
  for (int k = 0; k < 3; ++k)
    for (const auto& a : s.step()) {
      started.push_back(a.task);
      if (a.task != "T3") s.taskResult(a.task, AndOrScheduler::Result::Executed);
    }
  ASSERT_TRUE(s.running().count("T3"));
  EXPECT_TRUE(s.discarded().count("T7"));
  EXPECT_EQ(s.removeActor("panda"), std::optional<std::string>("T3"));
  EXPECT_FALSE(s.discarded().count("T7"));
  const JobRun r = execute(s);
  ASSERT_TRUE(r.finished);
  EXPECT_TRUE(ran(r, "T9"));
  EXPECT_FALSE(ran(r, "T3"));
}

TEST(AndOrScheduler, ErrorHandlingEscalatesFromRestorableToNonRestorable) {
  // Section 5.8.3: T4 fails once (restoring path, then T4 again) and again (recovery path: the human places
  // the connector, T4 is discarded and T5 follows the recovery).
  AndOrScheduler s(loadAndOrJob(kJobs + "/andor_table51.yaml"), team(1));
  const JobRun r = execute(s, {{"T4", 2}});
  ASSERT_TRUE(r.finished);
  EXPECT_TRUE(ran(r, "R_safe#1"));
  EXPECT_TRUE(ran(r, "R_home#1"));
  EXPECT_TRUE(ran(r, "N_safe#2"));
  EXPECT_TRUE(ran(r, "N_home#2"));
  EXPECT_TRUE(ran(r, "N_place#2"));
  EXPECT_FALSE(ran(r, "T4"));
  EXPECT_TRUE(s.discarded().count("T4"));
  EXPECT_TRUE(ran(r, "T5") && ran(r, "T6"));
  // Order: restoring path before the retry, recovery before T5.
  auto at = [&](const std::string& t) {
    return std::find(r.executed.begin(), r.executed.end(), t) - r.executed.begin();
  };
  EXPECT_LT(at("R_home#1"), at("N_safe#2"));
  EXPECT_LT(at("N_place#2"), at("T5"));

  // A single failure only restores: T4 runs after the restoring path.
  AndOrScheduler once(loadAndOrJob(kJobs + "/andor_table51.yaml"), team(1));
  const JobRun o = execute(once, {{"T4", 1}});
  ASSERT_TRUE(o.finished);
  EXPECT_TRUE(ran(o, "T4"));
  EXPECT_FALSE(ran(o, "N_place#2"));
}

TEST(AndOrScheduler, ParallelWorkOnTwoProducts) {
  AndOrScheduler s(loadAndOrJob(kJobs + "/andor_parallel.yaml"), team(2));
  const JobRun r = execute(s);
  ASSERT_TRUE(r.finished);
  EXPECT_EQ(r.executed.size(), s.graph().tasks().size());
  EXPECT_EQ(r.max_parallel, 2);  // the human places casing B while the robot fills A
}

TEST(AndOrJobFiles, ValidationNamesTheProblem) {
  auto errorOf = [](const std::string& tasks) {
    const auto p = std::filesystem::temp_directory_path() / ("rossini_andor_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(p) << "job: {name: t}\ntasks:\n" << tasks;
    try {
      loadAndOrJob(p.string());
    } catch (const rossini_core::DescriptionError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  EXPECT_NE(errorOf("  - {id: A, actor: human}\n  - {id: B, actor: human, precedence: \"A | Z\", final: true}\n")
                .find("unknown task 'Z'"),
            std::string::npos);
  EXPECT_NE(
      errorOf(
          "  - {id: A, actor: human, precedence: \"B\"}\n  - {id: B, actor: human, precedence: \"A\", final: true}\n")
          .find("can never be satisfied"),
      std::string::npos);
  EXPECT_NE(errorOf("  - {id: A, actor: human}\n  - {id: B, actor: human, precedence: \"(A &\", final: true}\n")
                .find("tasks[1].precedence"),
            std::string::npos);
  EXPECT_NE(errorOf("  - {id: A, actor: dog}\n").find("unknown actor 'dog'"), std::string::npos);
  EXPECT_NE(errorOf("  - {id: A, actor: human}\n  - {id: B, actor: human}\n").find("final"), std::string::npos);
}

TEST(AndOrScheduler, PropertiesOnRandomAndOrGraphs) {
  // Never assigns a task whose precedence is unsatisfied (checked in execute), never runs two equivalent
  // tasks, always finishes (every graph has a path to its final task); also with random failures.
  std::mt19937 rng(55);
  int finished = 0, with_or = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const AndOrGraph g = randomAndOrGraph(rng(), 5 + static_cast<int>(rng() % 30));
    for (const auto& t : g.tasks()) with_or += t.precedence.alternatives.size() > 1;
    AndOrScheduler s(g, team(2));  // level 2: every human task is possible, so a path always exists
    std::map<std::string, int> fail;
    if (trial % 3 == 0) fail[g.tasks()[rng() % g.tasks().size()].id] = 1;  // a failure without recovery: retried
    const JobRun r = execute(s, fail);
    EXPECT_TRUE(r.finished) << "trial " << trial;
    finished += r.finished;
    for (const auto& t : r.executed)
      for (const auto& e : s.graph().equivalents(t))
        EXPECT_FALSE(ran(r, e)) << t << " and its equivalent " << e << " both ran";
  }
  EXPECT_EQ(finished, 300);
  EXPECT_GT(with_or, 100);  // the generator does produce OR constraints
}

TEST(AndOrScheduler, ArbitraryRandomDagsStillFinish) {
  // Graphs that are not well-formed (a task both an OR branch and an AND requirement elsewhere): the
  // scheduler keeps an equivalent task the final task needs, so the job still finishes.
  std::mt19937 rng(56);
  for (int trial = 0; trial < 200; ++trial) {
    AndOrGraph g;
    g.name = "dag";
    const int n = 5 + static_cast<int>(rng() % 25);
    for (int i = 0; i < n; ++i) {
      AndOrTask t;
      t.id = "T" + std::to_string(i);
      t.actor = rng() % 2 ? ActorKind::Human : ActorKind::Robot;
      t.level = t.actor == ActorKind::Human ? 1 : 0;
      if (i > 0)
        for (int a = 0, alts = 1 + static_cast<int>(rng() % 2); a < alts; ++a) {
          std::set<std::string> alt;
          for (int j = 0, k = 1 + static_cast<int>(rng() % 2); j < k; ++j) alt.insert("T" + std::to_string(rng() % i));
          t.precedence.alternatives.push_back(alt);
        }
      t.final = i == n - 1;
      g.addTask(t);
    }
    g.finalize();
    AndOrScheduler s(g, team(1));
    EXPECT_TRUE(execute(s).finished) << "trial " << trial;
  }
}
