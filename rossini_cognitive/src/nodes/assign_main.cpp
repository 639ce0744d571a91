// assign <job.yaml> [--levels L] [--shift-state FILE] [--time-limit S]
// Solves the task assignment MILP (2.3) for a job file and prints the result as YAML.
// Exit status: 0 optimal or feasible, 1 infeasible or solver error, 2 bad usage or bad input.
#include "rossini_cognitive/task_assigner.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace {

int usage(const char* why) {
  std::cerr << "assign: " << why << "\n"
            << "usage: assign <job.yaml> [--levels L] [--shift-state FILE] [--time-limit SECONDS]\n";
  return 2;
}

bool parsePositive(const std::string& text, double* out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(v > 0.0)) return false;
  *out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string job_file, shift_file;
  rossini_cognitive::TaskAssigner::Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--levels" || a == "--shift-state" || a == "--time-limit") && i + 1 >= argc)
      return usage((a + " needs a value").c_str());
    if (a == "--levels") {
      double v;
      const std::string s = argv[++i];
      if (!parsePositive(s, &v) || v != static_cast<double>(static_cast<std::size_t>(v)))
        return usage(("--levels must be a positive integer, got '" + s + "'").c_str());
      options.levels = static_cast<std::size_t>(v);
    } else if (a == "--shift-state") {
      shift_file = argv[++i];
    } else if (a == "--time-limit") {
      const std::string s = argv[++i];
      if (!parsePositive(s, &options.time_limit)) return usage(("--time-limit must be > 0, got '" + s + "'").c_str());
    } else if (a == "-h" || a == "--help") {
      usage("help");
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option '" + a + "'").c_str());
    } else if (job_file.empty()) {
      job_file = a;
    } else {
      return usage("only one job file");
    }
  }
  if (job_file.empty()) return usage("a job file is required");

  rossini_cognitive::Job job;
  try {
    job = rossini_cognitive::loadJob(job_file);
    if (!shift_file.empty()) rossini_cognitive::loadShiftState(job, shift_file);
  } catch (const std::exception& e) {
    std::cerr << "assign: " << e.what() << "\n";
    return 2;
  }
  const auto r = rossini_cognitive::TaskAssigner().assign(job, options);

  YAML::Emitter y;
  y.SetDoublePrecision(6);
  y << YAML::BeginMap;
  y << YAML::Key << "job" << YAML::Value << job.name;
  y << YAML::Key << "status" << YAML::Value << rossini_cognitive::toString(r.status);
  if (!r.message.empty()) y << YAML::Key << "message" << YAML::Value << r.message;
  if (r.ok()) {
    y << YAML::Key << "objective" << YAML::Value << r.objective;
    y << YAML::Key << "cycle_time" << YAML::Value << r.cycle_time;
    y << YAML::Key << "levels" << YAML::Value << YAML::BeginSeq;
    for (const auto& l : r.levels) {
      y << YAML::Flow << YAML::BeginMap;
      y << YAML::Key << "cycle_time" << YAML::Value << l.cycle_time;
      y << YAML::Key << "human" << YAML::Value << YAML::Flow << l.human;
      y << YAML::Key << "robot" << YAML::Value << YAML::Flow << l.robot;
      y << YAML::EndMap;
    }
    y << YAML::EndSeq;
    y << YAML::Key << "job_quality" << YAML::Value << YAML::BeginMap;
    for (std::size_t m = 0; m < job.metrics.size(); ++m)
      y << YAML::Key << job.metrics[m].name << YAML::Value << r.job_quality[m];
    y << YAML::EndMap;
  }
  y << YAML::Key << "level_count" << YAML::Value << r.level_count;
  y << YAML::Key << "levels_searched" << YAML::Value << r.levels_searched;
  y << YAML::Key << "solve_ms" << YAML::Value << r.solve_ms;
  y << YAML::EndMap;
  std::cout << y.c_str() << std::endl;
  return r.ok() ? 0 : 1;
}
