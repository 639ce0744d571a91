#!/usr/bin/python3
"""Experiment driver of thesis section 6.1.4 (launch/predictable.launch): the safe and predictable dynamic planner
(rossini_mobile/PredictableNodelet) takes the mobile manipulator from q_i to q_f while the scripted operator comes
close.

Once the nodelet publishes its first rossini_msgs/PredictableState, the driver sends the goal of the cell's task
`~task` (its first goal vector, joint names from the URDF) at sim time `~start_time`, records every PredictableState
and joint state, and ends when the state says `finished` or at `~duration` sim seconds after the goal. It writes
into `~out`:
  predictable_state.csv  t (since the goal), ok, error, trajectory_time, per control point its position (at q^v),
                         cube and path deviation, the worst ISO row (speed toward the operator, v_max), the measured
                         base x, y, yaw and arm joints, the reference and command velocities, QPs, solve time
  summary.json           the figures test/check_predictable.py asserts and tools/predictable_report.py prints
  progress.json          every 2 s of sim time (tools/launch_runner.py prints it)
then exits (the node is required: the launch ends with it). Exits non-zero naming what is missing if no
PredictableState arrives or the goal is refused.
"""
import csv
import json
import math
import os
import sys
import threading
import time

import rospy
import yaml
from sensor_msgs.msg import JointState
from rossini_msgs.msg import PredictableState

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cbf_transport import chain_joints  # noqa: E402  (the URDF's moving joints, one rule for both drivers)

# Topic names: rossini_ros/topics.h (kPredictableState, kPredictableGoal, kJointStates).
STATE_TOPIC = "/mobile/predictable_state"
GOAL_TOPIC = "/mobile/predictable_goal"
JOINTS_TOPIC = "/joint_states"
STILL = 1e-3   # [m/s, rad/s] a command below this on every joint is "stopped"


def task_goal(cell_file, task):
    """The first goal vector of the cell's task `task`. Raises ValueError naming the file and the task."""
    with open(cell_file) as f:
        cell = yaml.safe_load(f)
    for t in cell.get("tasks") or []:
        if str(t.get("task")) == str(task):
            return [float(v) for v in t["goals"][0]]
    raise ValueError("%s: no task '%s'" % (cell_file, task))


def path_length(points):
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


class Recorder:
    def __init__(self, joint_names):
        self.lock = threading.Lock()
        self.joint_names = joint_names
        self.index = None
        self.q = None          # last measured chain positions
        self.states = []       # dicts, one per PredictableState after the goal
        self.first = None      # the first PredictableState
        self.last = None
        self.t_goal = None

    def on_joints(self, m):
        if self.index is None:
            if not all(n in m.name for n in self.joint_names):
                return
            self.index = [list(m.name).index(n) for n in self.joint_names]
        if len(m.position) < len(m.name):
            return
        with self.lock:
            self.q = [m.position[i] for i in self.index]

    def on_state(self, m):
        with self.lock:
            if self.first is None:
                self.first = m
            self.last = m
            if self.t_goal is None:
                return
            ratio, toward, vmax = 0.0, 0.0, math.inf
            for v, vm in zip(m.toward_human, m.v_max):
                r = v / vm if vm > 1e-9 else (math.inf if v > 1e-9 else 0.0)
                if r > ratio or (toward == 0.0 and vm < vmax):
                    ratio, toward, vmax = max(r, ratio), v, vm
            self.states.append({
                "t": m.header.stamp.to_sec() - self.t_goal, "ok": m.ok, "error": m.error,
                "trajectory_time": m.trajectory_time, "duration": m.duration, "finished": m.finished,
                "lambda_h": m.lambda_h, "points": [(p.x, p.y, p.z) for p in m.points], "cubes": list(m.cubes),
                "deviation": list(m.path_deviation), "ratio": ratio, "toward": toward, "v_max": vmax,
                "reference": list(m.reference), "command": list(m.command), "qp_solves": m.qp_solves,
                "solve_time": m.solve_time, "relaxed": m.acceleration_relaxed, "q": list(self.q or [])})


