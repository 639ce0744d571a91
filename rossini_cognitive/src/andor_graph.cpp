#include "rossini_cognitive/andor_graph.h"

#include "rossini_core/yaml_field.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <random>
#include <stdexcept>

namespace rossini_cognitive {

using rossini_core::DescriptionError;
using rossini_core::Field;

bool Precedence::satisfiedBy(const std::set<std::string>& done) const {
  if (alternatives.empty()) return true;
  for (const auto& alt : alternatives)
    if (std::all_of(alt.begin(), alt.end(), [&](const std::string& t) { return done.count(t) > 0; })) return true;
  return false;
}

std::string Precedence::toString() const {
  std::string s;
  for (const auto& alt : alternatives) {
    std::string a;
    for (const auto& t : alt) a += (a.empty() ? "" : " & ") + t;
    s += (s.empty() ? "" : " | ") + (alt.size() > 1 && alternatives.size() > 1 ? "(" + a + ")" : a);
  }
  return s;
}

namespace {

/// Recursive descent over: expr := term ('|' term)*; term := factor ('&' factor)*; factor := id | '(' expr ')'.
class PrecedenceParser {
 public:
  explicit PrecedenceParser(const std::string& s) : s_(s) {}
  Precedence parse() {
    skip();
    if (pos_ == s_.size()) return {};
    Precedence p{expr()};
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return p;
  }

 private:
  using Dnf = std::vector<std::set<std::string>>;
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument("precedence \"" + s_ + "\": " + why + " at position " + std::to_string(pos_ + 1));
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool accept(const std::string& op) {
    skip();
    if (s_.compare(pos_, op.size(), op) != 0) return false;
    // words must end at a word boundary
    if (std::isalpha(static_cast<unsigned char>(op[0])) && pos_ + op.size() < s_.size() &&
        std::isalnum(static_cast<unsigned char>(s_[pos_ + op.size()])))
      return false;
    pos_ += op.size();
    return true;
  }
  bool acceptOr() { return accept("||") || accept("|") || accept("or") || accept("OR"); }
  bool acceptAnd() { return accept("&&") || accept("&") || accept("and") || accept("AND"); }
  Dnf expr() {
    Dnf d = term();
    while (acceptOr()) {
      Dnf r = term();
      d.insert(d.end(), r.begin(), r.end());
    }
    return d;
  }
  Dnf term() {
    Dnf d = factor();
    while (acceptAnd()) {
      const Dnf r = factor();
      Dnf product;
      for (const auto& a : d)
        for (const auto& b : r) {
          std::set<std::string> u = a;
          u.insert(b.begin(), b.end());
          product.push_back(u);
        }
      d = product;
    }
    return d;
  }
  Dnf factor() {
    skip();
    if (pos_ >= s_.size()) fail("a task id or '(' is missing");
    if (s_[pos_] == '(') {
      ++pos_;
      Dnf d = expr();
      skip();
      if (pos_ >= s_.size() || s_[pos_] != ')') fail("')' is missing");
      ++pos_;
      return d;
    }
    const std::size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' ||
                                s_[pos_] == '.' || s_[pos_] == '-' || s_[pos_] == '#'))
      ++pos_;
    if (pos_ == start) fail("a task id is expected");
    return {{s_.substr(start, pos_ - start)}};
  }
  const std::string& s_;
  std::size_t pos_ = 0;
};

}  // namespace

Precedence parsePrecedence(const std::string& expression) { return PrecedenceParser(expression).parse(); }

ActorKind actorKindFromString(const std::string& s) {
  if (s == "human" || s == "H") return ActorKind::Human;
  if (s == "robot" || s == "R") return ActorKind::Robot;
  throw std::invalid_argument("unknown actor '" + s + "' (human or robot)");
}

const char* toString(ActorKind k) { return k == ActorKind::Human ? "human" : "robot"; }

