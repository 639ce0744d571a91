"""The t_res error table of the reports (issue 15): the t_res that the scheduler reads (perception's OE-DTW monitor,
or human_agent's model with human_state:=model) against the operator's true remaining time, from each run's
recorder.json (`t_res_error`, docs/metrics.md)."""
import json
import os


def load(run_dir):
    path = os.path.join(run_dir, "recorder.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f).get("t_res_error")


def markdown(runs):
    """runs: list of (name, t_res_error dict or None). Returns the report section as a list of lines."""
    lines = ["## Task progress: t_res as the scheduler reads it against the truth", "",
             "t_res = (1 - %compl) t_H (section 2.7), %compl from perception's OE-DTW monitor on the tracked wrists,",
             "minus the operator's true remaining time (human_agent's real duration minus the time spent, walking to",
             "the task included), in seconds. Sampled at every robot task start and end (where the scheduler decides",
             "with it) and once per sim second. |error|: median / p95 / max; signed median > 0: the estimate says more",
             "time is left than is (a slow operator makes it < 0: t_H is nominal). Progress only: the same |error|",
             "median / p95 against (1 - true share done) t_H, i.e. the error of the OE-DTW estimate of %compl alone.",
             ""]
    if not any(r for _, r in runs):
        return lines + ["No samples: the runs recorded no HumanState for the human's tasks.", ""]

    def cells(s):
        if not s:
            return "- | - | - | - | - | - | -"
        p = s.get("progress_only") or {}
        return "%d | %.1f | %.1f | %.1f | %+.1f | %s | %s" % (
            s["n"], s["median_abs_s"], s["p95_abs_s"], s["max_abs_s"], s["median_signed_s"],
            "%.1f" % p["median_abs_s"] if p else "-", "%.1f" % p["p95_abs_s"] if p else "-")
    lines += ["| run | task | samples | median | p95 | max | signed median | progress only: median | p95 |",
              "|---|---|---|---|---|---|---|---|---|"]
    for name, r in runs:
        if not r:
            lines.append("| %s | - | - | - | - | - | - | - | - |" % name)
            continue
        for task, s in r["per_task"].items():
            lines.append("| %s | T%s | %s |" % (name, task, cells(s)))
        lines.append("| %s | **at robot events** | %s |" % (name, cells(r["at_robot_events"])))
        lines.append("| %s | **all** | %s |" % (name, cells(r["overall"])))
    return lines + [""]
