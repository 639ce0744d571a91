/// @file human_monitor.h
/// Human monitoring (thesis chapters 2 and 4, ROS-free): which work areas the human occupies (isHA_i of
/// eq. 4.2) and the progress of the human's active task by open-end DTW of the wrist trajectories
/// (section 2.7: %_compl and t_res = (1 - %_compl) t_H). Positions in `world` [m], times [s].
#pragma once

#include "rossini_perception/oe_dtw.h"

#include <rossini_core/description.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace rossini_perception {

/// Joint positions of one skeleton measurement, by joint name, in `world` [m].
using JointMap = std::map<std::string, rossini_core::Vec3>;

/// The features compared by OE-DTW: both wrists relative to the pelvis, in the body frame (x = facing
/// direction, y = left, z = up; facing = the shoulder line l_shoulder - r_shoulder turned by -90 deg in
/// the floor plane). 6 values [m]: l_wrist xyz, r_wrist xyz. Invariant to where the human stands and
/// which way it faces. Returns nullopt when a needed joint is missing or the shoulders are vertical.
std::optional<Eigen::VectorXd> wristFeatures(const JointMap& joints);

/// isHA_i of eq. 4.2 with a documented boundary rule and hysteresis.
///
/// Rule: the human ENTERS area i when at least one monitored point (default l_wrist, r_wrist, neck,
/// pelvis) lies in the closed box [min, max] of the area (a point exactly on a face is inside); it
/// LEAVES when no monitored point lies in the box grown by `exit_hysteresis` on every side.
class AreaMonitor {
 public:
  struct Params {
    std::vector<std::string> points{"l_wrist", "r_wrist", "neck", "pelvis"};
    double exit_hysteresis = 0.02;  ///< [m] >= 0
  };
  AreaMonitor(std::vector<rossini_core::AreaSpec> areas, Params params);
  /// Updates the occupancy from one skeleton; returns the ids of the occupied areas in cell order.
  std::vector<std::string> update(const JointMap& joints);
  /// Forgets the occupancy (stale skeleton).
  void reset() { occupied_.clear(); }
  std::vector<std::string> occupied() const;

 private:
  std::vector<rossini_core::AreaSpec> areas_;
  Params params_;
  std::set<std::string> occupied_;
};

/// An OE-DTW reference of one task, as stored in data/references/<job>/task_<id>.txt.
struct TaskReference {
  std::string task;               ///< task id of the job
  std::string area;               ///< area id where the task is done
  double nominal_duration = 0.0;  ///< [s] t_H of the job file
  std::string source;             ///< how the reference was made
  Trajectory trajectory;          ///< wristFeatures() samples
};

/// Reads a reference file; throws std::runtime_error naming the file, the line and the reason.
TaskReference loadTaskReference(const std::string& path);
/// Writes a reference file (the format loadTaskReference reads).
void saveTaskReference(const TaskReference& reference, const std::string& path);
/// Loads every task_*.txt of a directory, by task id.
std::map<std::string, TaskReference> loadTaskReferences(const std::string& directory);

/// Progress of one task, as reported in HumanState.
struct TaskProgressEstimate {
  std::string task;
  bool active = false;
  bool started = false;           ///< the human has been seen in the task's area since it became active
  double completion = 0.0;        ///< [-] in [0, 1]
  double elapsed = 0.0;           ///< [s] since the human started working on it
  double nominal_duration = 0.0;  ///< [s] t_H
  double remaining_time = 0.0;    ///< [s] (1 - completion) t_H
};

/// Task progress by OE-DTW. The query is the wristFeatures() of the skeleton, averaged over bins of the
/// reference period (so a 240 Hz skeleton is compared at 50 Hz with less noise). A task's query starts
/// when it is active AND the human first occupies the task's area (walking there is not work); before
/// that its completion is 0 and t_res = t_H. The completion never decreases within one execution.
class TaskProgressEstimator {
 public:
  explicit TaskProgressEstimator(std::map<std::string, TaskReference> references);
  /// The scheduler's current task for the human ("" = none), at time `now` [s]. A change finishes the
  /// previous task (kept as the inactive entry of estimates()).
  void setActiveTask(const std::string& task, double now);
  /// One skeleton at time `stamp` [s] with the currently occupied areas.
  void update(double stamp, const JointMap& joints, const std::vector<std::string>& occupied_areas);
  /// Active task (if any) first, then the last finished one.
  std::vector<TaskProgressEstimate> estimates() const;
  const std::string& activeTask() const { return active_; }
  bool hasReference(const std::string& task) const { return dtw_.count(task) != 0; }

 private:
  struct Run {
    TaskProgressEstimate estimate;
    double start = 0.0;
    double bin_end = 0.0;
    Eigen::VectorXd bin_sum;
    int bin_count = 0;
  };
  std::map<std::string, TaskReference> references_;
  std::map<std::string, OpenEndDtw> dtw_;
  std::string active_;
  std::optional<Run> run_;
  std::optional<TaskProgressEstimate> finished_;
};

}  // namespace rossini_perception
