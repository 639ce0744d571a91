/// @file human_script.h
/// The timed script that drives the simulated human (schema in the package README). Loading validates
/// the whole file and throws rossini_core::DescriptionError naming the file, the key path with the
/// segment index ("segments[3].speed") and the reason. Units: [m], [m/s], [s], [rad]; points in `world`.
#pragma once

#include "rossini_sim/task_motion.h"

#include <rossini_core/description.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace rossini_sim {

inline constexpr double kDefaultTurnRate = 4.0;  ///< [rad/s] how fast a walking human turns toward where he goes

/// What a script may refer to: the cell's areas and the robot link frames ("<robot>/<link>").
struct HumanScriptContext {
  std::map<std::string, rossini_core::Aabb> areas;  ///< area id -> box in `world`
  std::set<std::string> links;                      ///< valid TF frames for approach / touch; empty = not checked

  /// Areas of a cell; links of every robot instance of the cell ("<robot>/<link>", root link included).
  static HumanScriptContext fromCell(const rossini_core::CellDescription& cell, const std::string& description_dir);
};

/// Wrist motion while working: by default a sinusoid of the wrists along the human's left-right axis; with a
/// `task`, that task's own non-periodic path (TaskMotion), played once over the work time.
struct WristMotion {
  double amplitude = 0.0;  ///< [m] >= 0
  double period = 1.0;     ///< [s] > 0 (sinusoid)
  std::string task;        ///< non-empty: TaskMotion(task, amplitude, variation)
  TaskMotionVariation variation;
  /// [s] the task motion is played over this time; <= 0: over the segment's duration.
  double work_time = 0.0;
  /// [s] simulator time at which the task motion ends (the operator's plan: the work then takes the time left
  /// after walking, at least HumanSimulator::kMinWorkTime); < 0: not set, work_time applies.
  double end_time = -1.0;
};

/// One timed segment of the script. Which fields are meaningful depends on the type.
struct HumanSegment {
  enum class Type { WalkTo, Reach, WorkAt, Stand, Approach, Hinder, Touch, Leave };
  Type type = Type::Stand;
  std::size_t index = 0;  ///< position in the script (for messages)
  rossini_core::Vec3 point =
      rossini_core::Vec3::Zero();       ///< [m] walk_to, hinder, leave: floor point (z = 0); reach: wrist target
  double speed = 1.0;                   ///< [m/s] walking speed, or wrist speed for reach and touch
  double duration = 0.0;                ///< [s] work_at, stand, hinder (after arriving), touch (contact time)
  char wrist = 'r';                     ///< reach: 'l' or 'r'
  std::string area;                     ///< work_at: area id
  WristMotion motion;                   ///< work_at
  std::string link;                     ///< approach, touch: robot link frame "<robot>/<link>"
  double stop_distance = 0.0;           ///< [m] approach: horizontal distance to the link at which the human stops
  bool hold_arms = false;               ///< walk_to, leave, stand: the wrists keep their place on the body (carrying)
  double turn_rate = kDefaultTurnRate;  ///< [rad/s] walk_to, leave: how fast the body turns toward where it goes
};

/// Segments the human plays when the robot starts a given task (only with human_sim's ~follow_tasks, where the
/// scheduler drives the human): the human interrupts his current task, plays them, then resumes that task.
/// Each interrupt fires once, on the first start of its task. Its segments are not varied.
struct HumanInterrupt {
  std::string when_robot_starts;       ///< task id (of the cell's task database)
  std::vector<HumanSegment> segments;  ///< at least one
};

/// A loaded and validated script.
struct HumanScript {
  std::string file;
  rossini_core::Vec3 start_position = rossini_core::Vec3::Zero();  ///< [m] on the floor (z = 0) in `world`
  double start_yaw = 0.0;  ///< [rad] heading (the human faces +x of its own frame)
  std::uint32_t seed = 0;  ///< seed of the variation
  double variation = 0.0;  ///< [-] fraction in [0, 1): speeds and timings are scaled by 1 + variation * U(-1, 1)
  std::vector<HumanSegment> segments;
  std::vector<HumanInterrupt> interrupts;  ///< key `interrupts` (optional)

  /// Loads and validates a script file against the context (area ids, link frames).
  static HumanScript load(const std::string& path, const HumanScriptContext& context);
  /// Copy with every speed, duration and motion period scaled by 1 + variation * u, u uniform in
  /// [-1, 1] drawn from a std::mt19937 seeded with `seed` (the same seed gives the same script).
  HumanScript varied() const;
};

/// Script segment type name as written in the file ("walk_to", ...).
std::string segmentTypeName(HumanSegment::Type type);

}  // namespace rossini_sim
