#!/usr/bin/python3
"""Report of ./rossini demo predictable (thesis section 6.1.4): reads the runs' summary.json and
predictable_state.csv (rossini_mobile/scripts/predictable_experiment.py) and writes OUT/report.md with
  fig6_4.png  joint positions and reference velocities of base x, base y, the shoulder pan and the elbow (Fig. 6.4/6.6)
  fig6_5.png  per run, the worst control point's speed toward the operator against v_max (Fig. 6.5b) and the control
              points' distance to their nominal paths against the cube bound (Fig. 6.5a)
  path.png    the end effector's (tool0, measured) path in x-y of every run (Fig. 6.7)
and Table 6.1 from the runs named `open` (the proposed planner without the obstacles) and `chapter3` (the flexible
execution layer of chapter 3 on the same cell, operator and goal) beside the thesis' figures.

    predictable_report.py --runs NAME=DIR [NAME=DIR ...] --out OUT [--wall S]
"""
import argparse
import csv
import json
import math
import os


THESIS = {"chapter3": (6.63, 19.79), "open": (3.83, 12.66)}   # Table 6.1: length [m], time [s]


def load(run):
    """(summary, PredictableState rows with ok, joints.csv rows); the chapter 3 run has no PredictableState rows."""
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    rows = []
    if os.path.exists(os.path.join(run, "predictable_state.csv")):
        with open(os.path.join(run, "predictable_state.csv")) as f:
            rows = [r for r in csv.DictReader(f) if r["ok"] == "1"]
    with open(os.path.join(run, "joints.csv")) as f:
        joints = list(csv.DictReader(f))
    return summary, rows, joints


def col(rows, key):
    return [float(r[key]) if r[key] not in ("", "inf") else math.nan for r in rows]


