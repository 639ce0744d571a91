#!/usr/bin/python3
"""Report of the collaborative transport of thesis section 6.2.5 (./rossini demo cbf): reads the run directory of
rossini_bringup/launch/cbf.launch (summary.json, fig6_13.png and the snapshots of rossini_snapshot, snapshot_<t>.png) and writes
OUT/report.md (the thesis' statements beside this run's figures, the phases, Fig. 6.13 and the snapshots of
Fig. 6.12 a-h) and OUT/metrics.json (summary.json plus the wall time).

usage: cbf_report.py --run DIR --out DIR [--wall SECONDS] [--rtf R]
"""
import argparse
import glob
import json
import math
import os
import re
import sys

# Fig. 6.12's captions, in the order of the snapshot times of rossini_bringup/launch/cbf.launch.
FIG_6_12 = ["a: the operator walks to the load, the base follows (w_m >> w_b)",
            "b: he guides the gripper (sphere on the end effector, w_b >> w_m)",
            "c: the controller is off while he takes his end of the load",
            "d: both lift",
            "e: the operator carries the load, the base follows",
            "f: at the place stand",
            "g: both place",
            "h: placed, he steps back (controller off)"]


def where(g):
    """The gripper against its grip point (summary.json gripper_at_pick / gripper_at_place)."""
    if not g:
        return "not recorded"
    return ("%.3f m from the grip point (%.3f m across, %+.3f m in height) at %.1f s: end effector %s, grip point %s"
            % (g["distance"], g["horizontal"], g["vertical"], g["t"], g["end_effector"], g["point"]))


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    return ("%%.%df" % digits) % x


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--run", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--wall", type=float, default=float("nan"))
    ap.add_argument("--rtf", type=float, default=1.0)
    a = ap.parse_args()
    path = os.path.join(a.run, "summary.json")
    if not os.path.exists(path):
        sys.exit("cbf_report: %s does not exist: the run did not finish (see %s/launch.log)" % (path, a.run))
    with open(path) as f:
        s = json.load(f)
    os.makedirs(a.out, exist_ok=True)
    rel = os.path.relpath(a.run, a.out)

    def snap_time(p):
        m = re.search(r"snapshot_([0-9.]+)\.png$", p)
        return float(m.group(1).rstrip(".")) if m else math.inf

    snaps = sorted(glob.glob(os.path.join(a.run, "snapshot_*.png")), key=snap_time)
    off = [p for p in s["phases"] if not p["enabled"]]
    lines = ["# Collaborative transport with the CBF-QP controller (thesis section 6.2.5)", "",
             "A UR10e on a differential-drive MiR100 (`mir100_ur10e`) follows and helps a simulated operator who walks "
             "to a load, guides the pick, lifts, carries it to the place stand and places it. The robot is driven only "
             "by problem (6.34) (`rossini_mobile/CbfNodelet`, 500 Hz, OSQP); the operator's capsules come from the "
             "perception shells, the sphere of (6.22) is centred on his right wrist, R(t) and the phases come from "
             "`rossini_bringup/launch/cbf/commands.yaml` (the voice assistant and the experimenter of the thesis). The load is a "
             "picture: the simulator has no grasp or load dynamics.", "",
             "Run: `./rossini demo cbf`, %.0f s of sim time at rtf %s, %s s wall; %d control cycles (%d with the "
             "controller on)." % (s["duration_s"], a.rtf, fmt(a.wall, 0), s["cycles"], s["enabled_cycles"]), "",
             "## The thesis against this run", "",
             "| | thesis (6.2.5) | this run |", "|---|---|---|",
             "| end effector inside the safe set [0, R(t)] while the control is on | Fig. 6.13 | max beyond R: %s m "
             "(the follow row's slack, beta = 1; after each switch-on once inside), max follow slack %s m/s |"
             % (fmt(s["follow_max_excess_m"], 4), fmt(s["follow_max_slack"], 4)),
             "| outside the safe set only while the control was off | \"in the first phase and around t = 85 s ... "
             "the control was momentarily deactivated\" | more than %s m beyond R for 0.1 s or more: %s |"
             % (fmt(s["band_margin_m"], 2), "; ".join("%.1f-%.1f s (max %.2f m beyond R, %s)" % (i["start"], i["end"], i["max_excess"],
                                                                       "started while off" if not i["started_enabled"]
                                                                       else "STARTED WHILE ON")
                          for i in s["out_of_band"]) or "none"),
             "| back inside after switch-on | — | %s |"
             % ("; ".join("on at %.1f s: inside after %.2f s" % (r["enabled_at"], r["inside_after_s"])
                          for r in s["returns_inside"]) or "none"),
             "| no link within d_safe of the operator (6.24) | keypoints (link centres) | min (capsule distance to "
             "the shells - 0.3 m): %s m; max safety slack %s m/s (safety QP in %d cycles) |"
             % (fmt(s["min_safety_h_m"], 4), fmt(s["max_safety_slack"], 5), s["safety_stage_cycles"]),
             "| the base never moves sideways (6.26) | differential drive | max measured speed across the heading "
             "%s m/s |" % ("%.1e" % s["max_lateral_speed_m_s"]),
             "| approach and carry with w_m >> w_b: only the base moves | \"move only the mobile base\" | base %s m "
             "travelled, up to %s m/s; fastest arm joint %s rad travelled, up to %s rad/s (from %s s after each mode "
             "started) |" % (fmt(s["base_travel_base_only_m"], 2), fmt(s["max_base_speed_base_only_m_s"], 2),
                             fmt(s["arm_travel_base_only_rad"], 3), fmt(s["max_arm_speed_base_only_rad_s"], 3),
                             fmt(s["mode_settle_s"], 1)),
             "| pick, lift, place with w_b >> w_m: the arm moves | \"only the mobile manipulator is moved\" | base %s m "
             "travelled, up to %s m/s; fastest arm joint %s rad travelled, up to %s rad/s |"
             % (fmt(s["base_travel_arm_only_m"], 4), fmt(s["max_base_speed_arm_only_m_s"], 4),
                fmt(s["arm_travel_arm_only_rad"], 3), fmt(s["max_arm_speed_arm_only_rad_s"], 3)),
             "| one solve of (6.34) | 1 ms (Matlab Coder) | median %s us, p99 %s us, max %s us (wall, in the "
             "nodelet, both QPs; max %d OSQP iterations) |"
             % (fmt(s["solve_time_median_us"], 0), fmt(s["solve_time_p99_us"], 0), fmt(s["solve_time_max_us"], 0),
                s["max_iterations"]),
             "| braking cycles with the control on (stale or bad input, failed QP) | — | %d %s |"
             % (s["not_ok_enabled_cycles"], ", ".join(s["first_errors"])),
             "| gripper when the load is taken (6.12c) | at the load | %s |" % where(s.get("gripper_at_pick")),
             "| gripper when the load is placed (6.12h) | at the place target | %s |" % where(s.get("gripper_at_place")),
             "",
             "## Phases (rossini_bringup/launch/cbf/commands.yaml)", "", "| from [s] | to [s] | mode | controller |", "|---|---|---|---|"]
    for p in s["phases"]:
        lines.append("| %.1f | %.1f | %s | %s |" % (p["start"], p["end"], p["mode"] or "-", "on" if p["enabled"] else "off"))
    lines += ["", "## Fig. 6.13: the end effector in the safe set", "",
              "Blue: the safe set [0, R(t)] of (6.22); green: the distance between the end effector and the sphere's "
              "centre (the wrist, or in the guided phases the point that moves with it); grey: the controller off "
              "(%d intervals)." % len(off), "", "![Fig. 6.13](%s)" % os.path.join(rel, "fig6_13.png"), "",
              "## Fig. 6.12: snapshots", ""]
    if not snaps:
        lines.append("No snapshots (the renderer wrote none; see %s/launch.log)." % a.run)
    for i, p in enumerate(snaps):
        caption = FIG_6_12[i] if i < len(FIG_6_12) else ""
        lines += ["**%s** (t = %s s)" % (caption, fmt(snap_time(p), 1)), "",
                  "![%s](%s)" % (caption, os.path.join(rel, os.path.basename(p))), ""]
    lines += ["Blue sphere: R(t) around its centre (faint: controller off); green dot: the end effector; orange box: "
              "the load while carried (a picture between the gripper and the operator's wrist; the cell's load stays drawn on the pick table).", ""]
    with open(os.path.join(a.out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    metrics = dict(s, wall_s=a.wall, real_time_factor=a.rtf, snapshots=[os.path.basename(p) for p in snaps])
    with open(os.path.join(a.out, "metrics.json"), "w") as f:
        json.dump(metrics, f, indent=1)
    print("cbf_report: %s, %d snapshots" % (os.path.join(a.out, "report.md"), len(snaps)))


if __name__ == "__main__":
    main()
