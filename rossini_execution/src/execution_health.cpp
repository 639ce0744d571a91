#include "rossini_execution/execution_health.h"

#include <cstdio>

namespace rossini_execution {

const char* holdCauseName(HoldCause cause) {
  switch (cause) {
    case HoldCause::None: return "none";
    case HoldCause::JointState: return "joint state";
    case HoldCause::Separation: return "RS4 separation";
    case HoldCause::Rs4Stop: return "RS4 stop";
    case HoldCause::Shells: return "human shells";
    case HoldCause::Idle: return "idle";
    case HoldCause::Held: return "held by the planner";
    case HoldCause::External: return "hold request";
  }
  return "unknown";
}

void ExecutionHealth::recordCycle(const ControlOutput& out, double wall) {
  have_cycle_ = true;
  last_wall_ = wall;
  last_.hold_cause = out.hold_cause;
  last_.hold_reason = out.hold_reason;
  last_.protective_stop = out.protective_stop;
  last_.protective_detail = out.protective_detail;
  last_.alpha = out.scaling.alpha;
  last_.binding = out.scaling.binding;
  ++cycles_;
  ++held_cycles_.at(static_cast<std::size_t>(out.hold_cause));
  if (out.protective_stop) ++protective_stop_cycles_;
}

ExecutionHealth::Status ExecutionHealth::status(double wall, const std::string& goal) const {
  Status s;
  const auto number = [](double v, const char* format) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return std::string(buf);
  };
  s.values.emplace_back("goal", goal.empty() ? "none" : goal);
  s.values.emplace_back("control cycles", std::to_string(cycles_));
  for (std::size_t c = 0; c < kCauses; ++c) {
    const auto cause = static_cast<HoldCause>(c);
    if (cause != HoldCause::None && cause != HoldCause::Idle)
      s.values.emplace_back(std::string("cycles held: ") + holdCauseName(cause), std::to_string(held_cycles_[c]));
  }
  s.values.emplace_back("protective stop cycles", std::to_string(protective_stop_cycles_));
  if (!have_cycle_) {
    s.level = Level::Error;
    s.message = "no control cycle yet: no joint state received";
    return s;
  }
  const double age = wall - last_wall_;
  s.values.emplace_back("last cycle age [s]", number(age, "%.3f"));
  s.values.emplace_back("alpha", number(last_.alpha, "%.3f"));
  s.values.emplace_back("binding", last_.binding);
  s.values.emplace_back("hold reason", last_.hold_reason);
  if (age > input_timeout_) {
    s.level = Level::Error;
    s.message = "no control cycle for " + number(age, "%.2f") + " s (input_timeout " + number(input_timeout_, "%.2f") +
                " s): no joint states";
    return s;
  }
  switch (last_.hold_cause) {
    case HoldCause::JointState:
    case HoldCause::Separation:
    case HoldCause::Shells:
      s.level = Level::Error;
      s.message = std::string("holding: ") + holdCauseName(last_.hold_cause) + ": " + last_.hold_reason;
      return s;
    case HoldCause::Rs4Stop:
    case HoldCause::Held:
    case HoldCause::External:
      s.level = Level::Warn;
      s.message = std::string("holding: ") + last_.hold_reason;
      return s;
    case HoldCause::Idle: s.message = goal.empty() ? "idle" : "idle, goal " + goal + " between trajectories"; return s;
    case HoldCause::None: break;
  }
  if (last_.protective_stop) {
    s.level = Level::Warn;
    s.message = "protective stop: " + last_.protective_detail;
    return s;
  }
  s.message = (goal.empty() ? std::string("moving") : "running " + goal) + ", alpha " + number(last_.alpha, "%.2f") +
              (last_.binding.empty() ? "" : " (" + last_.binding + ")");
  return s;
}

}  // namespace rossini_execution