def plots(out, all_runs):
    runs = {name: (s, rows) for name, (s, rows, _) in all_runs.items() if rows}
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    joints = [("base_x_joint", "base x [m]"), ("base_y_joint", "base y [m]"), ("shoulder_pan_joint", "shoulder pan [rad]"),
              ("elbow_joint", "elbow [rad]")]
    fig, ax = plt.subplots(2, len(joints), figsize=(14, 6), sharex=True)
    for name, (_, rows) in runs.items():
        t = col(rows, "t")
        for k, (j, label) in enumerate(joints):
            ax[0][k].plot(t, col(rows, "q_" + j), label=name)
            ax[0][k].set_title(label)
            ax[1][k].plot(t, col(rows, "ref_" + j), label=name)
            ax[1][k].set_xlabel("t since the goal [s]")
    ax[0][0].set_ylabel("measured position")
    ax[1][0].set_ylabel("reference velocity u")
    ax[0][0].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6_4.png"), dpi=90)
    plt.close(fig)

    fig, ax = plt.subplots(2, len(runs), figsize=(6 * len(runs), 6), squeeze=False)
    for k, (name, (s, rows)) in enumerate(runs.items()):
        t = col(rows, "t")
        ax[0][k].plot(t, col(rows, "toward_human"), label="speed toward the operator (worst ISO row)")
        ax[0][k].plot(t, [min(v, 2.0) for v in col(rows, "v_max")], "--", label="v_max (3.14), cut at 2 m/s")
        ax[0][k].set_title("%s (lambda_h %.2f m)" % (name, s["lambda_h"]))
        ax[0][k].set_ylabel("[m/s]")
        ax[0][k].legend(fontsize=8)
        points = [c[4:] for c in rows[0] if c.startswith("dev_")] if rows else []
        for p in points:
            ax[1][k].plot(t, col(rows, "dev_" + p), label=p)
        ax[1][k].axhline(math.sqrt(3) * s["lambda_h"], color="k", ls=":", label="cube diagonal sqrt(3) lambda_h")
        ax[1][k].set_ylabel("distance to the nominal path [m]")
        ax[1][k].set_xlabel("t since the goal [s]")
        ax[1][k].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6_5.png"), dpi=90)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(9, 4))
    for name, (_, _, joints) in all_runs.items():
        ax.plot(col(joints, "ee_x"), col(joints, "ee_y"), label="end effector, " + name)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("End effector (tool0) in x-y (cf. Fig. 6.7)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "path.png"), dpi=90)
    plt.close(fig)


def improvement(ours, theirs):
    return 100.0 * (theirs - ours) / theirs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", nargs="+", required=True, help="NAME=DIR")
    ap.add_argument("--out", required=True)
    ap.add_argument("--wall", type=float)
    a = ap.parse_args()
    runs = {}
    for spec in a.runs:
        name, _, run = spec.partition("=")
        runs[name] = load(run)
    os.makedirs(a.out, exist_ok=True)
    plots(a.out, runs)
    lines = ["# Section 6.1.4: the safe and predictable dynamic planner", "",
             "`./rossini demo predictable` (rossini_bringup/launch/predictable.launch): mpo500_ur10e from q_i to q_f of the mobile_predictable",
             "cell. `confident` / `unconfident`: the proposed planner past the two obstacles, lambda_h 0.3 / 0.05 m, the operator",
             "of rossini_bringup/launch/predictable/operator_approach.yaml standing at the edge of the path ahead of the robot;",
             "`open`: confident, without the obstacles; `chapter3`: chapter 3's flexible execution layer (dynamic planner",
             "with beta replans, trajectory scaling 3.16) on the same cell without the obstacles and goal; in these two the operator",
             "of operator_beside.yaml stands beside the path."
             + (" Wall time of the demo: %.0f s." % a.wall if a.wall else ""), "",
             "| run | controller | lambda_h [m] | time to q_f [s] | end effector path [m] | base path [m] | max path deviation [m] "
             "| ISO-bound cycles | max speed - v_max [m/s] | replans | solve median / p99 [us] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, (s, _, _) in runs.items():
        pred = s["controller"] == "predictable"
        lines.append("| %s | %s | %s | %s | %.3f | %.3f | %s | %s | %s | %s | %s |" % (
            name, s["controller"], "%.2f" % s["lambda_h"] if pred else "-", s["time_to_goal"], s["end_effector_path"],
            s["base_path"], s["max_path_deviation"] if pred else "-", s["iso_bound_cycles"] if pred else "-",
            s["max_iso_excess"] if pred else "-", s.get("replans", "-") if not pred else "-",
            "%s / %s" % (s["solve_time_median_us"], s["solve_time_p99_us"]) if pred else "-"))
    if "open" in runs and "chapter3" in runs:
        o, c = runs["open"][0], runs["chapter3"][0]
        lines += ["", "## Table 6.1", "",
                  "| | length [m] | time [s] | thesis length [m] | thesis time [s] |", "|---|---|---|---|---|",
                  "| flexible execution and safety layers (chapter 3) | %.2f | %.2f | %.2f | %.2f |" % (
                      c["end_effector_path"], c["time_to_goal"] or math.nan, *THESIS["chapter3"]),
                  "| proposed work | %.2f | %.2f | %.2f | %.2f |" % (
                      o["end_effector_path"], o["time_to_goal"] or math.nan, *THESIS["open"]),
                  "| shorter / faster by | %.1f %% | %.1f %% | %.1f %% | %.1f %% |" % (
                      improvement(o["end_effector_path"], c["end_effector_path"]),
                      improvement(o["time_to_goal"] or math.nan, c["time_to_goal"] or math.nan),
                      improvement(THESIS["open"][0], THESIS["chapter3"][0]),
                      improvement(THESIS["open"][1], THESIS["chapter3"][1])),
                  "", "The thesis' row 'Improvement', 57.82 % and 63.89 %, is about the ratio proposed / chapter 3",
                  "(3.83 / 6.63 = 57.8 %, 12.66 / 19.79 = 64.0 %); this table gives the reduction (chapter 3 - proposed) /",
                  "chapter 3.",
                  "Chapter 3's path is longer because its beta replans take the robot around the operator; the",
                  "proposed planner stays in its tubes and keeps moving. The cell, its q_i / q_f and the operator's",
                  "motion are assumed (Fig. 6.3 and 6.7 are not in the text), so the lengths are not the thesis' own."]
    lines += ["", "The thesis (Fig. 6.4-6.6): with a confident operator the robot deviates from the planned path and keeps",
              "going; with an unconfident one the only admissible answer is to slow down and stop.", "",
              "![joints](fig6_4.png)", "", "![constraints](fig6_5.png)", "", "![path](path.png)", ""]
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    with open(os.path.join(a.out, "metrics.json"), "w") as f:
        json.dump({name: s for name, (s, _, _) in runs.items()}, f, indent=2, sort_keys=True)
    print("\n".join(line for line in lines if line.startswith("|")))


if __name__ == "__main__":
    main()
