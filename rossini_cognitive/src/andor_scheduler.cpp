#include "rossini_cognitive/andor_scheduler.h"

#include "rossini_core/yaml_field.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace rossini_cognitive {

// ------------------------------------------------------------------ human skills

int HumanSkills::level(const std::string& op) const {
  auto it = entries_.find(op);
  return it == entries_.end() ? 1 : it->second.level;
}

void HumanSkills::setLevel(const std::string& op, int level) {
  entries_[op].level = std::max(0, std::min(level, max_level_));
  entries_[op].successes = 0;
}

bool HumanSkills::recordSuccess(const std::string& op, int task_level) {
  Entry& e = entries_[op];
  if (task_level < e.level) return false;  // only work at the operator's own level teaches
  if (++e.successes < per_level_ || e.level >= max_level_) return false;
  ++e.level;
  e.successes = 0;
  return true;
}

void HumanSkills::load(const std::string& path) {
  entries_.clear();
  if (!std::filesystem::exists(path)) return;
  const rossini_core::Field root = rossini_core::loadYamlFile(path);
  for (const auto& [op, f] : root.entries()) {
    f.allowKeys({"level", "successes"});
    Entry e;
    e.level = f["level"].integer();
    e.successes = f.has("successes") ? f["successes"].integer() : 0;
    if (e.level < 0 || e.successes < 0) f.fail("level and successes must be >= 0");
    entries_[op] = e;
  }
}

void HumanSkills::save(const std::string& path) const {
  YAML::Emitter y;
  y << YAML::BeginMap;
  for (const auto& [op, e] : entries_)
    y << YAML::Key << op << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "level" << YAML::Value
      << e.level << YAML::Key << "successes" << YAML::Value << e.successes << YAML::EndMap;
  y << YAML::EndMap;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the operator skills");
  out << y.c_str() << "\n";
}

// ------------------------------------------------------------------ scheduler

AndOrScheduler::AndOrScheduler(AndOrGraph graph, std::vector<Actor> actors) : graph_(std::move(graph)) {
  for (const auto& a : actors) addActor(a);
}

void AndOrScheduler::addActor(const Actor& a) {
  if (std::any_of(actors_.begin(), actors_.end(), [&](const Actor& o) { return o.name == a.name; }))
    throw std::invalid_argument("actor '" + a.name + "' is already present");
  actors_.push_back(a);
  log_.push_back("actor " + a.name + " (" + toString(a.kind) + ") available");
}

std::optional<std::string> AndOrScheduler::removeActor(const std::string& name) {
  auto it = std::find_if(actors_.begin(), actors_.end(), [&](const Actor& a) { return a.name == name; });
  if (it == actors_.end()) throw std::invalid_argument("no actor named '" + name + "'");
  actors_.erase(it);
  busy_.erase(name);
  log_.push_back("actor " + name + " removed");
  for (auto r = running_.begin(); r != running_.end(); ++r) {
    if (r->second != name) continue;
    const std::string task = r->first;
    running_.erase(r);
    // The task returns to the pool and so do the equivalent paths its scheduling had discarded.
    for (const auto& e : graph_.equivalents(task)) discarded_.erase(e);
    log_.push_back("task " + task + " returned to the pool");
    return task;
  }
  return std::nullopt;
}

void AndOrScheduler::setHumanLevel(const std::string& name, int level) {
  for (auto& a : actors_)
    if (a.name == name) {
      a.level = level;
      return;
    }
  throw std::invalid_argument("no actor named '" + name + "'");
}

std::optional<std::string> AndOrScheduler::freeActor(ActorKind kind) const {
  for (const auto& a : actors_)
    if (a.kind == kind && !busy_.count(a.name)) return a.name;
  return std::nullopt;
}

bool AndOrScheduler::checkLevel(const AndOrTask& t, int human_level) const {
  // Alg. 8: a robot task always passes; a human task passes if the operator is skilled enough and no
  // equivalent task asks for more skill that the operator still has.
  if (t.actor != ActorKind::Human) return true;
  for (const auto& e : graph_.equivalents(t.id)) {
    if (discarded_.count(e)) continue;
    const AndOrTask& other = graph_.task(e);
    if (other.actor == ActorKind::Human && other.level > t.level && other.level <= human_level) return false;
  }
  return t.level <= human_level;
}

