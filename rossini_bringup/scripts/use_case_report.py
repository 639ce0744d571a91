#!/usr/bin/python3
"""Report of a chapter 4 industrial use case run once, without rescheduling: Schindler and Whirlpool (thesis section
4.3.3).

usage: use_case_report.py --use-case schindler|whirlpool --run DIR --out DIR [--performance FILE]

DIR is the output of one run of rossini_bringup/launch/<use case>.launch: the scheduler's run record (<job>_<scheduler>.yaml) and
run_recorder's files (recorder.json, execution.csv, separation.csv, events.csv). The thesis gives schedules and
behaviours rather than timings for these use cases, so the report compares them point by point. Writes into --out:
  report.md          the schedule against the thesis', the behaviours the thesis describes, the safety figures
  metrics.json       the same figures (field names in docs/metrics.md)
  gantt.png          nominal and executed schedule
  alpha_dmin.png     alpha(t) and d_min(t) over the run
  alpha_vs_dmin.png  (Schindler, Fig. 4.17) alpha against RS4's d_min, every recorded moving control cycle, with the
                     mean per 0.1 m bin
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import alpha_distance  # noqa: E402
import lab_report  # noqa: E402
import task_stop  # noqa: E402

USE_CASES = {
    "schindler": {
        "title": "Schindler use case (thesis section 4.3.3): elevator panel, no rescheduling",
        "job": "schindler",
        "schedule": {"human": ["1", "7", "8"], "robot": ["2", "3", "4", "5", "6"]},
        "schedule_source": "section 4.3.3, from Table 4.9",
        "alpha_figure": "Fig. 4.17",
        "snapshot_figure": "Fig. 4.16",
        "alpha_relation": True,
        "assumptions": [
            "The SUPSI arm is modelled by the ur10e model with every goal within 1.0 m of the shoulder; layout, "
            "sizes, cameras and goals are assumed (rossini_description/cells/schindler.yaml).",
            "Position control at T_r = 20 ms (eq. 3.20), and the ISO/TS 15066 rows with T_r = 20 ms and Table 4.3's "
            "other values (a = 3.71 m/s^2, C = 0.21 m, Z_r = 0.01 m): the thesis gives no SSM values for this arm.",
            "Task times: the operator takes Table 4.9's t_H = 20 s per task; the robot's time is that of its motions.",
            "The operator's approaches are scripted (rossini_bringup/launch/schindler/human_start.yaml): the thesis does not say "
            "what he did during Fig. 4.17.",
        ],
    },
    "whirlpool": {
        "title": "Whirlpool use case (thesis section 4.3.3): counterweight insertion, no rescheduling",
        "job": "whirlpool",
        "schedule": {"human": ["5"], "robot": ["1", "2", "3", "4", "6"]},
        "schedule_source": "section 4.3.3, from Table 4.7",
        "alpha_figure": "Fig. 4.13",
        "snapshot_figure": "Fig. 4.12-4.13",
        "control_period_s": 0.1,
        "stop_task": "6",
        "assumptions": [
            "The CR-35iA is the cr35ia model (URDF from Fanuc's public data; joint accelerations are Table 4.3's value, "
            "a guess); layout, zone extents, cameras and goals are assumed (rossini_description/cells/whirlpool.yaml).",
            "Position control at T_r = 100 ms (eq. 3.20), and the ISO/TS 15066 rows with T_r = 100 ms and Table 4.3's "
            "other values (a = 3.71 m/s^2, C = 0.21 m, Z_r = 0.01 m): the thesis gives no SSM values for this arm.",
            "The washing machine stands at the insertion station: the conveyor is not simulated, so T1 (wait for a new "
            "machine) ends at once and T3 (track the machine) is a fixed camera pose over it.",
            "The counterweight and the gripper are not in the collision model nor in the depth cameras.",
            "Task times: the operator takes Table 4.7's t_H = 20 s for T5; the robot's times are those of its motions.",
            "The operator's moves are scripted (rossini_bringup/launch/whirlpool/human_start.yaml): he waits 1.6 m from the line while "
            "the robot works and stays 4 s at the machine after screwing (pressing the gripper's button) when the robot "
            "starts T6.",
        ],
    },
}


def plot_alpha_vs_distance(samples, binned, path, title):
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.scatter([s[2] for s in samples], [s[1] for s in samples], s=6, alpha=0.35, color="#dd8452",
               label="moving control cycles")
    if binned:
        ax.plot([(b[0] + b[1]) / 2 for b in binned], [b[3] for b in binned], "o-", color="#4c72b0",
                label="mean per 0.1 m of d_min")
    ax.set_xlabel("RS4 d_min [m]")
    ax.set_ylabel("alpha [-]")
    ax.set_ylim(-0.05, 1.05)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right")
    ax.set_title(title + ": trajectory scaling against the human-robot distance")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def alpha_section(uc, samples, bands, binned, rho):
    """Fig. 4.17: alpha against RS4's d_min over the run."""
    return [
        "## Speed scaling against the distance (cf. thesis %s)" % uc["alpha_figure"], "",
        "The thesis: \"the flexible execution layer scales the robot velocity based on the minimum human-robot",
        "distance\". Over the %d recorded control cycles with a trajectory, each paired with RS4's latest" % len(samples),
        "valid d_min: Spearman rank correlation of d_min and alpha %s." % ("-" if rho is None else "%.2f" % rho), "",
        "| d_min band [m] | cycles | mean alpha |", "|---|---|---|",
    ] + ["| %.1f - %s | %d | %s |" % (b[0], "%.1f" % b[1] if math.isfinite(b[1]) else "", b[2],
                                      "-" if b[3] is None else "%.2f" % b[3]) for b in bands] + [
        "",
        "(`test/schindler.test` asserts that the mean rises from band to band by at least 0.1, and a rank correlation",
        "above 0.3.) Per 0.1 m of d_min (bins with at least 10 cycles):", "",
        "| d_min [m] | cycles | mean alpha |", "|---|---|---|",
    ] + ["| %.1f - %.1f | %d | %.2f |" % b for b in binned] + [
        "",
        "Within a bin alpha also depends on the direction of the robot's motion (away from the operator it is not",
        "scaled) and on the operator's speed (eq. 3.14).", ""
    ]


