#include "rossini_perception/human_monitor.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace rossini_perception {

using rossini_core::Vec3;

std::optional<Eigen::VectorXd> wristFeatures(const JointMap& joints) {
  const auto get = [&](const char* name) -> const Vec3* {
    auto it = joints.find(name);
    return it == joints.end() ? nullptr : &it->second;
  };
  const Vec3 *ls = get("l_shoulder"), *rs = get("r_shoulder"), *pelvis = get("pelvis"), *lw = get("l_wrist"),
             *rw = get("r_wrist");
  if (!ls || !rs || !pelvis || !lw || !rw) return std::nullopt;
  Vec3 left = *ls - *rs;
  left.z() = 0.0;
  if (left.norm() < 1e-6) return std::nullopt;
  left.normalize();
  const Vec3 facing(left.y(), -left.x(), 0.0);
  Eigen::Matrix3d r;
  r.col(0) = facing;
  r.col(1) = left;
  r.col(2) = Vec3::UnitZ();
  Eigen::VectorXd f(6);
  f.head<3>() = r.transpose() * (*lw - *pelvis);
  f.tail<3>() = r.transpose() * (*rw - *pelvis);
  return f;
}

// ------------------------------------------------------------------ areas

AreaMonitor::AreaMonitor(std::vector<rossini_core::AreaSpec> areas, Params params)
    : areas_(std::move(areas)), params_(std::move(params)) {
  if (!(params_.exit_hysteresis >= 0.0)) throw std::invalid_argument("AreaMonitor: exit_hysteresis must be >= 0");
  if (params_.points.empty()) throw std::invalid_argument("AreaMonitor: no monitored points");
}

std::vector<std::string> AreaMonitor::update(const JointMap& joints) {
  for (const auto& area : areas_) {
    const bool was = occupied_.count(area.id) != 0;
    const double margin = was ? params_.exit_hysteresis : 0.0;
    bool inside = false;
    for (const auto& name : params_.points) {
      auto it = joints.find(name);
      if (it != joints.end() && area.box.contains(it->second, margin)) {
        inside = true;
        break;
      }
    }
    if (inside)
      occupied_.insert(area.id);
    else
      occupied_.erase(area.id);
  }
  return occupied();
}

std::vector<std::string> AreaMonitor::occupied() const {
  std::vector<std::string> ids;
  for (const auto& area : areas_)
    if (occupied_.count(area.id)) ids.push_back(area.id);
  return ids;
}

// ------------------------------------------------------------------ reference files

TaskReference loadTaskReference(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  TaskReference ref;
  std::string line;
  int line_no = 0;
  bool data = false;
  std::vector<std::vector<double>> rows;
  std::size_t features = 0;
  const auto fail = [&](const std::string& why) {
    throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (!data) {
      const auto colon = line.find(':');
      if (colon == std::string::npos) fail("expected 'key: value'");
      const std::string key = line.substr(0, colon);
      std::string value = line.substr(colon + 1);
      value.erase(0, value.find_first_not_of(' '));
      try {
        if (key == "task")
          ref.task = value;
        else if (key == "area")
          ref.area = value;
        else if (key == "nominal_duration")
          ref.nominal_duration = std::stod(value);
        else if (key == "period")
          ref.trajectory.period = std::stod(value);
        else if (key == "source")
          ref.source = value;
        else if (key == "features")
          features = static_cast<std::size_t>(std::stoul(value));
        else if (key == "data")
          data = true;
        else
          fail("unknown key '" + key + "'");
      } catch (const std::logic_error&) {
        fail("bad number for '" + key + "'");
      }
      continue;
    }
    std::istringstream ss(line);
    std::vector<double> row;
    double v;
    while (ss >> v) row.push_back(v);
    if (!ss.eof()) fail("not a number");
    if (row.size() != features)
      fail("expected " + std::to_string(features) + " values, got " + std::to_string(row.size()));
    for (double x : row)
      if (!std::isfinite(x)) fail("non-finite value");
    rows.push_back(std::move(row));
  }
  if (ref.task.empty()) throw std::runtime_error(path + ": task: missing");
  if (!(ref.nominal_duration > 0.0)) throw std::runtime_error(path + ": nominal_duration: must be > 0");
  if (!(ref.trajectory.period > 0.0)) throw std::runtime_error(path + ": period: must be > 0");
  if (features == 0 || rows.empty()) throw std::runtime_error(path + ": data: no samples");
  ref.trajectory.samples.resize(static_cast<Eigen::Index>(features), static_cast<Eigen::Index>(rows.size()));
  for (std::size_t c = 0; c < rows.size(); ++c)
    for (std::size_t r = 0; r < features; ++r)
      ref.trajectory.samples(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[c][r];
  return ref;
}

void saveTaskReference(const TaskReference& ref, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "# rossini_perception OE-DTW reference: wristFeatures() (l_wrist xyz, r_wrist xyz relative to the pelvis,\n"
      << "# body frame) [m], one sample per line. Format: rossini_perception/README.md.\n";
  out << "task: " << ref.task << "\narea: " << ref.area << "\nnominal_duration: " << ref.nominal_duration
      << "\nperiod: " << ref.trajectory.period << "\nsource: " << ref.source
      << "\nfeatures: " << ref.trajectory.samples.rows() << "\ndata:\n";
  out << std::fixed << std::setprecision(5);
  for (Eigen::Index c = 0; c < ref.trajectory.samples.cols(); ++c) {
    for (Eigen::Index r = 0; r < ref.trajectory.samples.rows(); ++r)
      out << (r ? " " : "") << ref.trajectory.samples(r, c);
    out << "\n";
  }
}

std::map<std::string, TaskReference> loadTaskReferences(const std::string& directory) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(directory)) throw std::runtime_error(directory + ": not a directory of task references");
  std::map<std::string, TaskReference> refs;
  for (const auto& entry : fs::directory_iterator(directory)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("task_", 0) != 0 || entry.path().extension() != ".txt") continue;
    TaskReference r = loadTaskReference(entry.path().string());
    if (refs.count(r.task)) throw std::runtime_error(entry.path().string() + ": task: duplicate id " + r.task);
    refs.emplace(r.task, std::move(r));
  }
  if (refs.empty()) throw std::runtime_error(directory + ": no task_*.txt references");
  return refs;
}

