#include "rossini_sim/human_script.h"

#include <rossini_core/yaml_field.h>

#include <cmath>
#include <random>

namespace rossini_sim {

namespace {

using rossini_core::Field;
using rossini_core::Vec3;
using Type = HumanSegment::Type;

const std::vector<std::pair<std::string, Type>>& typeNames() {
  static const std::vector<std::pair<std::string, Type>> names = {
      {"walk_to", Type::WalkTo},    {"reach", Type::Reach},   {"work_at", Type::WorkAt}, {"stand", Type::Stand},
      {"approach", Type::Approach}, {"hinder", Type::Hinder}, {"touch", Type::Touch},    {"leave", Type::Leave}};
  return names;
}

/// A floor point [x, y] (z = 0).
Vec3 floorPoint(const Field& f) {
  const Eigen::VectorXd v = f.vector();
  if (v.size() != 2) f.fail("expected 2 numbers [x, y] (a point on the floor), got " + std::to_string(v.size()));
  return {v(0), v(1), 0.0};
}

std::string readLink(const Field& f, const HumanScriptContext& context) {
  const std::string link = f.str();
  if (!context.links.empty() && !context.links.count(link)) {
    std::string known;
    for (const auto& l : context.links) known += (known.empty() ? "" : ", ") + l;
    f.fail("unknown robot link frame '" + link + "' (known: " + known + ")");
  }
  return link;
}

double optionalPositive(const Field& f, const char* key, double fallback) {
  if (auto v = f.optional(key)) return v->positive();
  return fallback;
}

/// walk_to and stand: `arms: relax` (default, they hang) or `hold` (the wrists keep their place on the body).
bool readHoldArms(const Field& f) {
  const auto arms = f.optional("arms");
  if (!arms) return false;
  const std::string v = arms->str();
  if (v != "hold" && v != "relax") arms->fail("must be hold or relax (got '" + v + "')");
  return v == "hold";
}

HumanSegment readSegment(const Field& f, std::size_t index, const HumanScriptContext& context) {
  HumanSegment s;
  s.index = index;
  const std::string type = f["type"].str();
  bool known = false;
  for (const auto& [name, t] : typeNames())
    if (name == type) {
      s.type = t;
      known = true;
    }
  if (!known) {
    std::string allowed;
    for (const auto& entry : typeNames()) allowed += (allowed.empty() ? "" : ", ") + entry.first;
    f["type"].fail("unknown segment type '" + type + "' (allowed: " + allowed + ")");
  }
  switch (s.type) {
    case Type::WalkTo:
    case Type::Leave:
      f.allowKeys({"type", "point", "speed", "arms", "turn_rate"});
      s.point = floorPoint(f["point"]);
      s.speed = f["speed"].positive();
      s.hold_arms = readHoldArms(f);
      s.turn_rate = optionalPositive(f, "turn_rate", s.turn_rate);
      break;
    case Type::Reach: {
      f.allowKeys({"type", "wrist", "point", "speed"});
      const std::string wrist = f["wrist"].str();
      if (wrist != "l" && wrist != "r") f["wrist"].fail("must be l or r (got '" + wrist + "')");
      s.wrist = wrist[0];
      s.point = f["point"].vec3();
      s.speed = f["speed"].positive();
      break;
    }
    case Type::WorkAt: {
      f.allowKeys({"type", "area", "duration", "motion"});
      s.area = f["area"].id();
      if (!context.areas.count(s.area)) {
        std::string known;
        for (const auto& a : context.areas) known += (known.empty() ? "" : ", ") + a.first;
        f["area"].fail("unknown area '" + s.area + "' (areas of the cell: " + known + ")");
      }
      s.duration = f["duration"].positive();
      const Field m = f["motion"];
      if (m.has("task")) {  // the task's own wrist path (TaskMotion), played once over the duration
        m.allowKeys({"task", "amplitude"});
        s.motion.task = m["task"].id();
        s.motion.amplitude = m["amplitude"].nonNegative();
      } else {
        m.allowKeys({"amplitude", "period"});
        s.motion.amplitude = m["amplitude"].nonNegative();
        s.motion.period = m["period"].positive();
      }
      break;
    }
    case Type::Stand:
      f.allowKeys({"type", "duration", "arms"});
      s.duration = f["duration"].positive();
      s.hold_arms = readHoldArms(f);
      break;
    case Type::Approach:
      f.allowKeys({"type", "link", "speed", "stop_distance"});
      s.link = readLink(f["link"], context);
      s.speed = f["speed"].positive();
      s.stop_distance = f["stop_distance"].nonNegative();
      break;
    case Type::Hinder:
      f.allowKeys({"type", "point", "duration", "speed"});
      s.point = floorPoint(f["point"]);
      s.duration = f["duration"].positive();
      s.speed = optionalPositive(f, "speed", 1.0);
      break;
    case Type::Touch:
      f.allowKeys({"type", "link", "speed", "duration"});
      s.link = readLink(f["link"], context);
      s.speed = optionalPositive(f, "speed", 0.5);
      s.duration = optionalPositive(f, "duration", 1.0);
      break;
  }
  return s;
}

}  // namespace

std::string segmentTypeName(HumanSegment::Type type) {
  for (const auto& [name, t] : typeNames())
    if (t == type) return name;
  return "unknown";
}

HumanScriptContext HumanScriptContext::fromCell(const rossini_core::CellDescription& cell,
                                                const std::string& description_dir) {
  HumanScriptContext c;
  for (const auto& a : cell.areas) c.areas[a.id] = a.box;
  for (const auto& r : cell.robots) {
    const rossini_core::RobotModel model = rossini_core::loadRobotModel(description_dir, r.model);
    const rossini_core::KinematicChain chain = model.chain();
    c.links.insert(r.name + "/" + model.root_link);
    for (const auto& l : chain.linkNames()) c.links.insert(r.name + "/" + l);
  }
  return c;
}

HumanScript HumanScript::load(const std::string& path, const HumanScriptContext& context) {
  const Field root = rossini_core::loadYamlFile(path);
  root.allowKeys({"start", "seed", "variation", "segments", "interrupts"});
  HumanScript s;
  s.file = path;
  const Field start = root["start"];
  start.allowKeys({"position", "yaw"});
  s.start_position = floorPoint(start["position"]);
  s.start_yaw = start.has("yaw") ? start["yaw"].number() : 0.0;
  if (auto seed = root.optional("seed")) {
    const int value = seed->integer();
    if (value < 0) seed->fail("must be >= 0");
    s.seed = static_cast<std::uint32_t>(value);
  }
  if (auto variation = root.optional("variation")) {
    s.variation = variation->nonNegative();
    if (s.variation >= 1.0) variation->fail("must be below 1 (a fraction of each speed and duration)");
  }
  const auto segments = root["segments"].list();
  if (segments.empty()) root["segments"].fail("a script needs at least one segment");
  for (std::size_t i = 0; i < segments.size(); ++i) s.segments.push_back(readSegment(segments[i], i, context));
  if (auto interrupts = root.optional("interrupts")) {
    for (const Field& f : interrupts->list()) {
      f.allowKeys({"when_robot_starts", "segments"});
      HumanInterrupt in;
      in.when_robot_starts = f["when_robot_starts"].id();
      const auto list = f["segments"].list();
      if (list.empty()) f["segments"].fail("an interrupt needs at least one segment");
      for (std::size_t i = 0; i < list.size(); ++i) in.segments.push_back(readSegment(list[i], i, context));
      s.interrupts.push_back(std::move(in));
    }
  }
  return s;
}

HumanScript HumanScript::varied() const {
  HumanScript out = *this;
  if (variation <= 0.0) return out;
  std::mt19937 engine(seed);
  // mt19937's output sequence is fixed by the standard (unlike the distributions), so the scaling is
  // reproducible across standard libraries.
  auto scale = [&]() { return 1.0 + variation * (2.0 * (static_cast<double>(engine()) / 4294967295.0) - 1.0); };
  for (auto& seg : out.segments) {
    seg.speed *= scale();
    seg.duration *= scale();
    seg.motion.period *= scale();
  }
  return out;
}

}  // namespace rossini_sim
