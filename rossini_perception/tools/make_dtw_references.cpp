// make_dtw_references: makes the OE-DTW reference of every task of a job from the human simulator's
// work_at template (rossini_sim::HumanSimulator, no noise, no variation): the human stands at the task's
// human_location of the cell, works at the task's area for t_H (the job's human time) with the task's own wrist
// path (rossini_sim::TaskMotion, the motion human_sim plays in the compositions, at the same amplitude), and
// wristFeatures() is averaged over 1 / rate bins exactly as TaskProgressEstimator does.
// Like the estimator's query, the reference starts when the human first occupies the task's area
// (AreaMonitor with its default rule), i.e. after the wrists have reached into the area box.
//
// usage: make_dtw_references <job.yaml> <cell.yaml> <description_dir> <out_dir> [amplitude 0.12] [rate 50]
// (amplitude = human_sim's ~motion_amplitude). Tasks with t_H >= 999 s get no reference.
#include "rossini_perception/human_monitor.h"

#include <rossini_sim/human_simulator.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

using rossini_perception::JointMap;

constexpr double kNeverHumanTime = 999.0;  ///< [s] t_H that marks a task the operator never does

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: make_dtw_references <job.yaml> <cell.yaml> <description_dir> <out_dir> [amplitude] [rate]\n";
    return 2;
  }
  try {
    const std::string job_file = argv[1], cell_file = argv[2], description_dir = argv[3], out_dir = argv[4];
    const double amplitude = argc > 5 ? std::stod(argv[5]) : 0.12;
    const double rate = argc > 6 ? std::stod(argv[6]) : 50.0;
    const double sim_rate = 240.0;
    const auto cell = rossini_core::loadCell(cell_file, description_dir);
    const auto model = rossini_core::loadHumanModel(description_dir + "/human/human.yaml");
    std::map<std::string, rossini_core::Aabb> areas;
    for (const auto& a : cell.areas) areas[a.id] = a.box;
    const YAML::Node job = YAML::LoadFile(job_file);
    std::filesystem::create_directories(out_dir);
    for (const auto& t : job["tasks"]) {
      const std::string id = t["id"].as<std::string>();
      const double t_h = t["human"]["time"].as<double>();
      // The thesis' tables give t_H = 999 s for a task the operator is never to do (the Schindler buttons): the
      // monitor is never asked to follow it, and its area may be out of the operator's reach.
      if (t_h >= kNeverHumanTime) {
        std::cout << "task " << id << ": skipped (t_H " << t_h << " s: not an operator's task)\n";
        continue;
      }
      const auto& goals = cell.task(id);
      rossini_sim::HumanScript script;
      script.file = "<make_dtw_references>";
      script.start_position = rossini_core::Vec3(goals.human_location.x(), goals.human_location.y(), 0.0);
      const rossini_core::Vec3 centre = 0.5 * (areas.at(goals.area).min + areas.at(goals.area).max);
      script.start_yaw = std::atan2(centre.y() - script.start_position.y(), centre.x() - script.start_position.x());
      rossini_sim::HumanSegment work;
      work.type = rossini_sim::HumanSegment::Type::WorkAt;
      work.area = goals.area;
      work.duration = t_h;
      work.motion.task = id;
      work.motion.amplitude = amplitude;
      script.segments.push_back(work);
      rossini_sim::HumanSimulator sim(model, script, areas);
      const auto no_links = [](const std::string&) { return std::optional<rossini_core::Vec3>(); };

      rossini_perception::TaskReference ref;
      ref.task = id;
      ref.area = goals.area;
      ref.nominal_duration = t_h;
      ref.trajectory.period = 1.0 / rate;
      char src[256];
      std::snprintf(
          src, sizeof src,
          "make_dtw_references: rossini_sim HumanSimulator work_at area %s, task motion of task %s, t_H "
          "%.2f s, amplitude %.3f m, %g Hz sim averaged to %g Hz, no noise, from the first sample in the area",
          goals.area.c_str(), id.c_str(), t_h, amplitude, sim_rate, rate);
      ref.source = src;
      std::vector<Eigen::VectorXd> samples;
      Eigen::VectorXd sum = Eigen::VectorXd::Zero(6);
      int count = 0;
      double bin_end = 0.0;
      bool started = false;
      const double dt = 1.0 / sim_rate;
      rossini_perception::AreaMonitor area_monitor(cell.areas, rossini_perception::AreaMonitor::Params{});
      for (long k = 0; !sim.finished(); ++k) {
        const double stamp = k * dt;
        JointMap joints;
        const auto p = sim.jointPositions();
        for (std::size_t j = 0; j < model.joints.size(); ++j) joints[model.joints[j]] = p[j];
        const auto occupied = area_monitor.update(joints);
        if (!started) {
          if (std::find(occupied.begin(), occupied.end(), goals.area) == occupied.end()) {
            sim.step(dt, no_links);
            continue;
          }
          started = true;
          bin_end = stamp + ref.trajectory.period;
        }
        while (stamp >= bin_end - 1e-9) {
          if (count > 0) samples.push_back(sum / count);
          sum.setZero();
          count = 0;
          bin_end += ref.trajectory.period;
        }
        sum += *rossini_perception::wristFeatures(joints);
        ++count;
        sim.step(dt, no_links);
      }
      if (count > 0) samples.push_back(sum / count);
      if (samples.empty())
        throw std::runtime_error("task " + id + ": the operator never occupied area " + ref.area +
                                 " from its human_location (perception's AreaMonitor never reported it)");
      ref.trajectory.samples.resize(6, static_cast<Eigen::Index>(samples.size()));
      for (std::size_t c = 0; c < samples.size(); ++c)
        ref.trajectory.samples.col(static_cast<Eigen::Index>(c)) = samples[c];
      const std::string path = out_dir + "/task_" + id + ".txt";
      rossini_perception::saveTaskReference(ref, path);
      std::cout << path << ": " << samples.size() << " samples (" << t_h << " s)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "make_dtw_references: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