const AndOrTask& AndOrGraph::task(const std::string& id) const {
  auto it = index_.find(id);
  if (it == index_.end()) throw std::out_of_range("AND/OR job '" + name + "' has no task '" + id + "'");
  return tasks_[it->second];
}

void AndOrGraph::addTask(AndOrTask t) {
  if (index_.count(t.id)) throw std::invalid_argument("duplicate task id '" + t.id + "'");
  index_[t.id] = tasks_.size();
  tasks_.push_back(std::move(t));
}

std::set<std::string> AndOrGraph::ancestors(const std::string& id, std::size_t alternative) const {
  // Everything alternative `alternative` of `id` needs: its tasks and, for each, all tasks any of their
  // alternatives may need (nested ORs count fully: the conservative reading).
  std::set<std::string> out;
  std::vector<std::string> stack(task(id).precedence.alternatives.at(alternative).begin(),
                                 task(id).precedence.alternatives.at(alternative).end());
  while (!stack.empty()) {
    const std::string t = stack.back();
    stack.pop_back();
    if (!out.insert(t).second || !has(t)) continue;
    for (const auto& alt : task(t).precedence.alternatives)
      for (const auto& p : alt) stack.push_back(p);
  }
  return out;
}

std::set<std::string> AndOrGraph::branch(const std::string& id, std::size_t k) const {
  const auto& alts = task(id).precedence.alternatives;
  std::set<std::string> common = ancestors(id, 0);
  for (std::size_t a = 1; a < alts.size(); ++a) {
    const auto anc = ancestors(id, a);
    std::set<std::string> both;
    std::set_intersection(common.begin(), common.end(), anc.begin(), anc.end(), std::inserter(both, both.begin()));
    common = both;
  }
  std::set<std::string> mine = ancestors(id, k), out;
  std::set_difference(mine.begin(), mine.end(), common.begin(), common.end(), std::inserter(out, out.begin()));
  return out;
}

void AndOrGraph::computeEquivalences() {
  // For every OR (a task with several alternatives): the branches are what each alternative needs beyond
  // what all share; their first tasks (nothing they need lies in the branch) start equivalent paths. Two
  // first tasks are equivalent when no alternative needs both: (X | Y) & (Z | W) makes X ~ Y and Z ~ W,
  // never X ~ W.
  equivalents_.clear();
  for (const auto& t : tasks_) {
    const auto& alts = t.precedence.alternatives;
    if (alts.size() < 2) continue;
    std::vector<std::set<std::string>> anc(alts.size());
    for (std::size_t k = 0; k < alts.size(); ++k) anc[k] = ancestors(t.id, k);
    std::set<std::string> firsts;
    for (std::size_t k = 0; k < alts.size(); ++k) {
      const auto b = branch(t.id, k);
      for (const auto& c : b) {
        bool first_task = true;
        for (std::size_t a = 0; a < task(c).precedence.alternatives.size() && first_task; ++a)
          for (const auto& p : ancestors(c, a))
            if (b.count(p)) first_task = false;
        if (first_task) firsts.insert(c);
      }
    }
    for (const auto& a : firsts)
      for (const auto& b : firsts) {
        if (a == b) continue;
        bool together = false;
        for (const auto& k : anc) together |= k.count(a) && k.count(b);
        if (!together) equivalents_[a].insert(b);
      }
  }
}

const std::set<std::string>& AndOrGraph::equivalents(const std::string& id) const {
  static const std::set<std::string> kNone;
  auto it = equivalents_.find(id);
  return it == equivalents_.end() ? kNone : it->second;
}

std::set<std::string> AndOrGraph::reachable(const std::set<ActorKind>& kinds) const {
  std::set<std::string> r;
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& t : tasks_)
      if (!r.count(t.id) && kinds.count(t.actor) && t.precedence.satisfiedBy(r)) grew = r.insert(t.id).second || grew;
  }
  return r;
}

