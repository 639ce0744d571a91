"""The work shift of thesis section 2.7: its three runs (rescheduling, baseline, communication) and the figures
the thesis reports, computed from the scheduler's run records. Shared by test/check_workshift.py,
rossini_bringup/scripts/workshift_report.py and ./rossini demo workshift, which reads the launch arguments of a run from
`workshift_checks.py args RUN J1 J2` (one per line).
"""
import os
import sys

import yaml

K_MAX = 1.1  # K_1,av,max of section 2.7 (jobs/j1.yaml, jobs/j2.yaml)
RUNS = ("rescheduling", "baseline", "communication")
# The operator slow in level 1 of J1 (nominal t_H 25, 25, 10 s; the thesis measured t_H5 = 15 s).
SLOW = "{'7': 30.0, '8': 30.0, '5': 15.0}"
# Section 2.7: "After concluding T7 and T8 the operator sends delegate T5" (T5 came after them in the thesis'
# S_H = {[7, 8, 5], [9]}); "at the end of the schedule" he asks to reassign T2. GLPK's J1 assignment, as good for
# (2.3), has T5 as the operator's first task (S_H = {[5, 7], [8, 9]}), so here he delegates it 2 s after starting
# it, and reassigns T2 when the robot starts T1, its task before T2.
COMMUNICATION = "[{time: 2.0, command: delegate, task: '5'}, {when_robot_starts: '1', command: reassign, task: '2'}]"


def scheduler_of(run):
    return "baseline" if run == "baseline" else "rescheduling"


def run_args(run, j1, j2):
    """(rossini_bringup/launch/workshift.launch arguments, number of jobs) of a run of the work shift."""
    both = "[%s, %s]" % (j1, j2)
    return {"rescheduling": (["scheduler:=rescheduling", "jobs:=" + both, "human_durations:=" + SLOW], 2),
            "baseline": (["scheduler:=baseline", "jobs:=[%s]" % j1, "human_durations:=" + SLOW], 1),
            "communication": (["scheduler:=rescheduling", "jobs:=" + both, "human_durations:={}",
                               "human_messages:=" + COMMUNICATION], 2)}[run]


def load_record(run_dir, job, scheduler):
    """The run record of `job` (J1 | J2) written by the scheduler into run_dir, or None."""
    path = os.path.join(run_dir, "%s_%s.yaml" % (job, scheduler))
    if not os.path.exists(path):
        return None
    with open(path) as f:
        record = yaml.safe_load(f)
    record["file"] = path
    return record


def executed_by(record):
    """Task id -> agent of its successful execution."""
    return {str(e["task"]): e["agent"] for e in record["executed"] if e["success"] and e["task"] != "home"}


def schedule(record):
    """The assignment as the thesis prints it: S_H and S_R, lists of levels of task ids."""
    levels = record["assignment"]["levels"]
    return ([[str(t) for t in l["human"]] for l in levels], [[str(t) for t in l["robot"]] for l in levels])


def pause(record):
    """[s] what the assignment added to sum c_l beyond the busy times (eq. 2.2 needed a pause)."""
    levels = record["assignment"]["levels"]
    return record["assignment"]["cycle_time"] - sum(max(l["human_busy"], l["robot_busy"]) for l in levels)


def pause_needed(j2_record, j2_job, after_j1):
    """Whether J2's assignment needs a pause: its average weight with no pause above K_MAX, given the shift
    state updateJQ left after J1 (K0 = J1's measured K_1, t_e = t_m = J1's makespan)."""
    k0 = after_j1["job_quality"]["weight"]
    t = after_j1["kpis"]["makespan"]
    weights = {str(task["id"]): task["quality"]["weight"] * task["human"]["time"] for task in j2_job["tasks"]}
    human, _ = schedule(j2_record)
    lifted = sum(weights[x] for level in human for x in level)
    busy = sum(max(l["human_busy"], l["robot_busy"]) for l in j2_record["assignment"]["levels"])
    return (t * k0 + lifted) / (t + busy) > K_MAX + 1e-9


def figures(run_dirs):
    """The thesis' figures of section 2.7 from the runs (run name -> directory); missing records give None."""
    r = load_record(run_dirs["rescheduling"], "J1", "rescheduling")
    b = load_record(run_dirs["baseline"], "J1", "baseline")
    c = load_record(run_dirs["communication"], "J1", "rescheduling")
    r2 = load_record(run_dirs["rescheduling"], "J2", "rescheduling")
    c2 = load_record(run_dirs["communication"], "J2", "rescheduling")
    out = {}
    if r:
        out["j1_rescheduling_makespan"] = r["kpis"]["makespan"]
        out["j1_rescheduling_robot_idle"] = r["kpis"]["robot_idle"]
        out["j1_schedule"] = schedule(r)
        out["j1_k1_after"] = r["job_quality"]["weight"]
        t5 = [e["end"] - e["start"] for e in r["executed"] if str(e["task"]) == "5" and e["success"]]
        out["j1_t_h5"] = t5[0] if t5 else None
        out["j1_anticipated"] = [str(t) for ev in r["events"] if ev["kind"] == "reassigned" and ev["agent"] == "robot"
                                 for t in ev["tasks"]]
        human = [e["end"] - e["start"] for e in r["executed"] if e["agent"] == "human" and e["success"]]
        robot = [(e["end"] - e["start"], str(e["task"])) for e in r["executed"]
                 if e["agent"] == "robot" and e["success"] and e["task"] != "home"]
        out["j1_human_work"] = sum(human)
        out["j1_robot_mean_task"] = sum(d for d, _ in robot) / len(robot) if robot else None
        nominal = {str(e["task"]): e["end"] - e["start"] for e in r["nominal"] if e["agent"] == "robot"}
        out["j1_robot_mean_nominal"] = (sum(nominal.get(t, 0.0) for _, t in robot) / len(robot)) if robot else None
    if b:
        out["j1_baseline_makespan"] = b["kpis"]["makespan"]
        out["j1_baseline_robot_idle"] = b["kpis"]["robot_idle"]
    if r2:
        out["j2_schedule"] = schedule(r2)
        out["j2_estimated_k1"] = r2["assignment"]["estimated_quality"]["weight"]
        out["j2_pause"] = pause(r2)
    if c:
        done = executed_by(c)
        out["comm_t5_by"] = done.get("5")
        out["comm_t2_by"] = done.get("2")
        out["comm_k1_after"] = c["job_quality"]["weight"]
        # Alg. 3 lines 15-19: robot tasks that failed and went to the human (kind reassigned, agent human, after
        # a failed robot execution of the same task)
        failed = {str(e["task"]): e.get("detail", "") for e in c["executed"] if e["agent"] == "robot" and not e["success"]}
        out["comm_robot_failures_to_human"] = {str(t): failed[str(t)] for ev in c["events"] if ev["kind"] == "reassigned"
                                               and ev["agent"] == "human" for t in ev["tasks"] if str(t) in failed}
    if c2:
        out["comm_j2_schedule"] = schedule(c2)
        out["comm_j2_estimated_k1"] = c2["assignment"]["estimated_quality"]["weight"]
        out["comm_j2_pause"] = pause(c2)
        out["comm_j2_cycle_time"] = c2["assignment"]["cycle_time"]
    return out


if __name__ == "__main__":
    if len(sys.argv) != 5 or sys.argv[1] != "args" or sys.argv[2] not in RUNS:
        sys.exit("usage: workshift_checks.py args %s J1_FILE J2_FILE" % "|".join(RUNS))
    print("\n".join(run_args(sys.argv[2], sys.argv[3], sys.argv[4])[0]))
