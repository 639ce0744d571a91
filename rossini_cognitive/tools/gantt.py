#!/usr/bin/python3
"""Gantt charts of rossini run records (like the thesis' Fig. 4.6 and 4.9).

usage: gantt.py RECORD.yaml [RECORD.yaml ...] --out FILE.png [--title TEXT]

Each record (written by the scheduler node or simulate_job) gives one panel for its nominal schedule (the
first record only) and one for what was executed, with idle times, makespan and job-quality values.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

COLORS = {"human": "#4c72b0", "robot": "#dd8452"}


def panel(ax, timeline, title, kpis=None, quality=None):
    rows = {"robot": 0, "human": 1}
    for e in timeline:
        y = rows[e["agent"]]
        start, end = float(e["start"]), float(e["end"])
        failed = not e.get("success", True)
        home = e["task"] == "home"
        ax.barh(y, end - start, left=start, height=0.6, color="white" if failed or home else COLORS[e["agent"]],
                edgecolor=COLORS[e["agent"]] if failed or home else "white", hatch="//" if failed else ("..") if home else None,
                linewidth=1.2)
        label = ("T" + str(e["task"])) if not home else "home"
        ax.text((start + end) / 2, y, label + (" x" if failed else ""), ha="center", va="center", fontsize=8,
                color="black" if failed or home else "white")
    ax.set_yticks([0, 1])
    ax.set_yticklabels(["robot", "human"])
    ax.set_xlabel("time [s]")
    text = title
    if kpis:
        text += "  —  makespan %.1f s, idle: human %.1f s, robot %.1f s" % (
            kpis["makespan"], kpis["human_idle"], kpis["robot_idle"])
        if kpis.get("robot_failures"):
            text += ", robot failures %d" % kpis["robot_failures"]
    if quality:
        text += "  " + ", ".join("K_%s %.2f" % (k, v) for k, v in quality.items())
    ax.set_title(text, fontsize=9, loc="left")
    ax.grid(axis="x", alpha=0.3)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("records", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    args = ap.parse_args()
    records = []
    for path in args.records:
        try:
            with open(path) as f:
                records.append(yaml.safe_load(f))
        except (OSError, yaml.YAMLError) as err:
            print("gantt.py: cannot read %s: %s" % (path, err), file=sys.stderr)
            return 2
    panels = 1 + len(records)
    fig, axes = plt.subplots(panels, 1, figsize=(11, 1.9 * panels + 0.6), sharex=True, squeeze=False)
    first = records[0]
    nominal_end = max((float(e["end"]) for e in first["nominal"]), default=0.0)
    panel(axes[0][0], first["nominal"], "nominal (%s)" % first["job"],
          {"makespan": first["kpis"]["nominal_makespan"], "human_idle": nominal_end - sum(
              float(e["end"]) - float(e["start"]) for e in first["nominal"] if e["agent"] == "human"),
           "robot_idle": nominal_end - sum(float(e["end"]) - float(e["start"]) for e in first["nominal"]
                                           if e["agent"] == "robot")})
    for i, r in enumerate(records):
        panel(axes[i + 1][0], r["executed"], "executed — %s scheduler" % r["scheduler"], r["kpis"], r.get("job_quality"))
    if args.title:
        fig.suptitle(args.title, fontsize=11)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print("gantt.py: wrote %s" % args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