void AndOrGraph::finalize() {
  for (const auto& t : tasks_)
    for (const auto& alt : t.precedence.alternatives)
      for (const auto& p : alt)
        if (!has(p)) throw std::invalid_argument("task '" + t.id + "': precedence names unknown task '" + p + "'");
  std::vector<std::string> finals;
  for (const auto& t : tasks_)
    if (t.final) finals.push_back(t.id);
  if (finals.empty()) {
    // the unique task nothing depends on
    std::set<std::string> needed;
    for (const auto& t : tasks_)
      for (const auto& alt : t.precedence.alternatives) needed.insert(alt.begin(), alt.end());
    for (const auto& t : tasks_)
      if (!needed.count(t.id)) finals.push_back(t.id);
    if (finals.size() != 1)
      throw std::invalid_argument("mark the final task with 'final: true' (" + std::to_string(finals.size()) +
                                  " tasks have no successor)");
  }
  if (finals.size() != 1) throw std::invalid_argument("exactly one task may be final");
  final_ = finals.front();
  const auto all = reachable({ActorKind::Human, ActorKind::Robot});
  for (const auto& t : tasks_)
    if (!all.count(t.id))
      throw std::invalid_argument("task '" + t.id + "': its precedence \"" + t.precedence.toString() +
                                  "\" can never be satisfied (a cycle, or it needs such a task)");
  if (!all.count(final_)) throw std::invalid_argument("the final task '" + final_ + "' is unreachable");
  computeEquivalences();
}

std::string AndOrGraph::addChain(const std::string& failed, const std::vector<RecoveryTask>& path,
                                 const std::string& suffix) {
  // The first recovery task starts when the failed task could; each next one after the previous.
  const Precedence before = task(failed).precedence;
  std::string previous;
  for (const auto& r : path) {
    AndOrTask t;
    t.id = r.id + suffix;
    t.description = r.description;
    t.actor = r.actor;
    if (previous.empty())
      t.precedence = before;
    else
      t.precedence.alternatives = {{previous}};
    previous = t.id;
    addTask(t);
  }
  return previous;
}

void AndOrGraph::insertRestoringPath(const std::string& failed, const std::vector<RecoveryTask>& path,
                                     const std::string& suffix) {
  if (path.empty()) return;
  const std::string previous = addChain(failed, path, suffix);
  // AND: the failed task now also needs the end of the restoring path.
  AndOrTask& f = tasks_[index_.at(failed)];
  if (f.precedence.alternatives.empty()) f.precedence.alternatives = {{}};
  for (auto& alt : f.precedence.alternatives) alt.insert(previous);
  computeEquivalences();
}

void AndOrGraph::insertRecoveryPath(const std::string& failed, const std::vector<RecoveryTask>& path,
                                    const std::string& suffix) {
  if (path.empty()) return;
  const std::string previous = addChain(failed, path, suffix);
  // OR: every alternative that needed the failed task gets a twin that needs the recovery's end instead.
  for (auto& t : tasks_) {
    std::vector<std::set<std::string>> extra;
    for (const auto& alt : t.precedence.alternatives)
      if (alt.count(failed)) {
        std::set<std::string> twin = alt;
        twin.erase(failed);
        twin.insert(previous);
        extra.push_back(twin);
      }
    t.precedence.alternatives.insert(t.precedence.alternatives.end(), extra.begin(), extra.end());
  }
  if (failed == final_) final_ = previous;
  computeEquivalences();
}

