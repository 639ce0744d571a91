// simulate_job <job.yaml> [--scheduler baseline|rescheduling|penalty] [--human-slowdown F]
//              [--late TASK=SECONDS ...] [--robot-fails-in-human-area] [--out FILE.yaml]
// Assigns the job (MILP 2.3), executes it in the discrete-event job simulation and writes a run record
// (for tools/gantt.py); prints the KPIs.
#include "rossini_cognitive/job_simulation.h"
#include "rossini_cognitive/run_record.h"

#include <cstdlib>
#include <iostream>

namespace {
int usage(const std::string& why) {
  std::cerr << "simulate_job: " << why
            << "\nusage: simulate_job <job.yaml> [--scheduler baseline|rescheduling|penalty] "
               "[--human-slowdown F] [--late TASK=SECONDS]... [--robot-fails-in-human-area] [--out FILE.yaml]\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace rossini_cognitive;
  std::string job_file, out, scheduler = "penalty";
  HumanBehaviour human;
  RobotBehaviour robot;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(std::string(name) + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--scheduler")
        scheduler = value("--scheduler");
      else if (a == "--human-slowdown")
        human.slowdown = std::stod(value("--human-slowdown"));
      else if (a == "--late") {
        const std::string v = value("--late");
        const auto eq = v.find('=');
        if (eq == std::string::npos) return usage("--late takes TASK=SECONDS, got '" + v + "'");
        human.durations[v.substr(0, eq)] = std::stod(v.substr(eq + 1));
      } else if (a == "--robot-fails-in-human-area")
        robot.fails_in_human_area = true;
      else if (a == "--out")
        out = value("--out");
      else if (!a.empty() && a[0] == '-')
        return usage("unknown option '" + a + "'");
      else
        job_file = a;
    } catch (const std::exception& e) {
      return usage(e.what());
    }
  }
  if (job_file.empty()) return usage("a job file is required");
  if (!(human.slowdown > 0.0)) return usage("--human-slowdown must be > 0");
  try {
    const Job job = loadJob(job_file);
    const SchedulerVariant variant = schedulerVariantFromString(scheduler);
    const Assignment a = TaskAssigner().assign(job);
    if (!a.ok()) {
      std::cerr << "simulate_job: assignment " << toString(a.status) << ": " << a.message << "\n";
      return 1;
    }
    const SimulationResult r = simulateJob(job, a, variant, human, robot);
    const RunKpis k = computeKpis(a, r.record);
    std::cout << "job: " << job.name << "\nscheduler: " << scheduler
              << "\ncompleted: " << (r.completed ? "true" : "false") << "\nnominal_makespan: " << a.cycle_time
              << "\nmakespan: " << k.makespan << "\nhuman_idle: " << k.human_idle << "\nrobot_idle: " << k.robot_idle
              << "\nrobot_failures: " << k.robot_failures << "\n";
    if (!r.error.empty()) std::cout << "error: \"" << r.error << "\"\n";
    if (!out.empty()) writeRunRecord(out, job, a, scheduler, r.record, r.events, a.job_quality);
    return r.completed ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "simulate_job: " << e.what() << "\n";
    return 2;
  }
}
