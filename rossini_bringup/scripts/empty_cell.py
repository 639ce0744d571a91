#!/usr/bin/python3
"""RS4 in the empty lab cell (issue 14 item 4, "no false stops"): the whole composition (rossini_bringup/launch/lab.launch
rs4:=true: the depth cameras, RS4, the shells, the scheduler, the execution layer, the run recorder) runs the lab job's
robot tasks while the operator stands outside the monitored volume (the lab's human_start.yaml, no task for him), and
counts what RS4 made of the robot alone: frames with human voxels, frames with stop, invalid frames (by reason) and
the control cycles held or stopped because of RS4.

The job is made from rossini_cognitive/jobs/lab.yaml (the one task table): the tasks the robot can do, the operator
made incapable of them, precedences among them kept. Written to OUT/job.yaml.

    /usr/bin/python3 rossini_bringup/scripts/empty_cell.py [--out DIR] [--rtf R] [--port P] [--cameras cam_nw,cam_ne,cam_sw,cam_se] [--timeout S]

Prints a table and writes OUT/summary.json. Exit code 0 when the job was done, else 1. Run by ./rossini bench
(a measurement, not a test: no threshold is asserted here).
"""
import argparse
import collections
import json
import math
import os
import subprocess
import sys

import rosbag
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def robot_only_job(job_file):
    """The job of `job_file` with the tasks the robot cannot do removed and the operator incapable of the rest."""
    with open(job_file) as f:
        job = yaml.safe_load(f)
    kept = [t for t in job["tasks"] if t.get("robot", {}).get("capable", True)]
    ids = {t["id"] for t in kept}
    for t in kept:
        t["human"] = {"capable": False, "cost": t["human"]["cost"]}
        for key in ("successors", "predecessors"):
            if key in t:
                t[key] = [i for i in t[key] if i in ids]
    job["tasks"] = kept
    job["job"]["description"] = job["job"].get("description", "") + " (robot tasks only, no operator)"
    return job