namespace {

class RandomAndOr {
 public:
  RandomAndOr(unsigned seed, AndOrGraph& g) : rng_(seed), g_(g) {}
  /// A block of about `budget` tasks after `in`; returns what its successor needs.
  Precedence block(const Precedence& in, int budget) {
    if (budget <= 1) return task(in);
    const int kind = static_cast<int>(rng_() % 3);
    const int left = 1 + static_cast<int>(rng_() % static_cast<unsigned>(budget - 1));
    const Precedence a = block(in, left);
    if (kind == 0) return block(a, budget - left);  // sequence
    const Precedence b = block(in, budget - left);
    Precedence out;
    if (kind == 1) {  // AND
      for (const auto& x : a.alternatives)
        for (const auto& y : b.alternatives) {
          auto u = x;
          u.insert(y.begin(), y.end());
          out.alternatives.push_back(u);
        }
      if (out.alternatives.size() > 8) out.alternatives.resize(8);  // keep the DNF small
    } else {                                                        // OR
      out = a;
      out.alternatives.insert(out.alternatives.end(), b.alternatives.begin(), b.alternatives.end());
    }
    return out;
  }
  Precedence task(const Precedence& in, bool final = false) {
    AndOrTask t;
    t.id = "T" + std::to_string(n_++);
    t.actor = rng_() % 2 ? ActorKind::Human : ActorKind::Robot;
    t.level = t.actor == ActorKind::Human ? 1 + static_cast<int>(rng_() % 2) : 0;
    t.precedence = in;
    t.final = final;
    g_.addTask(t);
    return Precedence{{{t.id}}};
  }

 private:
  std::mt19937 rng_;
  AndOrGraph& g_;
  int n_ = 0;
};

}  // namespace

AndOrGraph randomAndOrGraph(unsigned seed, int tasks) {
  AndOrGraph g;
  g.name = "random" + std::to_string(tasks);
  RandomAndOr gen(seed, g);
  const Precedence start = gen.task({});
  gen.task(gen.block(start, std::max(1, tasks - 2)), /*final=*/true);
  g.finalize();
  return g;
}

namespace {

std::vector<RecoveryTask> readRecovery(const Field& f) {
  std::vector<RecoveryTask> out;
  for (const Field& r : f.list()) {
    r.allowKeys({"id", "description", "actor"});
    RecoveryTask t;
    t.id = r["id"].id();
    t.description = r.has("description") ? r["description"].str() : "";
    try {
      t.actor = actorKindFromString(r["actor"].str());
    } catch (const std::invalid_argument& e) {
      r["actor"].fail(e.what());
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace

AndOrGraph loadAndOrJob(const std::string& path) {
  const Field root = rossini_core::loadYamlFile(path);
  root.allowKeys({"job", "tasks"});
  AndOrGraph g;
  g.file = path;
  const Field head = root["job"];
  head.allowKeys({"name", "description", "source"});
  g.name = head["name"].str();
  const Field tasks = root["tasks"];
  for (const Field& f : tasks.list()) {
    f.allowKeys({"id", "description", "actor", "precedence", "level", "final", "recovery"});
    AndOrTask t;
    t.id = f["id"].id();
    t.description = f.has("description") ? f["description"].str() : "";
    try {
      t.actor = actorKindFromString(f["actor"].str());
    } catch (const std::invalid_argument& e) {
      f["actor"].fail(e.what());
    }
    if (f.has("precedence")) {
      try {
        t.precedence = parsePrecedence(f["precedence"].str());
      } catch (const std::invalid_argument& e) {
        f["precedence"].fail(e.what());
      }
    }
    t.level = f.has("level") ? f["level"].integer() : (t.actor == ActorKind::Human ? 1 : 0);
    if (t.level < 0) f["level"].fail("must be >= 0");
    t.final = f.has("final") && f["final"].boolean();
    if (auto r = f.optional("recovery")) {
      r->allowKeys({"restorable", "non_restorable"});
      if (r->has("restorable")) t.restorable = readRecovery((*r)["restorable"]);
      if (r->has("non_restorable")) t.non_restorable = readRecovery((*r)["non_restorable"]);
    }
    try {
      g.addTask(t);
    } catch (const std::invalid_argument& e) {
      f["id"].fail(e.what());
    }
  }
  try {
    g.finalize();
  } catch (const std::invalid_argument& e) {
    throw DescriptionError(path, "tasks", e.what());
  }
  return g;
}

}  // namespace rossini_cognitive