// ------------------------------------------------------------------ task progress

TaskProgressEstimator::TaskProgressEstimator(std::map<std::string, TaskReference> references)
    : references_(std::move(references)) {
  for (const auto& [id, ref] : references_) dtw_.emplace(id, OpenEndDtw(ref.trajectory));
}

void TaskProgressEstimator::setActiveTask(const std::string& task, double now) {
  if (task == active_) return;
  if (run_) {
    finished_ = run_->estimate;
    finished_->active = false;
    if (!finished_->started)
      finished_->elapsed = 0.0;
    else
      finished_->elapsed = std::max(0.0, now - run_->start);
  }
  run_.reset();
  active_ = task;
  if (task.empty()) return;
  Run r;
  r.estimate.task = task;
  r.estimate.active = true;
  auto ref = references_.find(task);
  if (ref != references_.end()) {
    r.estimate.nominal_duration = ref->second.nominal_duration;
    r.estimate.remaining_time = ref->second.nominal_duration;
    dtw_.at(task).reset();
  }
  run_ = r;
}

void TaskProgressEstimator::update(double stamp, const JointMap& joints, const std::vector<std::string>& occupied) {
  if (!run_) return;
  auto ref_it = references_.find(active_);
  if (ref_it == references_.end()) return;  // unknown task: reported with completion 0, t_res = 0
  const TaskReference& ref = ref_it->second;
  Run& run = *run_;
  if (!run.estimate.started) {
    if (std::find(occupied.begin(), occupied.end(), ref.area) == occupied.end()) return;
    run.estimate.started = true;
    run.start = stamp;
    run.bin_end = stamp + ref.trajectory.period;
    run.bin_sum = Eigen::VectorXd::Zero(ref.trajectory.samples.rows());
    run.bin_count = 0;
  }
  run.estimate.elapsed = stamp - run.start;
  const auto f = wristFeatures(joints);
  if (!f) return;
  OpenEndDtw& dtw = dtw_.at(active_);
  while (stamp >= run.bin_end) {  // close the bin (an empty bin repeats nothing: it is skipped)
    if (run.bin_count > 0) {
      dtw.step(run.bin_sum / run.bin_count);
      run.estimate.completion = std::max(run.estimate.completion, dtw.completion());
    }
    run.bin_sum.setZero();
    run.bin_count = 0;
    run.bin_end += ref.trajectory.period;
  }
  run.bin_sum += *f;
  ++run.bin_count;
  run.estimate.remaining_time = (1.0 - run.estimate.completion) * run.estimate.nominal_duration;
}

std::vector<TaskProgressEstimate> TaskProgressEstimator::estimates() const {
  std::vector<TaskProgressEstimate> out;
  if (run_) out.push_back(run_->estimate);
  if (finished_) out.push_back(*finished_);
  return out;
}

}  // namespace rossini_perception
