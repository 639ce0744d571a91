#include "rossini_sim/human_script.h"
#include "rossini_sim/human_simulator.h"

#include <rossini_core/description.h>
#include <rossini_core/yaml_field.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

namespace {

using rossini_core::DescriptionError;
using rossini_core::Vec3;
using rossini_sim::HumanScript;
using rossini_sim::HumanScriptContext;
using rossini_sim::HumanSimulator;

const std::string kCell = std::string(SIM_TEST_DIR) + "/cells/sim_test_cell.yaml";

HumanScriptContext context() {
  static const HumanScriptContext c =
      HumanScriptContext::fromCell(rossini_core::loadCell(kCell, ROSSINI_DESCRIPTION_DIR), ROSSINI_DESCRIPTION_DIR);
  return c;
}

rossini_core::HumanModel humanModel() {
  return rossini_core::loadHumanModel(std::string(ROSSINI_DESCRIPTION_DIR) + "/human/human.yaml");
}

std::string writeScript(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

/// Expects loading to fail with a message naming the file, the key and the reason.
void expectError(const std::string& name, const std::string& text, const std::string& key, const std::string& reason) {
  const std::string path = writeScript(name, text);
  try {
    HumanScript::load(path, context());
    FAIL() << name << ": no error";
  } catch (const DescriptionError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

const char* kHeader =
    "start: {position: [2.0, 0.0], yaw: 3.14159}\nsegments:\n  - {type: walk_to, point: [1.5, 0.0], speed: 1.0}\n";

TEST(HumanScript, ValidationNamesFileSegmentAndField) {
  expectError("unknown_type", std::string(kHeader) + "  - {type: dance, duration: 2}\n", "segments[1].type",
              "unknown segment type 'dance'");
  expectError("missing_speed", std::string(kHeader) + "  - {type: walk_to, point: [1.0, 0.0]}\n", "segments[1].speed",
              "missing required key");
  expectError("unknown_area",
              std::string(kHeader) + "  - {type: work_at, area: 7, duration: 3, motion: {amplitude: 0.1, period: 1}}\n",
              "segments[1].area", "unknown area '7'");
  expectError("bad_wrist", std::string(kHeader) + "  - {type: reach, wrist: x, point: [1, 0, 1], speed: 0.5}\n",
              "segments[1].wrist", "must be l or r");
  expectError("unknown_link",
              std::string(kHeader) + "  - {type: approach, link: arm/nose, speed: 1, stop_distance: 0.5}\n",
              "segments[1].link", "unknown robot link frame 'arm/nose'");
  expectError("typo", std::string(kHeader) + "  - {type: stand, duraton: 2}\n", "segments[1].duraton", "unknown key");
  expectError("negative_duration", std::string(kHeader) + "  - {type: stand, duration: -1}\n", "segments[1].duration",
              "must be > 0");
  expectError("missing_motion", std::string(kHeader) + "  - {type: work_at, area: 1, duration: 3}\n",
              "segments[1].motion", "missing required key");
  expectError("floor_point", std::string(kHeader) + "  - {type: leave, point: [1, 0, 1], speed: 1}\n",
              "segments[1].point", "expected 2 numbers");
  expectError("variation", std::string("variation: 1.5\n") + kHeader, "variation", "must be below 1");
  expectError("no_segments", "start: {position: [0, 0]}\nsegments: []\n", "segments", "at least one segment");
  expectError(
      "interrupt_segment",
      std::string(kHeader) + "interrupts:\n  - {when_robot_starts: 4, segments: [{type: hinder, point: [1, 0]}]}\n",
      "interrupts[0].segments[0].duration", "missing required key");
  expectError("interrupt_empty", std::string(kHeader) + "interrupts:\n  - {when_robot_starts: 4, segments: []}\n",
              "interrupts[0].segments", "at least one segment");
  expectError("interrupt_key",
              std::string(kHeader) + "interrupts:\n  - {when: 4, segments: [{type: stand, duration: 1}]}\n",
              "interrupts[0].when", "unknown key");
}

TEST(HumanScript, InterruptsAreReadInOrder) {
  const HumanScript s = HumanScript::load(
      writeScript("interrupts", std::string(kHeader) +
                                    "interrupts:\n"
                                    "  - {when_robot_starts: 4, segments: [{type: hinder, point: [1.0, 0.2], duration: "
                                    "15}, {type: stand, duration: 1}]}\n"
                                    "  - {when_robot_starts: '9', segments: [{type: stand, duration: 2}]}\n"),
      context());
  ASSERT_EQ(s.interrupts.size(), 2u);
  EXPECT_EQ(s.interrupts[0].when_robot_starts, "4");
  ASSERT_EQ(s.interrupts[0].segments.size(), 2u);
  EXPECT_EQ(s.interrupts[0].segments[0].type, rossini_sim::HumanSegment::Type::Hinder);
  EXPECT_DOUBLE_EQ(s.interrupts[0].segments[0].duration, 15.0);
  EXPECT_EQ(s.interrupts[1].when_robot_starts, "9");
}

TEST(HumanScript, SampleLabScriptIsValidForTheLabCell) {
  const std::string lab = std::string(ROSSINI_DESCRIPTION_DIR) + "/cells/lab.yaml";
  ASSERT_TRUE(std::ifstream(lab).good()) << lab << " is missing";
  const auto cell = rossini_core::loadCell(lab, ROSSINI_DESCRIPTION_DIR);
  const HumanScript s = HumanScript::load(std::string(SIM_TEST_DIR) + "/../humans/lab_walk_in.yaml",
                                          HumanScriptContext::fromCell(cell, ROSSINI_DESCRIPTION_DIR));
  EXPECT_GE(s.segments.size(), 3u);
}

/// Plays a script to its end (at most 120 s) at 240 Hz; returns the segment end times.
std::vector<double> playToEnd(HumanSimulator& sim, const HumanSimulator::LinkLookup& links) {
  for (int i = 0; i < 240 * 120 && !sim.finished(); ++i) sim.step(1.0 / 240.0, links);
  return sim.segmentEndTimes();
}

std::vector<double> play(const HumanScript& script, const HumanSimulator::LinkLookup& links) {
  HumanSimulator sim(humanModel(), script, context().areas);
  return playToEnd(sim, links);
}

const HumanSimulator::LinkLookup kNoLinks = [](const std::string&) { return std::optional<Vec3>(); };

TEST(HumanSimulator, NominalTimingsFollowSpeedsAndDurations) {
  const std::string path =
      writeScript("nominal",
                  "start: {position: [2.0, 0.0], yaw: 3.14159265}\n"
                  "segments:\n"
                  "  - {type: walk_to, point: [1.0, 0.0], speed: 0.5}\n"
                  "  - {type: stand, duration: 1.5}\n"
                  "  - {type: work_at, area: 1, duration: 2.0, motion: {amplitude: 0.05, period: 1.0}}\n"
                  "  - {type: leave, point: [2.5, 1.0], speed: 1.0}\n");
  HumanSimulator sim(humanModel(), HumanScript::load(path, context()).varied(), context().areas);
  const auto times = playToEnd(sim, kNoLinks);
  ASSERT_EQ(times.size(), 4u);
  EXPECT_NEAR(times[0], 2.0, 1.5 / 240.0);
  EXPECT_NEAR(times[1] - times[0], 1.5, 1.5 / 240.0);
  EXPECT_NEAR(times[2] - times[1], 2.0, 1.5 / 240.0);
  EXPECT_NEAR(times[3] - times[2], std::hypot(1.5, 1.0), 1.5 / 240.0);
  EXPECT_NEAR((sim.position() - Vec3(2.5, 1.0, 0.0)).norm(), 0.0, 1e-9);
}

TEST(HumanSimulator, SeedVariesAndReproducesTimings) {
  const std::string text =
      "start: {position: [2.0, 0.0], yaw: 3.14159265}\nseed: 1\nvariation: 0.2\nsegments:\n"
      "  - {type: walk_to, point: [1.0, 0.0], speed: 0.5}\n"
      "  - {type: stand, duration: 1.5}\n"
      "  - {type: work_at, area: 1, duration: 2.0, motion: {amplitude: 0.05, period: 1.0}}\n";
  HumanScript script = HumanScript::load(writeScript("seeded", text), context());
  const auto first = play(script.varied(), kNoLinks);
  const auto again = play(script.varied(), kNoLinks);
  script.seed = 2;
  const auto other = play(script.varied(), kNoLinks);
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first, again);
  ASSERT_EQ(other.size(), 3u);
  EXPECT_NE(first, other);
  // Every segment stays within +-20 % of its nominal length (plus one step).
  const double nominal[3] = {2.0, 1.5, 2.0};
  for (const auto* run : {&first, &other})
    for (std::size_t i = 0; i < 3; ++i) {
      const double length = (*run)[i] - (i ? (*run)[i - 1] : 0.0);
      EXPECT_GE(length, nominal[i] * 0.8 - 2.0 / 240.0) << i;
      EXPECT_LE(length, nominal[i] / 0.8 + 2.0 / 240.0) << i;
    }
}

TEST(HumanSimulator, ReachMovesTheWristAndKeepsLimbLengths) {
  const std::string path = writeScript("reach",
                                       "start: {position: [1.5, 0.0], yaw: 3.14159265}\nsegments:\n"
                                       "  - {type: reach, wrist: r, point: [1.1, 0.1, 1.1], speed: 0.5}\n");
  HumanSimulator sim(humanModel(), HumanScript::load(path, context()), context().areas);
  playToEnd(sim, kNoLinks);
  ASSERT_TRUE(sim.finished());
  const auto& model = sim.model();
  const auto joints = sim.jointPositions();
  const auto neutral = model.neutralPositions();
  EXPECT_NEAR((joints[model.jointIndex("r_wrist")] - Vec3(1.1, 0.1, 1.1)).norm(), 0.0, 1e-9);
  for (const auto& [a, b] : {std::pair<const char*, const char*>{"r_shoulder", "r_elbow"},
                             {"r_elbow", "r_wrist"},
                             {"r_wrist", "r_hand"},
                             {"l_shoulder", "l_elbow"}})
    EXPECT_NEAR((joints[model.jointIndex(a)] - joints[model.jointIndex(b)]).norm(),
                (neutral[model.jointIndex(a)] - neutral[model.jointIndex(b)]).norm(), 1e-9)
        << a << "-" << b;
  EXPECT_EQ(sim.capsules().size(), model.capsules.size());
}

TEST(HumanSimulator, HeldArmsKeepTheWristOnTheBodyWhileStandingAndWalking) {
  // Reach, hold 1 s, carry 1 m along +x (facing it), then stand with the arms relaxed.
  const std::string path = writeScript("hold",
                                       "start: {position: [0.0, 0.0], yaw: 0.0}\nsegments:\n"
                                       "  - {type: reach, wrist: r, point: [0.35, -0.2, 1.15], speed: 0.5}\n"
                                       "  - {type: stand, duration: 1.0, arms: hold}\n"
                                       "  - {type: walk_to, point: [1.0, 0.0], speed: 0.5, arms: hold}\n"
                                       "  - {type: stand, duration: 2.0}\n");
  HumanSimulator sim(humanModel(), HumanScript::load(path, context()), context().areas);
  const std::size_t wrist = sim.model().jointIndex("r_wrist");
  for (int i = 0; i < 240 * 6 && sim.segmentIndex() < 3; ++i) {
    sim.step(1.0 / 240.0, kNoLinks);
    if (sim.segmentIndex() >= 1) {
      const Vec3 w = sim.jointPositions()[wrist];
      ASSERT_NEAR(w.z(), 1.15, 1e-9) << "held wrist dropped at t " << sim.time();
      ASSERT_NEAR(w.y(), -0.2, 1e-9);
      ASSERT_NEAR(w.x() - sim.position().x(), 0.35, 1e-9) << "held wrist left the body at t " << sim.time();
    }
  }
  ASSERT_EQ(sim.segmentIndex(), 3u);
  EXPECT_NEAR(sim.position().x(), 1.0, 1e-9);
  playToEnd(sim, kNoLinks);
  EXPECT_LT(sim.jointPositions()[wrist].z(), 1.0) << "relaxed, the wrist should hang again";
  const auto bad = writeScript("bad_arms", std::string(kHeader) + "  - {type: stand, duration: 1, arms: up}\n");
  EXPECT_THROW(HumanScript::load(bad, context()), rossini_core::DescriptionError);
}

TEST(HumanSimulator, TurnRateBoundsHowFastAWalkTurnsTheBody) {
  // A quarter turn to the left: at the default 4 rad/s it is done in 0.39 s; with turn_rate 1 it takes 1.57 s, while
  // the walk still goes straight to its point (he side-steps while he turns, e.g. with a load in his hands).
  const std::string path = writeScript("turn_rate",
                                       "start: {position: [0.0, 0.0], yaw: 0.0}\nsegments:\n"
                                       "  - {type: walk_to, point: [0.0, 2.0], speed: 0.5, turn_rate: 1.0}\n"
                                       "  - {type: walk_to, point: [2.0, 2.0], speed: 0.5}\n");
  HumanSimulator sim(humanModel(), HumanScript::load(path, context()), context().areas);
  double max_rate = 0.0, previous = sim.yaw();
  const double dt = 1.0 / 240.0;
  while (sim.time() < 1.0 - 1e-9) {
    sim.step(dt, kNoLinks);
    max_rate = std::max(max_rate, std::abs(sim.yaw() - previous) / dt);
    previous = sim.yaw();
  }
  EXPECT_NEAR(sim.yaw(), 1.0, 1e-6) << "turned at other than 1 rad/s";
  EXPECT_LE(max_rate, 1.0 + 1e-6);
  EXPECT_NEAR(sim.position().x(), 0.0, 1e-9) << "the walk left its straight line while turning";
  EXPECT_NEAR(sim.position().y(), 0.5, 1e-6);
  while (sim.segmentIndex() < 1) sim.step(dt, kNoLinks);
  const double start = sim.time();
  while (sim.yaw() > 1e-6 && sim.time() < start + 1.0) sim.step(dt, kNoLinks);
  EXPECT_NEAR(sim.time() - start, (M_PI / 2.0) / HumanSimulator::kTurnRate, 2.0 * dt)
      << "the next segment should turn at the default rate";
  expectError("bad_turn_rate", std::string(kHeader) + "  - {type: walk_to, point: [1, 0], speed: 1, turn_rate: 0}\n",
              "segments[1].turn_rate", "must be > 0");
}

TEST(HumanSimulator, ApproachStopsAtTheStopDistanceAndTouchReachesTheLink) {
  const Vec3 link(0.3, 0.0, 1.2);
  const HumanSimulator::LinkLookup links = [&](const std::string& name) {
    return name == "arm/wrist_3_link" ? std::optional<Vec3>(link) : std::nullopt;
  };
  const std::string approach =
      writeScript("approach",
                  "start: {position: [2.5, 0.0]}\nsegments:\n"
                  "  - {type: approach, link: arm/wrist_3_link, speed: 1.0, stop_distance: 0.8}\n");
  HumanSimulator walker(humanModel(), HumanScript::load(approach, context()), context().areas);
  playToEnd(walker, links);
  ASSERT_TRUE(walker.finished());
  EXPECT_NEAR(std::hypot(walker.position().x() - link.x(), walker.position().y() - link.y()), 0.8, 1e-6);

  const std::string touch = writeScript("touch",
                                        "start: {position: [2.5, 0.0]}\nsegments:\n"
                                        "  - {type: touch, link: arm/wrist_3_link, speed: 0.5, duration: 0.5}\n");
  HumanSimulator toucher(humanModel(), HumanScript::load(touch, context()), context().areas);
  playToEnd(toucher, links);
  ASSERT_TRUE(toucher.finished());
  const auto joints = toucher.jointPositions();
  EXPECT_NEAR((joints[toucher.model().jointIndex("r_wrist")] - link).norm(), 0.0, 1e-6);
}

TEST(HumanSimulator, ApproachWaitsForAnUnknownLink) {
  const std::string path =
      writeScript("waits",
                  "start: {position: [2.5, 0.0]}\nsegments:\n"
                  "  - {type: approach, link: arm/wrist_3_link, speed: 1.0, stop_distance: 0.5}\n");
  HumanSimulator sim(humanModel(), HumanScript::load(path, context()), context().areas);
  for (int i = 0; i < 240; ++i) sim.step(1.0 / 240.0, kNoLinks);
  EXPECT_FALSE(sim.finished());
  EXPECT_EQ(sim.position(), Vec3(2.5, 0.0, 0.0));
}

TEST(HumanSimulator, WorkAtMovesTheWristsPeriodically) {
  const std::string path =
      writeScript("work",
                  "start: {position: [1.3, 0.0], yaw: 3.14159265}\nsegments:\n"
                  "  - {type: work_at, area: 1, duration: 4.0, motion: {amplitude: 0.1, period: 1.0}}\n");
  HumanSimulator sim(humanModel(), HumanScript::load(path, context()), context().areas);
  const std::size_t wrist = sim.model().jointIndex("r_wrist");
  double min_y = 1e9, max_y = -1e9;
  for (int i = 0; i < 240 * 4; ++i) {
    sim.step(1.0 / 240.0, kNoLinks);
    if (i > 240 * 2) {
      const double y = sim.jointPositions()[wrist].y();
      min_y = std::min(min_y, y);
      max_y = std::max(max_y, y);
    }
  }
  // The wrist oscillates over about twice the amplitude along the human's left-right axis (world y).
  EXPECT_NEAR(max_y - min_y, 0.2, 0.03);
  EXPECT_TRUE(sim.finished());
}

}  // namespace

TEST(HumanSimulator, ReplacedSegmentsArePlayedFromTheCurrentPose) {
  const std::string path = writeScript("replace", std::string(kHeader) + "  - {type: stand, duration: 100}\n");
  HumanSimulator sim(humanModel(), HumanScript::load(path, context()), context().areas);
  for (int i = 0; i < 240; ++i) sim.step(1.0 / 240, [](const std::string&) { return std::nullopt; });
  ASSERT_EQ(sim.segmentIndex(), 1u) << "standing after the first walk";
  const Vec3 before = sim.position();
  rossini_sim::HumanSegment walk;
  walk.type = rossini_sim::HumanSegment::Type::WalkTo;
  walk.point = Vec3(before.x(), before.y() + 1.0, 0.0);
  walk.speed = 0.5;
  sim.replaceSegments({walk});
  EXPECT_EQ(sim.segmentIndex(), 0u);
  sim.step(1.0 / 240, [](const std::string&) { return std::nullopt; });
  EXPECT_LT((sim.position() - before).norm(), 0.5 / 240 + 1e-9) << "no jump: the walk starts where the human stands";
  for (int i = 0; i < 240 * 3; ++i) sim.step(1.0 / 240, [](const std::string&) { return std::nullopt; });
  EXPECT_TRUE(sim.finished());
  EXPECT_NEAR((sim.position() - walk.point).norm(), 0.0, 1e-6);
  rossini_sim::HumanSegment work;
  work.type = rossini_sim::HumanSegment::Type::WorkAt;
  work.area = "no_such_area";
  EXPECT_THROW(sim.replaceSegments({work}), std::invalid_argument);
}

TEST(TaskMotion, EachTaskHasItsOwnPathFromAndBackToTheWorkPose) {
  const rossini_sim::TaskMotion a("4", 0.12), again("4", 0.12), b("5", 0.12);
  EXPECT_TRUE(a.offsets(0.0).first.isZero() && a.offsets(1.0).second.isZero());
  double differs = 0.0, same = 0.0;
  for (double s = 0.0; s <= 1.0; s += 0.01) {
    same = std::max(same, (a.offsets(s).first - again.offsets(s).first).norm());
    differs = std::max(differs, (a.offsets(s).first - b.offsets(s).first).norm());
    EXPECT_LE(a.offsets(s).first.norm(), 0.12 * std::sqrt(1.5) + 1e-9);
    EXPECT_LE(std::abs(a.offsets(s).first.y()), 0.06 + 1e-9);
  }
  EXPECT_EQ(same, 0.0);
  EXPECT_GT(differs, 0.05);
  EXPECT_THROW(rossini_sim::TaskMotion("4", -0.1), std::invalid_argument);
  rossini_sim::TaskMotionVariation too_many;
  too_many.pauses = 5;
  too_many.pause_share = 0.2;
  EXPECT_THROW(rossini_sim::TaskMotion("4", 0.1, too_many), std::invalid_argument);
}

TEST(TaskMotion, VariationWarpsTimeAndStopsButKeepsThePath) {
  rossini_sim::TaskMotionVariation v;
  v.speed = 0.25;
  v.pauses = 2;
  bool some_stop = false, some_warp = false;
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    v.seed = seed;
    const rossini_sim::TaskMotion nominal("7", 0.12), varied("7", 0.12, v);
    double previous = 0.0, flat = 0.0;
    for (int i = 0; i <= 1000; ++i) {
      const double s = i / 1000.0, p = varied.pathProgress(s);
      ASSERT_GE(p, previous - 1e-12) << "the path never runs backwards";
      if (i > 0 && p == previous) flat += 0.001;
      some_warp = some_warp || std::abs(p - nominal.pathProgress(s)) > 0.02;
      previous = p;
    }
    EXPECT_DOUBLE_EQ(varied.pathProgress(1.0), 1.0);
    // Same path (no amplitude variation): the nominal motion's phase is its progress, so where the varied motion is
    // at progress p, its wrists are where the nominal ones are at phase p.
    for (double s : {0.2, 0.5, 0.8})
      EXPECT_LT((varied.offsets(s).first - nominal.offsets(varied.pathProgress(s)).first).norm(), 1e-9);
    some_stop = some_stop || flat >= v.pause_share - 0.002;
  }
  EXPECT_TRUE(some_stop) << "no execution stopped";
  EXPECT_TRUE(some_warp) << "no execution differed in timing";
}

TEST(HumanSimulator, TaskMotionEndsAtThePlannedTime) {
  const auto ctx = context();
  HumanScript script;
  script.start_position = Vec3(2.0, 0.0, 0.0);
  rossini_sim::HumanSegment walk;
  walk.type = rossini_sim::HumanSegment::Type::WalkTo;
  walk.point = Vec3(1.0, 0.0, 0.0);
  walk.speed = 1.0;
  rossini_sim::HumanSegment work;
  work.type = rossini_sim::HumanSegment::Type::WorkAt;
  work.area = ctx.areas.begin()->first;
  work.duration = 1e9;
  work.motion.task = "3";
  work.motion.amplitude = 0.1;
  work.motion.end_time = 6.0;
  script.segments = {walk, work};
  HumanSimulator sim(humanModel(), script, ctx.areas);
  const auto none = [](const std::string&) { return std::optional<Vec3>(); };
  EXPECT_FALSE(sim.taskProgress());
  double arrived = -1.0;
  while (sim.time() < 7.0) {
    sim.step(0.01, none);
    if (arrived < 0.0 && sim.segmentIndex() == 1) arrived = sim.time();
    if (sim.time() < 5.9 && sim.taskProgress()) {
      EXPECT_LT(*sim.taskProgress(), 1.0);
    }
  }
  ASSERT_GT(arrived, 0.5);
  ASSERT_TRUE(sim.taskProgress());
  EXPECT_DOUBLE_EQ(*sim.taskProgress(), 1.0) << "the motion is over at end_time and the human holds the work pose";
}
