"""The robot stopped during one of its tasks (thesis Fig. 4.13: "the robot is stopped during the execution of T6 in
order to be compliant with the safety standards"). Shared by rossini_bringup/scripts/use_case_report.py and test/check_whirlpool.py, so
that the report shows what the test asserts.

A run directory holds run_recorder's execution.csv (t, alpha, ..., hold_reason; with record_decimation 1 every control
cycle) and separation.csv (every RS4 frame). Within a task's window [start, end] of the run record, the stop is the
longest stretch of consecutive recorded cycles with alpha <= STOPPED_ALPHA while the robot has a trajectory
(hold_reason not "idle: ...")."""
import csv
import os

STOPPED_ALPHA = 1e-3  # rossini_execution's kAtRestAlpha


def _rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def _cause(hold_reason):
    """The kind of hold: the reason's text before the first ':' ("RS4 stop", ...), or the ISO/TS 15066 rows."""
    return hold_reason.split(":")[0] if hold_reason else "ISO/TS 15066 rows (alpha = 0)"


def task_window(record, task):
    """(start, end, success) of the task's last execution in the run record, or None."""
    runs = [e for e in record["executed"] if str(e["task"]) == str(task)]
    if not runs:
        return None
    e = runs[-1]
    return float(e["start"]), float(e["end"]), bool(e["success"])


def longest_stop(run_dir, start, end):
    """The longest stop in [start, end]: {start_s, end_s, duration_s, cycles, causes {cause: cycles},
    rs4_d_min_median_m, moved_after} or None when the robot never stopped. moved_after: a later cycle of the window had
    alpha > 0.5 (the robot went on)."""
    rows = [r for r in _rows(os.path.join(run_dir, "execution.csv")) if start <= float(r["t"]) <= end]
    best, current = None, []
    for r in rows + [None]:
        held = r is not None and float(r["alpha"]) <= STOPPED_ALPHA and not r["hold_reason"].startswith("idle")
        if held:
            current.append(r)
            continue
        if current and (best is None or float(current[-1]["t"]) - float(current[0]["t"]) >
                        float(best[-1]["t"]) - float(best[0]["t"])):
            best = current
        current = []
    if not best:
        return None
    t0, t1 = float(best[0]["t"]), float(best[-1]["t"])
    causes = {}
    for r in best:
        causes[_cause(r["hold_reason"])] = causes.get(_cause(r["hold_reason"]), 0) + 1
    d = sorted(float(r["min_distance"]) for r in _rows(os.path.join(run_dir, "separation.csv"))
               if t0 <= float(r["t"]) <= t1 and r["valid"] == "1" and r["min_distance"] not in ("", "inf", "nan"))
    moved = any(float(r["alpha"]) > 0.5 for r in rows if float(r["t"]) > t1)
    return {"start_s": t0, "end_s": t1, "duration_s": t1 - t0, "cycles": len(best), "causes": causes,
            "rs4_d_min_median_m": d[len(d) // 2] if d else None, "moved_after": moved}