bool AndOrScheduler::finalReachableWithout(const std::set<std::string>& excluded) const {
  std::set<std::string> r = done_;
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& t : graph_.tasks())
      if (!r.count(t.id) && !excluded.count(t.id) && t.precedence.satisfiedBy(r)) grew = r.insert(t.id).second || grew;
  }
  return r.count(graph_.finalTask()) > 0;
}

void AndOrScheduler::discardEquivalents(const std::string& task) {
  // Alg. 7 line 13. In a well-formed AND/OR graph an equivalent task's path is needed by nothing else;
  // in any other graph an equivalent that the final task still needs is kept (and logged).
  for (const auto& e : graph_.equivalents(task)) {
    if (done_.count(e) || running_.count(e) || discarded_.count(e)) continue;
    std::set<std::string> without = discarded_;
    without.insert(e);
    if (!finalReachableWithout(without)) {
      log_.push_back("keep " + e + " (equivalent to " + task + ", but the final task needs it)");
      continue;
    }
    discarded_.insert(e);
    log_.push_back("discard " + e + " (equivalent to " + task + ")");
  }
}

std::vector<AndOrScheduler::Assignment> AndOrScheduler::step() {
  std::vector<Assignment> out;
  if (finished_) return out;
  for (const auto& t : graph_.tasks()) {
    if (done_.count(t.id) || discarded_.count(t.id) || running_.count(t.id)) continue;
    const auto actor = freeActor(t.actor);  // checkRequirements: a free actor and the precedences
    if (!actor || !t.precedence.satisfiedBy(done_)) continue;
    int level = 0;
    for (const auto& a : actors_)
      if (a.name == *actor) level = a.level;
    if (!checkLevel(t, level)) continue;
    busy_.insert(*actor);
    running_[t.id] = *actor;
    out.push_back({t.id, *actor});
    log_.push_back("assign " + t.id + " to " + *actor);
    discardEquivalents(t.id);
  }
  return out;
}

void AndOrScheduler::taskResult(const std::string& task, Result result) {
  auto it = running_.find(task);
  if (it == running_.end()) throw std::invalid_argument("task '" + task + "' is not running");
  busy_.erase(it->second);
  running_.erase(it);
  if (result == Result::Executed) {
    done_.insert(task);
    log_.push_back("executed " + task);
    if (task == graph_.finalTask()) finished_ = true;
    return;
  }
  const int n = ++failures_[task];
  const AndOrTask& t = graph_.task(task);
  const std::string suffix = "#" + std::to_string(n);
  if (n == 1 && !t.restorable.empty()) {
    // Section 5.7.1: restoring path with AND; the failed task is reset and scheduled again after it.
    const auto path = t.restorable;
    graph_.insertRestoringPath(task, path, suffix);
    log_.push_back("restorable error on " + task + ": restoring path inserted");
  } else if (!t.non_restorable.empty()) {
    // Section 5.7.2 (and 5.8.3: a second failure escalates): recovery path with OR toward the successors.
    const auto path = t.non_restorable;
    graph_.insertRecoveryPath(task, path, suffix);
    discarded_.insert(task);
    log_.push_back("non-restorable error on " + task + ": recovery path inserted");
  } else {
    log_.push_back("task " + task + " failed without a recovery procedure: it will be retried");
  }
}

bool AndOrScheduler::stuck() const {
  if (finished_ || !running_.empty()) return false;
  for (const auto& t : graph_.tasks()) {
    if (done_.count(t.id) || discarded_.count(t.id)) continue;
    const auto actor = freeActor(t.actor);
    if (!actor || !t.precedence.satisfiedBy(done_)) continue;
    int level = 0;
    for (const auto& a : actors_)
      if (a.name == *actor) level = a.level;
    if (checkLevel(t, level)) return false;
  }
  return true;
}

}  // namespace rossini_cognitive
