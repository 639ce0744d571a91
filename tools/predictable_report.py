#!/usr/bin/python3
"""Report of ./rossini demo predictable (thesis section 6.1.4): reads the runs' summary.json and
predictable_state.csv (rossini_mobile/scripts/predictable_experiment.py) and writes OUT/report.md with
  fig6_4.png  joint positions and reference velocities of base x, base y, the shoulder pan and the elbow (Fig. 6.4/6.6)
  fig6_5.png  per run, the worst control point's speed toward the operator against v_max (Fig. 6.5b) and the control
              points' distance to their nominal paths against the cube bound (Fig. 6.5a)
  path.png    the end effector's path in x-y, both runs (Fig. 6.7 without the chapter 3 run)

    predictable_report.py --runs NAME=DIR [NAME=DIR ...] --out OUT [--wall S]
"""
import argparse
import csv
import json
import math
import os


def load(run):
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(run, "predictable_state.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["ok"] == "1"]
    return summary, rows


def col(rows, key):
    return [float(r[key]) if r[key] not in ("", "inf") else math.nan for r in rows]


def plots(out, runs):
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
    for name, (_, rows) in runs.items():
        ax.plot(col(rows, "wrist_3_link_x"), col(rows, "wrist_3_link_y"), label="end effector (wrist_3), " + name)
        ax.plot(col(rows, "base_link_x"), col(rows, "base_link_y"), ls="--", label="base, " + name)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "path.png"), dpi=90)
    plt.close(fig)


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
             "`./rossini demo predictable` (launch/predictable.launch): mpo500_ur10e from q_i to q_f of the mobile_predictable",
             "cell past its two obstacles, the operator of launch/predictable/operator_approach.yaml walking to the side of",
             "the path ahead of the robot; only lambda_h differs between the runs."
             + (" Wall time of the demo: %.0f s." % a.wall if a.wall else ""), "",
             "| run | lambda_h [m] | time to q_f [s] | nominal [s] | end effector path [m] | base path [m] | max path deviation [m] "
             "| ISO-bound cycles | max speed / v_max | solve median / p99 [us] |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for name, (s, _) in runs.items():
        lines.append("| %s | %.2f | %s | %s | %.3f | %.3f | %s | %d | %s | %s / %s |" % (
            name, s["lambda_h"], s["time_to_goal"], s["nominal_duration"], s["end_effector_path"], s["base_path"],
            s["max_path_deviation"], s["iso_bound_cycles"], s["max_iso_ratio"], s["solve_time_median_us"],
            s["solve_time_p99_us"]))
    lines += ["", "The thesis (Fig. 6.4-6.6): with a confident operator the robot deviates from the planned path and keeps",
              "going; with an unconfident one the only admissible answer is to slow down and stop. Its Table 6.1 (path",
              "6.63 / 3.83 m, time 19.79 / 12.66 s for chapter 3 / the proposed planner) needs the chapter 3 run on this",
              "cell without the obstacles, which this demo does not make yet (issue 17).", "",
              "![joints](fig6_4.png)", "", "![constraints](fig6_5.png)", "", "![path](path.png)", ""]
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    with open(os.path.join(a.out, "metrics.json"), "w") as f:
        json.dump({name: s for name, (s, _) in runs.items()}, f, indent=2, sort_keys=True)
    print("\n".join(lines[6:6 + 2 + len(runs)]))


if __name__ == "__main__":
    main()
