/// @file andor_scheduler.h
/// The resilient scheduler of chapter 5 (Alg. 7 with checkLevel of Alg. 8), event-driven: actors come and
/// go at run time (actor substitution, section 5.8.2), a failed task gets a restoring path the first time
/// and a recovery path the second time (section 5.8.3), the human's expertise level selects among
/// equivalent paths (section 5.8.1) and rises with successful executions (HumanSkills).
#pragma once

#include "rossini_cognitive/andor_graph.h"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace rossini_cognitive {

struct Actor {
  std::string name;
  ActorKind kind = ActorKind::Human;
  int level = 0;  ///< H_L for humans
};

/// The expertise of human operators: the level rises by one after `successes_per_level` successful
/// executions of tasks at (or above) the operator's level; persisted as YAML {operator: {level, successes}}.
class HumanSkills {
 public:
  explicit HumanSkills(int successes_per_level = 3, int max_level = 10)
      : per_level_(successes_per_level), max_level_(max_level) {}
  int level(const std::string& op) const;
  void setLevel(const std::string& op, int level);
  /// Records a success; returns true when the operator's level rose.
  bool recordSuccess(const std::string& op, int task_level);
  void load(const std::string& path);  ///< a missing file = everybody at level 1; a bad file throws naming it
  void save(const std::string& path) const;

 private:
  struct Entry {
    int level = 1;
    int successes = 0;
  };
  std::map<std::string, Entry> entries_;
  int per_level_, max_level_;
};

class AndOrScheduler {
 public:
  struct Assignment {
    std::string task;
    std::string actor;
  };
  enum class Result { Executed, Failed };

  AndOrScheduler(AndOrGraph graph, std::vector<Actor> actors);

  /// Alg. 7 lines 8-16: assigns every task whose requirements hold (a free actor of its kind, its
  /// precedence satisfied, not discarded) and whose level check passes; discards its equivalent tasks.
  std::vector<Assignment> step();
  /// Alg. 7 lines 17-29: a task's monitoring result. A failure applies recovery: restorable the first time
  /// (when the task has a restoring path), non-restorable after that.
  void taskResult(const std::string& task, Result result);

  void addActor(const Actor& a);
  /// Removes an actor; a task it was running is returned to the pool (not done). Returns that task, if any.
  std::optional<std::string> removeActor(const std::string& name);
  void setHumanLevel(const std::string& name, int level);

  bool finished() const { return finished_; }
  /// True when nothing runs and nothing can be assigned any more although the job is not finished.
  bool stuck() const;
  const std::set<std::string>& done() const { return done_; }
  const std::set<std::string>& discarded() const { return discarded_; }
  const std::map<std::string, std::string>& running() const { return running_; }  ///< task -> actor
  const AndOrGraph& graph() const { return graph_; }
  const std::vector<std::string>& log() const { return log_; }

 private:
  bool checkLevel(const AndOrTask& t, int human_level) const;  // Alg. 8
  std::optional<std::string> freeActor(ActorKind kind) const;
  void discardEquivalents(const std::string& task);
  bool finalReachableWithout(const std::set<std::string>& excluded) const;

  AndOrGraph graph_;
  std::vector<Actor> actors_;
  std::map<std::string, std::string> running_;  // task -> actor
  std::set<std::string> busy_;                  // actor names
  std::set<std::string> done_, discarded_;
  std::map<std::string, int> failures_;
  bool finished_ = false;
  std::vector<std::string> log_;
};

}  // namespace rossini_cognitive