def behaviour_section(uc, run, fig, truth, stop):
    """The behaviours the thesis describes for Whirlpool, point by point."""
    period = run["recorder"].get("control_period") or {}
    window = task_stop.task_window(run["record"], uc["stop_task"])
    t = "T" + uc["stop_task"]
    if stop:
        causes = ", ".join("%s %d" % kv for kv in sorted(stop["causes"].items(), key=lambda kv: -kv[1]))
        stopped = ("stopped %.1f s (%.1f-%.1f s, %d cycles: %s), RS4 d_min median %s m; %s" % (
            stop["duration_s"], stop["start_s"], stop["end_s"], stop["cycles"], causes,
            "-" if stop["rs4_d_min_median_m"] is None else "%.2f" % stop["rs4_d_min_median_m"],
            "then went on" if stop["moved_after"] else "did NOT go on"))
    else:
        stopped = "never stopped"
    return [
        "## Behaviours (thesis section 4.3.3)", "",
        "| thesis | this run |", "|---|---|",
        "| \"the robot is position controlled at T_r = 100 ms\" | control period median %s ms, max %s ms |" % (
            "-" if not period else "%.1f" % (1e3 * period["median_s"]),
            "-" if not period else "%.1f" % (1e3 * period["max_s"])),
        "| cyan zone: \"the robot is not allowed to enter\" | %d of %d control cycles with a link in it; closest link "
        "surface %s m from it (every cycle, from the joint states) |" % (
            truth.get("zone_intrusions", 0), truth["cycles"],
            "-" if truth.get("min_zone_clearance_m") is None else "%.2f" % truth["min_zone_clearance_m"]),
        "| \"the robot is stopped during the execution of %s\" (Fig. 4.13) | %s: %s |" % (
            t, "%s %.1f-%.1f s" % (t, window[0], window[1]) if window else t + " not run", stopped),
        "| \"no rescheduling is allowed\" | %d reassignments |" % fig["reassignments"],
        "",
    ]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--use-case", required=True, choices=sorted(USE_CASES))
    ap.add_argument("--run", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--performance", help="JSON with rtf and per-process CPU (from ./rossini demo)")
    a = ap.parse_args()
    uc = USE_CASES[a.use_case]
    run = lab_report.load_run(a.run, uc["job"])
    fig = lab_report.figures(run)
    done = {str(e["task"]): e["agent"] for e in run["record"]["executed"] if e["success"] and e["task"] != "home"}
    schedule = {agent: sorted((t for t, who in done.items() if who == agent), key=int) for agent in ("human", "robot")}
    stop = None
    if uc.get("stop_task"):
        window = task_stop.task_window(run["record"], uc["stop_task"])
        if window:
            stop = task_stop.longest_stop(a.run, window[0], window[1])
    samples = alpha_distance.pairs(a.run)
    binned = alpha_distance.bins(samples)
    bands = alpha_distance.bands(samples)
    rho = alpha_distance.spearman(samples)
    with open(os.path.join(a.run, "ground_truth.json")) as f:
        truth = json.load(f)
    perf = {}
    if a.performance and os.path.exists(a.performance):
        with open(a.performance) as f:
            perf = json.load(f)
    metrics = {"use_case": a.use_case, "run": fig, "schedule": schedule, "thesis_schedule": uc["schedule"],
               "schedule_matches": schedule == uc["schedule"],
               "alpha_vs_dmin": {"moving_cycles": len(samples), "spearman": rho,
                                 "bins": [{"d_min_from_m": b[0], "d_min_to_m": b[1], "cycles": b[2], "mean_alpha": b[3]}
                                          for b in binned],
                                 "bands": [{"d_min_from_m": b[0], "d_min_to_m": b[1] if math.isfinite(b[1]) else None,
                                            "cycles": b[2], "mean_alpha": b[3]} for b in bands]},
               "ground_truth": truth, "performance": perf}
    if uc.get("stop_task"):
        metrics["stop_in_task"] = {"task": uc["stop_task"], "stop": stop}
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "metrics.json"), "w") as f:
        json.dump(metrics, f, indent=2)
    short = uc["title"].split(" (")[0]
    lab_report.gantt([run["record_file"]], os.path.join(a.out, "gantt.png"), "%s: nominal and executed" % short)
    lab_report.plot_signals([run], os.path.join(a.out, "alpha_dmin.png"), short)
    if uc.get("alpha_relation"):
        plot_alpha_vs_distance(samples, binned, os.path.join(a.out, "alpha_vs_dmin.png"), short)

    def tasks(ts):
        return "{" + ", ".join("T" + t for t in ts) + "}"

    lines = [
        "# " + uc["title"], "",
        "Generated by `rossini_bringup/scripts/use_case_report.py` from `%s`." % os.path.relpath(a.run, a.out), "",
        "## Schedule", "",
        "| | rossini (this run) | thesis (%s) |" % uc["schedule_source"], "|---|---|---|",
        "| S_H | %s | %s |" % (tasks(schedule["human"]), tasks(uc["schedule"]["human"])),
        "| S_R | %s | %s |" % (tasks(schedule["robot"]), tasks(uc["schedule"]["robot"])),
        "| same schedule | %s | |" % ("yes" if metrics["schedule_matches"] else "NO"),
        "| reassignments | %d | 0 (rescheduling not allowed) |" % fig["reassignments"],
        "| makespan [s] | %.1f | not given |" % fig["makespan_s"],
        "| nominal makespan (assignment) [s] | %.1f | not given |" % fig["nominal_makespan_s"],
        "| robot idle / human idle [s] | %.1f / %.1f | not given |" % (fig["robot_idle_s"], fig["human_idle_s"]),
        "",
    ]
    if uc.get("alpha_relation"):
        lines += alpha_section(uc, samples, bands, binned, rho)
    if uc.get("stop_task"):
        lines += behaviour_section(uc, run, fig, truth, stop)
    lines += [
        "## Safety", "",
        "| figure | this run |", "|---|---|",
        "| control cycles | %d |" % fig["control_cycles"],
        "| control period, median / max [ms] | %s |" % ("-" if not run["recorder"].get("control_period") else "%.1f / %.1f" % (
            1e3 * run["recorder"]["control_period"]["median_s"], 1e3 * run["recorder"]["control_period"]["max_s"])),
        "| ISO/TS 15066 rows checked / violations | %d / %d |" % (fig["iso_rows_checked"], fig["iso_row_violations"]),
        "| max commanded speed toward the human / v_max | %.3f |" % fig["max_speed_ratio"],
        "| minimum RS4 separation [m] | %.3f |" % fig["min_rs4_separation_m"],
        "| protective stop cycles | %d |" % fig["protective_stop_cycles"],
        "| robot task failures | %d %s |" % (fig["robot_task_failures"], fig["robot_task_failure_reasons"] or ""),
        "| against the true human: cycles checked / violations / contacts | %d / %d / %d |" % (
            truth["cycles"], truth["violations"], truth["contacts"]),
        "| minimum true distance [m] | %s |" % truth["min_distance_m"],
    ] + ([] if not truth.get("forbidden_zones") else [
        "| control cycles with a link in a human-only zone (true robot) | %d |" % truth["zone_intrusions"]]) + [
        "",
    ]
    for sensor, field in (("tracker", "latency_tracker_to_command"), ("RS4 frame", "latency_rs4_frame_to_command")):
        stats = fig[field]
        if stats:
            lines.append("Latency %s to command: median %.1f ms, p95 %.1f ms, max %.1f ms." % (
                sensor, 1e3 * stats["median_s"], 1e3 * stats["p95_s"], 1e3 * stats["max_s"]))
    lines += ["", "## Assumptions (not given by the thesis)", ""] + ["- " + s for s in uc["assumptions"]] + [""]
    for name, p in perf.items():
        lines += ["## Performance", "", "%s: %.0f s wall, rtf achieved %.2f; CPU in %% of one core: %s." % (
            name, p["wall_s"], p["rtf_achieved"], ", ".join("%s %.1f" % kv for kv in sorted(
                p["cpu_percent_of_one_core"].items(), key=lambda kv: -kv[1])[:6])), ""]
    lines += ["## Pictures", "", "![Gantt](gantt.png)", "", "![alpha and d_min](alpha_dmin.png)", ""]
    if uc.get("alpha_relation"):
        lines += ["![alpha against d_min](alpha_vs_dmin.png)", ""]
    shots = sorted(s for s in os.listdir(a.run) if s.endswith(".png") and "gantt" not in s)
    if shots:
        lines += ["Snapshots of RS4's voxel map (cf. thesis %s): " % uc["snapshot_figure"] + ", ".join(
            "[%s](%s)" % (s, os.path.relpath(os.path.join(a.run, s), a.out)) for s in shots), ""]
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines[4:14]))


if __name__ == "__main__":
    main()
