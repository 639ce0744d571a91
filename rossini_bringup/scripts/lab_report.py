#!/usr/bin/python3
"""Report of a chapter 4 use case, baseline against proposed scheduler: the lab (thesis section 4.3.1) or
Datalogic (section 4.3.2).

usage: lab_report.py [--use-case lab|datalogic] --baseline DIR --proposed DIR --out DIR [--performance FILE]

Each DIR is the output of one run of rossini_bringup/launch/<use case>.launch: the scheduler's run record
(<job>_<scheduler>.yaml) and run_recorder's files (recorder.json, execution.csv, separation.csv, events.csv).
Writes into --out:
  report.md     the KPIs beside the thesis' own (lab: Fig. 4.6, eq. 4.3; Datalogic: Fig. 4.9, eq. 4.4)
  metrics.json  the same figures (field names in docs/metrics.md)
  gantt.png     nominal, baseline and proposed schedules
  alpha_dmin.png  alpha(t) and d_min(t) of both runs
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import t_res_table  # noqa: E402

USE_CASES = {
    "lab": {"title": "Lab use case (thesis section 4.3.1): slow human", "job": "lab", "equation": "4.3",
            "figure": "Fig. 4.6", "thesis": {"baseline_makespan_s": 110.0, "proposed_makespan_s": 100.0, "kpi": 0.09}},
    "datalogic": {"title": "Datalogic use case (thesis section 4.3.2): the operator late in T1 and T5",
                  "job": "datalogic", "equation": "4.4", "figure": "Fig. 4.9",
                  "thesis": {"baseline_makespan_s": 75.0, "proposed_makespan_s": 60.0, "kpi": 0.25}},
}



def gantt(records, out, title, quiet=False):
    """Draws the run records' Gantt chart with rossini_cognitive's gantt.py (rosrun: the devel or install space's)."""
    subprocess.run(["rosrun", "rossini_cognitive", "gantt.py"] + list(records) + ["--out", out, "--title", title],
                   check=True, stdout=subprocess.DEVNULL if quiet else None)

def load_run(d, job):
    records = sorted(glob.glob(os.path.join(d, job + "_*.yaml")))
    if not records:
        sys.exit("lab_report: no scheduler run record (%s_*.yaml) in %s: the run did not finish" % (job, d))
    with open(records[0]) as f:
        record = yaml.safe_load(f)
    rec_json = os.path.join(d, "recorder.json")
    if not os.path.exists(rec_json):
        sys.exit("lab_report: %s is missing: run_recorder did not write its summary" % rec_json)
    with open(rec_json) as f:
        recorder = json.load(f)

    def table(name):
        path = os.path.join(d, name)
        if not os.path.exists(path):
            return []
        with open(path) as f:
            return list(csv.DictReader(f))

    return {"dir": d, "record_file": records[0], "record": record, "recorder": recorder,
            "execution": table("execution.csv"), "separation": table("separation.csv"), "events": table("events.csv")}


def figures(run):
    k = run["record"]["kpis"]
    r = run["recorder"]
    failures = [x for x in r["robot_task_results"] if x["error"] != 0]
    reassigned = [e for e in run["events"] if e["event"] == "reassigned"]
    return {
        "scheduler": run["record"]["scheduler"],
        "makespan_s": k["makespan"],
        "nominal_makespan_s": k["nominal_makespan"],
        "human_idle_s": k["human_idle"],
        "robot_idle_s": k["robot_idle"],
        "robot_did_human_tasks": k["robot_did_human_tasks"],
        "human_did_robot_tasks": k["human_did_robot_tasks"],
        "robot_task_failures": len(failures),
        "robot_task_failure_reasons": sorted({x["reason"] for x in failures}),
        "reassignments": len(reassigned),
        "replans": r["replans"],
        "min_rs4_separation_m": r["min_rs4_separation_m"],
        "min_control_point_distance_m": r["min_control_point_distance_m"],
        "max_speed_ratio": r["max_speed_ratio"],
        "iso_rows_checked": r["iso_rows_checked"],
        "iso_row_violations": r["iso_row_violations"],
        "protective_stop_cycles": r["protective_stop_cycles"],
        "control_cycles": r["control_cycles"],
        "latency_tracker_to_command": r.get("latency_tracker_to_command"),
        "latency_rs4_frame_to_command": r.get("latency_rs4_frame_to_command"),
    }


def latency_ms(stats, key):
    return None if not stats else 1000.0 * stats[key]


def plot_signals(runs, path, title):
    fig, axes = plt.subplots(2, 1, figsize=(11, 6), sharex=True)
    for run, color in zip(runs, ["#888888", "#dd8452"]):
        label = run["record"]["scheduler"]
        ex = run["execution"]
        if ex:
            axes[0].plot([float(r["t"]) for r in ex], [float(r["alpha"]) for r in ex], color=color, lw=0.8, label=label)
        sep = [r for r in run["separation"] if r["valid"] == "1" and r["min_distance"] not in ("inf", "")]
        if sep:
            axes[1].plot([float(r["t"]) for r in sep], [float(r["min_distance"]) for r in sep], color=color, lw=0.8,
                         label=label + ", RS4 d_min")
        shells = [r for r in ex if r["min_distance"] not in ("inf", "")]
        if shells:
            axes[1].plot([float(r["t"]) for r in shells], [float(r["min_distance"]) for r in shells], color=color, lw=0.8,
                         ls="--" if sep else "-", label=label + ", nearest control point - shell")
    axes[0].set_ylabel("alpha [-]")
    axes[0].set_ylim(-0.05, 1.05)
    axes[0].legend(loc="lower right")
    axes[1].set_ylabel("d_min [m]")
    axes[1].set_xlabel("sim time [s]")
    axes[1].legend(loc="upper right")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(title + ": trajectory scaling alpha(t) and human-robot separation d_min(t)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--use-case", default="lab", choices=sorted(USE_CASES))
    ap.add_argument("--baseline", required=True)
    ap.add_argument("--proposed", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--performance", help="JSON with rtf and per-process CPU (from ./rossini demo lab)")
    a = ap.parse_args()
    uc = USE_CASES[a.use_case]
    thesis = uc["thesis"]
    base, prop = load_run(a.baseline, uc["job"]), load_run(a.proposed, uc["job"])
    fb, fp = figures(base), figures(prop)
    kpi = (fb["makespan_s"] - fp["makespan_s"]) / fp["makespan_s"]
    perf = {}
    if a.performance and os.path.exists(a.performance):
        with open(a.performance) as f:
            perf = json.load(f)
    metrics = {"use_case": a.use_case, "baseline": fb, "proposed": fp, "kpi_eq_" + uc["equation"].replace(".", "_"): kpi,
               "thesis": thesis, "performance": perf}
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "metrics.json"), "w") as f:
        json.dump(metrics, f, indent=2)
    gantt([base["record_file"], prop["record_file"]], os.path.join(a.out, "gantt.png"),
          "%s: nominal, baseline and proposed (cf. thesis %s)" % (uc["title"], uc["figure"]))
    plot_signals([base, prop], os.path.join(a.out, "alpha_dmin.png"), uc["title"].split(" (")[0])

    def row(name, key, unit="", fmt="%.1f"):
        vb, vp = fb[key], fp[key]
        show = lambda v: "-" if v is None else (fmt % v if isinstance(v, (int, float)) else str(v))  # noqa: E731
        return "| %s | %s | %s |" % (name + (" [%s]" % unit if unit else ""), show(vb), show(vp))

    lines = [
        "# %s, baseline against proposed" % uc["title"],
        "",
        "Generated by `rossini_bringup/scripts/lab_report.py` from `%s` and `%s`." % (os.path.relpath(base["dir"], a.out), os.path.relpath(prop["dir"], a.out)),
        "",
        "## Makespan",
        "",
        "| | rossini (this run) | thesis |",
        "|---|---|---|",
        "| baseline makespan [s] | %.1f | %.0f |" % (fb["makespan_s"], thesis["baseline_makespan_s"]),
        "| proposed (%s) makespan [s] | %.1f | %.0f |" % (fp["scheduler"], fp["makespan_s"], thesis["proposed_makespan_s"]),
        "| KPI of eq. %s, (T_BL - T_PR) / T_PR | %.1f %% | %.0f %% |" % (uc["equation"], 100 * kpi, 100 * thesis["kpi"]),
        "| nominal makespan (assignment) [s] | %.1f | - |" % fp["nominal_makespan_s"],
        "",
        "## Per run",
        "",
        "| figure | baseline | proposed |",
        "|---|---|---|",
        row("robot idle", "robot_idle_s", "s"),
        row("human idle", "human_idle_s", "s"),
        row("human tasks done by the robot", "robot_did_human_tasks", fmt="%d"),
        row("robot task failures handled", "robot_task_failures", fmt="%d"),
        row("reassignments", "reassignments", fmt="%d"),
        row("replans (execution layer)", "replans", fmt="%d"),
        row("minimum RS4 separation", "min_rs4_separation_m", "m", "%.3f"),
        row("minimum control point - shell distance", "min_control_point_distance_m", "m", "%.3f"),
        row("max commanded speed toward the human / v_max", "max_speed_ratio", fmt="%.3f"),
        row("ISO/TS 15066 rows checked", "iso_rows_checked", fmt="%d"),
        row("ISO/TS 15066 row violations", "iso_row_violations", fmt="%d"),
        row("protective stop cycles", "protective_stop_cycles", fmt="%d"),
        "",
        "Failure reasons: baseline %s; proposed %s." % (fb["robot_task_failure_reasons"] or "none", fp["robot_task_failure_reasons"] or "none"),
        "",
        "The shells are the tracked capsules grown by the human's speed over latency + reaction time (0.14 s), so a",
        "distance of 0 means a grown shell reached a link, not that the human touched the robot.",
        "",
        "## Latency: sensor frame to the first scaled command that used it",
        "",
        "Per new input stamp, the ScalingState stamp of the first control cycle that used it minus that stamp, in sim",
        "time. Tracker: the skeleton's measurement time (it includes the simulated tracker's delivery latency,",
        "human_sim `~latency`, 20 ms; 240 Hz, frame period 4.2 ms). RS4: the depth frames' stamp (24 Hz, 41.7 ms; only when",
        "RS4 runs: Datalogic, the lab with `--rs4`). Target of issue #8: at most 15 ms beyond the frame period.",
        "",
        "| | baseline | proposed |",
        "|---|---|---|",
    ]
    for sensor, field in (("tracker", "latency_tracker_to_command"), ("RS4 frame", "latency_rs4_frame_to_command")):
        if not any(f[field] for f in (fb, fp)):
            continue
        for name, key in (("median", "median_s"), ("p95", "p95_s"), ("max", "max_s")):
            vals = [latency_ms(f[field], key) for f in (fb, fp)]
            lines.append("| %s %s [ms] | %s | %s |" % (sensor, name, *("-" if v is None else "%.1f" % v for v in vals)))
    lines.append("")
    lines += t_res_table.markdown([(r["record"]["scheduler"], t_res_table.load(r["dir"])) for r in (base, prop)])
    if perf:
        procs = sorted({p for run in perf.values() for p in run.get("cpu_percent_of_one_core", {})})
        runs = list(perf.keys())
        lines += ["## Performance", "", "rtf achieved = sim makespan / wall time of the run (launch included); CPU in % of one core",
                  "(`ps` cumulative CPU time over the wall time).", "",
                  "| | " + " | ".join(runs) + " |", "|---|" + "---|" * len(runs),
                  "| wall [s] | " + " | ".join("%.0f" % perf[r]["wall_s"] for r in runs) + " |",
                  "| rtf achieved | " + " | ".join("%.2f" % perf[r]["rtf_achieved"] for r in runs) + " |"]
        for p_ in procs:
            lines.append("| CPU %s | " % p_ + " | ".join("%.1f" % perf[r]["cpu_percent_of_one_core"].get(p_, 0.0) for r in runs) + " |")
        lines.append("")
    lines += ["## Pictures", "", "![Gantt](gantt.png)", "", "![alpha and d_min](alpha_dmin.png)", ""]
    for run in (base, prop):
        shots = sorted(glob.glob(os.path.join(run["dir"], "*.png")))
        shots = [s for s in shots if "gantt" not in os.path.basename(s)]
        if shots:
            lines.append("Snapshots, %s: %s" % (run["record"]["scheduler"], ", ".join(
                "[%s](%s)" % (os.path.basename(s), os.path.relpath(s, a.out)) for s in shots)))
            lines.append("")
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines[4:14]))


if __name__ == "__main__":
    main()