def summarize(out):
    with open(os.path.join(out, "recorder.json")) as f:
        rec = json.load(f)
    frames = valid = human = stop = 0
    invalid = collections.Counter()
    max_voxels = 0
    holds = collections.Counter()
    cycles = moving = 0
    with rosbag.Bag(os.path.join(out, "run.bag")) as bag:
        for _, m, _ in bag.read_messages(topics=["/rs4/separation"]):
            frames += 1
            valid += m.valid
            stop += m.stop
            if not m.valid:
                # The reason names a camera and a time: keep its kind ("camera cam_nw: silent for ...")
                invalid[m.reason.split(" for ")[0].split(" (")[0][:70]] += 1
            if m.valid and m.human_voxels > 0:
                human += 1
                max_voxels = max(max_voxels, m.human_voxels)
        for _, m, _ in bag.read_messages(topics=["/execution/scaling_state"]):
            cycles += 1
            if m.hold_reason and m.hold_reason != "idle: no trajectory":
                holds[m.hold_reason.split(":")[0][:60]] += 1
            elif not m.hold_reason:
                moving += 1
    record = [f for f in os.listdir(out) if f.startswith("lab_") and f.endswith(".yaml")]
    makespan = None
    if record:
        with open(os.path.join(out, record[0])) as f:
            makespan = yaml.safe_load(f).get("kpis", {}).get("makespan")
    return {
        "job_done": bool(record),
        "makespan_s": makespan,
        "rs4_frames": frames,
        "rs4_valid_frames": valid,
        "rs4_invalid_by_reason": dict(invalid),
        "rs4_frames_with_human_voxels": human,
        "rs4_max_human_voxels": max_voxels,
        "rs4_stop_frames": stop,
        "control_cycles": cycles,
        "cycles_with_a_trajectory": moving,
        "held_cycles_by_reason": dict(holds),
        "rs4_stop_cycles": rec.get("rs4_stop_cycles"),
        "protective_stop_cycles": rec.get("protective_stop_cycles"),
        "min_rs4_separation_m": rec.get("min_rs4_separation_m"),
        "latency_rs4_frame_to_command": rec.get("latency_rs4_frame_to_command"),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "empty_cell"))
    ap.add_argument("--rtf", type=float, default=0.5, help="real-time factor (0.5: the two cores keep four cameras)")
    ap.add_argument("--port", type=int, default=int(os.environ.get("ROSSINI_ROS_PORT", "11390")))
    ap.add_argument("--cameras", default="cam_nw,cam_ne,cam_sw,cam_se")
    ap.add_argument("--timeout", type=float, default=900.0, help="[s] wall")
    a = ap.parse_args()
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    for f in os.listdir(out):
        if f.startswith("lab_") or f in ("run.bag", "recorder.json"):
            os.remove(os.path.join(out, f))
    job_file = os.path.join(out, "job.yaml")
    with open(job_file, "w") as f:
        yaml.safe_dump(robot_only_job(os.path.join(ROOT, "rossini_cognitive", "jobs", "lab.yaml")), f, sort_keys=False)
    cameras = [c for c in a.cameras.split(",") if c]
    if not 1 <= len(cameras) <= 4:
        sys.exit("empty_cell: --cameras takes one to four of the lab's cameras, not '%s'" % a.cameras)
    args = ["job:=" + job_file, "scheduler:=penalty", "out:=" + out, "real_time_factor:=%g" % a.rtf,
            "snapshots:=false", "rs4:=true", "bag:=" + os.path.join(out, "run.bag")]
    args += ["camera_%d:=%s" % (i + 1, c) for i, c in enumerate(cameras)]
    cmd = ["/usr/bin/python3", os.path.join(HERE, "launch_runner.py"), "--port", str(a.port),
           "--log", os.path.join(out, "launch.log"), "--label", "empty_cell", "--progress",
           os.path.join(out, "progress.json"), "--timeout", "%g" % a.timeout, "--expect-exit", "scheduler",
           "--ignore-death", "rosbag_record,snapshot_renderer,capsule_markers,cell_markers",
           os.path.join(ROOT, "rossini_bringup", "launch", "lab.launch")] + args
    print("empty_cell: %d cameras (%s), rtf %g, outputs in %s" % (len(cameras), ", ".join(cameras), a.rtf, out),
          flush=True)
    rc = subprocess.call(cmd)
    if not os.path.exists(os.path.join(out, "recorder.json")):
        sys.exit("empty_cell: the run wrote no recorder.json (launch_runner exit %d); see %s/launch.log" % (rc, out))
    s = summarize(out)
    s.update({"cameras": cameras, "real_time_factor": a.rtf, "launch_runner_exit": rc})
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(s, f, indent=1, sort_keys=True)
    lat = s["latency_rs4_frame_to_command"] or {}
    rows = [
        ("job done (makespan, sim s)", "%s (%s)" % (s["job_done"], s["makespan_s"])),
        ("RS4 frames / valid", "%d / %d" % (s["rs4_frames"], s["rs4_valid_frames"])),
        ("invalid frames by reason", ", ".join("%s: %d" % kv for kv in sorted(s["rs4_invalid_by_reason"].items()))
         or "none"),
        ("valid frames with human voxels (most voxels)",
         "%d (%d)" % (s["rs4_frames_with_human_voxels"], s["rs4_max_human_voxels"])),
        ("frames with stop", str(s["rs4_stop_frames"])),
        ("control cycles / with a trajectory, not held", "%d / %d" % (s["control_cycles"],
                                                                      s["cycles_with_a_trajectory"])),
        ("held cycles by reason", ", ".join("%s: %d" % kv for kv in sorted(s["held_cycles_by_reason"].items()))
         or "none"),
        ("cycles that used an RS4 stop", str(s["rs4_stop_cycles"])),
        ("protective-stop cycles", str(s["protective_stop_cycles"])),
        ("RS4 frame -> command p95 / max [ms]", "%s / %s" % tuple(
            "%.0f" % (1000 * lat[k]) if isinstance(lat.get(k), float) and math.isfinite(lat[k]) else "-"
            for k in ("p95_s", "max_s"))),
    ]
    width = max(len(r[0]) for r in rows)
    print("| %-*s | value |" % (width, "RS4 in the empty lab cell"))
    print("|%s|---|" % ("-" * (width + 2)))
    for k, v in rows:
        print("| %-*s | %s |" % (width, k, v))
    return 0 if s["job_done"] else 1


if __name__ == "__main__":
    sys.exit(main())
