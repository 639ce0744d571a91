// gtests of ExecutionHealth: the level and message the execution layer's diagnostics give for each kind of cycle.
#include "rossini_execution/execution_health.h"

#include <gtest/gtest.h>

#include <string>

using rossini_execution::ControlOutput;
using rossini_execution::ExecutionHealth;
using rossini_execution::HoldCause;
using Level = ExecutionHealth::Level;

namespace {

ControlOutput cycle(HoldCause cause, const std::string& reason = "", double alpha = 0.0,
                    const std::string& binding = "") {
  ControlOutput out;
  out.hold_cause = cause;
  out.hold_reason = reason;
  out.scaling.alpha = alpha;
  out.scaling.binding = binding;
  return out;
}

std::string value(const ExecutionHealth::Status& s, const std::string& key) {
  for (const auto& [k, v] : s.values)
    if (k == key) return v;
  return "(missing)";
}

}  // namespace

TEST(ExecutionHealth, NoCycleYetIsAnError) {
  const ExecutionHealth h(0.1);
  const auto s = h.status(5.0, "");
  EXPECT_EQ(s.level, Level::Error);
  EXPECT_NE(s.message.find("no joint state"), std::string::npos) << s.message;
}

TEST(ExecutionHealth, EachCauseHasItsLevel) {
  ExecutionHealth h(0.1);
  h.recordCycle(cycle(HoldCause::Idle), 1.0);
  EXPECT_EQ(h.status(1.01, "").level, Level::Ok);
  EXPECT_EQ(h.status(1.01, "").message, "idle");

  h.recordCycle(cycle(HoldCause::None, "", 0.8, "iso:wrist_3_link"), 1.02);
  auto s = h.status(1.03, "task 4");
  EXPECT_EQ(s.level, Level::Ok);
  EXPECT_EQ(s.message, "running task 4, alpha 0.80 (iso:wrist_3_link)");
  EXPECT_EQ(value(s, "goal"), "task 4");

  for (const HoldCause c : {HoldCause::JointState, HoldCause::Separation, HoldCause::Shells}) {
    h.recordCycle(cycle(c, "the input is stale"), 1.04);
    s = h.status(1.05, "task 4");
    EXPECT_EQ(s.level, Level::Error) << rossini_execution::holdCauseName(c);
    EXPECT_NE(s.message.find("the input is stale"), std::string::npos) << s.message;
    EXPECT_NE(s.message.find(rossini_execution::holdCauseName(c)), std::string::npos) << s.message;
  }
  for (const HoldCause c : {HoldCause::Rs4Stop, HoldCause::Held, HoldCause::External}) {
    h.recordCycle(cycle(c, "paused"), 1.06);
    s = h.status(1.07, "task 4");
    EXPECT_EQ(s.level, Level::Warn) << rossini_execution::holdCauseName(c);
    EXPECT_EQ(s.message, "holding: paused");
  }
  ControlOutput stop = cycle(HoldCause::None, "", 0.0, "protective stop");
  stop.protective_stop = true;
  stop.protective_detail = "the envelope reaches the operator 0.05 m from the wrist; holds";
  h.recordCycle(stop, 1.08);
  s = h.status(1.09, "task 4");
  EXPECT_EQ(s.level, Level::Warn);
  EXPECT_NE(s.message.find("protective stop: the envelope reaches"), std::string::npos) << s.message;

  EXPECT_EQ(value(s, "control cycles"), "9");
  EXPECT_EQ(value(s, "cycles held: human shells"), "1");
  EXPECT_EQ(value(s, "cycles held: hold request"), "1");
  EXPECT_EQ(value(s, "protective stop cycles"), "1");
}

// The joint states stop: the last cycle gets old, and that is an error whatever the cycle said.
TEST(ExecutionHealth, AnOldLastCycleIsAnError) {
  ExecutionHealth h(0.1);
  h.recordCycle(cycle(HoldCause::None, "", 1.0, "velocity:0"), 2.0);
  EXPECT_EQ(h.status(2.09, "").level, Level::Ok);
  const auto s = h.status(2.5, "");
  EXPECT_EQ(s.level, Level::Error);
  EXPECT_NE(s.message.find("no control cycle for 0.50 s"), std::string::npos) << s.message;
}