def summarize(rec, lambda_h):
    s = rec.states
    moving = [st for st in s if st["ok"] and any(abs(c) > STILL for c in st["command"])]
    finished = next((st["t"] for st in s if st["finished"]), None)
    errors = sorted({st["error"].split(":")[0] for st in s if not st["ok"]})
    # Stopped while the plan runs: every commanded velocity ~0 before the end of q_des (Fig. 6.6).
    stopped = longest = run = 0.0
    for a, b in zip(s, s[1:]):
        dt = b["t"] - a["t"]
        if 0 < dt < 0.5 and a["ok"] and not a["finished"] and all(abs(c) < STILL for c in a["command"]) \
                and a["trajectory_time"] < a["duration"]:
            stopped += dt
            run += dt
            longest = max(longest, run)
        else:
            run = 0.0
    ee = [st["points"][-1] for st in s if st["points"]]
    base = [st["q"][:2] for st in s if len(st["q"]) >= 2]
    dev = [max(st["deviation"]) for st in s if st["deviation"]]
    worst = max(s, key=lambda st: st["ratio"]) if s else None
    solve = sorted(st["solve_time"] for st in s if st["ok"])
    return {
        "cycles": len(s),
        "lambda_h": lambda_h,
        "finished": finished is not None,
        "time_to_goal": round(finished, 3) if finished is not None else None,
        "nominal_duration": round(max(st["duration"] for st in s), 3) if s else None,
        "end_effector_path": round(path_length(ee), 3),
        "base_path": round(path_length(base), 3),
        "max_path_deviation": round(max(dev), 4) if dev else None,
        "max_iso_ratio": round(worst["ratio"], 4) if worst else None,
        "max_iso_ratio_at": round(worst["t"], 3) if worst else None,
        "iso_bound_cycles": sum(1 for st in moving if st["ratio"] > 0.98),
        "moving_cycles": len(moving),
        "time_stopped": round(stopped, 3),
        "longest_stop": round(longest, 3),
        "not_ok_cycles": sum(1 for st in s if not st["ok"]),
        "errors": errors,
        "relaxed_cycles": sum(1 for st in s if st["relaxed"]),
        "solve_time_median_us": round(1e6 * solve[len(solve) // 2], 1) if solve else None,
        "solve_time_p99_us": round(1e6 * solve[min(len(solve) - 1, int(0.99 * len(solve)))], 1) if solve else None,
    }


def write_csv(path, rec, joint_names, points):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        head = ["t", "ok", "error", "trajectory_time"]
        for p in points:
            head += ["%s_%s" % (p, a) for a in ("x", "y", "z")] + ["cube_" + p, "dev_" + p]
        head += ["toward_human", "v_max"] + ["q_" + n for n in joint_names] + ["ref_" + n for n in joint_names]
        head += ["cmd_" + n for n in joint_names] + ["qp_solves", "solve_time"]
        w.writerow(head)
        for st in rec.states:
            row = ["%.4f" % st["t"], int(st["ok"]), st["error"], "%.4f" % st["trajectory_time"]]
            for k in range(len(points)):
                if k < len(st["points"]):
                    row += ["%.4f" % c for c in st["points"][k]] + [st["cubes"][k], "%.4f" % st["deviation"][k]]
                else:
                    row += [""] * 5
            row += ["%.4f" % st["toward"], "%.4f" % st["v_max"] if math.isfinite(st["v_max"]) else "inf"]
            for key in ("q", "reference", "command"):
                vals = st[key] if len(st[key]) == len(joint_names) else [math.nan] * len(joint_names)
                row += ["%.5f" % v for v in vals]
            row += [st["qp_solves"], "%.6f" % st["solve_time"]]
            w.writerow(row)


def main():
    rospy.init_node("predictable_experiment")
    out = rospy.get_param("~out")
    duration = float(rospy.get_param("~duration", 30.0))
    start_time = float(rospy.get_param("~start_time", 2.0))
    cell_file = rospy.get_param("~cell_file")
    task = str(rospy.get_param("~task", "1"))
    lambda_h = float(rospy.get_param("~lambda_h"))
    os.makedirs(out, exist_ok=True)
    for name in ("summary.json", "progress.json"):
        if os.path.exists(os.path.join(out, name)):
            os.remove(os.path.join(out, name))
    joint_names = chain_joints(rospy.get_param("/robot_description"))
    try:
        goal = task_goal(cell_file, task)
    except (ValueError, KeyError, IndexError) as e:
        rospy.logfatal("experiment: %s", e)
        sys.exit(2)
    if len(goal) != len(joint_names):
        rospy.logfatal("experiment: task %s of %s has %d values, the model %d joints", task, cell_file, len(goal),
                       len(joint_names))
        sys.exit(2)

    rec = Recorder(joint_names)
    rospy.Subscriber(STATE_TOPIC, PredictableState, rec.on_state, queue_size=2000, tcp_nodelay=True)
    rospy.Subscriber(JOINTS_TOPIC, JointState, rec.on_joints, queue_size=2000, tcp_nodelay=True)
    goal_pub = rospy.Publisher(GOAL_TOPIC, JointState, queue_size=1, latch=True)
    deadline = time.time() + 60.0
    while not rospy.is_shutdown() and (rec.first is None or rec.q is None):
        if time.time() > deadline:
            rospy.logfatal("experiment: no rossini_msgs/PredictableState on %s or joint state within 60 s wall: is "
                           "the PredictableNodelet running and the simulated robot publishing?", STATE_TOPIC)
            sys.exit(3)
        rospy.sleep(0.02)
    while not rospy.is_shutdown() and rospy.Time.now().to_sec() < start_time:
        rospy.sleep(0.01)
    msg = JointState(name=joint_names, position=goal)
    msg.header.stamp = rospy.Time.now()
    with rec.lock:
        rec.t_goal = msg.header.stamp.to_sec()
    goal_pub.publish(msg)
    rospy.loginfo("experiment: goal of task %s sent at %.3f s, lambda_h %.3f m, out %s", task, rec.t_goal, lambda_h, out)

    next_progress = 2.0
    while not rospy.is_shutdown():
        rospy.sleep(0.05)
        with rec.lock:
            last = rec.last
            elapsed = rospy.Time.now().to_sec() - rec.t_goal
            if rec.states and rec.states[-1]["error"].startswith("goal refused"):
                rospy.logfatal("experiment: the goal was refused: %s", rec.states[-1]["error"])
                sys.exit(4)
            done = bool(rec.states) and rec.states[-1]["finished"]
        if elapsed >= next_progress:
            with open(os.path.join(out, "progress.json"), "w") as f:
                json.dump({"t": round(elapsed, 1), "q_des": "%.1f / %.1f s" % (last.trajectory_time, last.duration),
                           "ok": last.ok, "error": last.error[:40]}, f)
            next_progress += 2.0
        if done or elapsed >= duration:
            break
    with rec.lock:
        summary = summarize(rec, lambda_h)
        summary.update({"task": task, "goal": goal, "requested_duration": duration})
        write_csv(os.path.join(out, "predictable_state.csv"), rec, joint_names, list(rec.last.control_points))
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2, sort_keys=True)
    rospy.loginfo("experiment: %s", json.dumps(summary, sort_keys=True))


if __name__ == "__main__":
    main()
