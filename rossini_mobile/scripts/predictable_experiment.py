#!/usr/bin/python3
"""Experiment driver of thesis section 6.1.4 (rossini_bringup/launch/predictable.launch): the safe and predictable dynamic planner
(rossini_mobile/PredictableNodelet, `~controller` predictable) or chapter 3's flexible execution layer
(rossini_execution/ExecutionNodelet, `~controller` flexible, for Table 6.1) takes the mobile manipulator from q_i to
q_f while the scripted operator comes close.

predictable: once the nodelet publishes its first rossini_msgs/PredictableState, the driver sends the goal of the
cell's task `~task` (its first goal vector, joint names from the URDF) at sim time `~start_time`, records every
PredictableState and joint state, and ends when the state says `finished` or at `~duration` sim seconds after the
goal. flexible: it sends ExecuteTask `~task` at `~start_time` and ends with its result. In both, the end effector's
path (tool0, the URDF's forward kinematics of the measured joints) and the base's are measured the same way. It
writes into `~out`:
  predictable_state.csv  t (since the goal), ok, error, trajectory_time, per control point its position (at q^v),
                         cube and path deviation, the worst ISO row (speed toward the operator, v_max), the measured
                         base x, y, yaw and arm joints, the reference and command velocities, QPs, solve time
  summary.json           the figures test/check_predictable.py asserts and rossini_bringup/scripts/predictable_report.py prints
  progress.json          every 2 s of sim time (rossini_bringup/scripts/launch_runner.py prints it)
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

import actionlib
import numpy as np
import rospy
import yaml
from xml.etree import ElementTree
from sensor_msgs.msg import JointState
from rossini_msgs.msg import ExecuteTaskAction, ExecuteTaskGoal, PredictableState

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cbf_transport import chain_joints  # noqa: E402  (the URDF's moving joints, one rule for both drivers)

# Topic names: rossini_ros/topics.h (kPredictableState, kPredictableGoal, kJointStates).
STATE_TOPIC = "/mobile/predictable_state"
GOAL_TOPIC = "/mobile/predictable_goal"
JOINTS_TOPIC = "/joint_states"
EXECUTE_ACTION = "/execution/execute_task"   # rossini_ros/topics.h kExecuteTaskAction
STILL = 1e-3   # [m/s, rad/s] a command below this on every joint is "stopped"


def task_goal(cell_file, task):
    """The first goal vector of the cell's task `task`. Raises ValueError naming the file and the task."""
    with open(cell_file) as f:
        cell = yaml.safe_load(f)
    for t in cell.get("tasks") or []:
        if str(t.get("task")) == str(task):
            return [float(v) for v in t["goals"][0]]
    raise ValueError("%s: no task '%s'" % (cell_file, task))


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def axis_rotation(axis, angle):
    k = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


class UrdfChain:
    """Forward kinematics of a URDF's serial chain from its root to `tip` (for the measured end-effector path: the
    same figure for both controllers of Table 6.1)."""

    def __init__(self, urdf, tip):
        joints = {j.find("child").get("link"): j for j in ElementTree.fromstring(urdf).iter("joint")}
        chain, link = [], tip
        while link in joints:
            chain.append(joints[link])
            link = joints[link].find("parent").get("link")
        self.joints = []
        for j in reversed(chain):
            o = j.find("origin")
            xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
            rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
            a = j.find("axis")
            axis = [float(v) for v in (a.get("xyz") if a is not None else "1 0 0").split()]
            self.joints.append((j.get("name"), j.get("type"), np.array(xyz), rpy_matrix(*rpy), axis))
        if not self.joints:
            raise ValueError("the URDF has no joint chain to '%s'" % tip)

    def position(self, q):
        """[m] the tip in the root frame for {joint name: position}."""
        R, p = np.eye(3), np.zeros(3)
        for name, kind, xyz, rot, axis in self.joints:
            p = p + R @ xyz
            R = R @ rot
            if kind in ("revolute", "continuous"):
                R = R @ axis_rotation(axis, q[name])
            elif kind == "prismatic":
                p = p + R @ (np.asarray(axis, dtype=float) * q[name])
        return tuple(p)


def path_length(points):
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


class Recorder:
    def __init__(self, joint_names):
        self.lock = threading.Lock()
        self.joint_names = joint_names
        self.index = None
        self.q = None          # last measured chain positions
        self.states = []       # dicts, one per PredictableState after the goal
        self.joints = []       # (t since the goal, measured chain positions)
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
            if self.t_goal is not None:
                self.joints.append((m.header.stamp.to_sec() - self.t_goal, self.q))

    def on_state(self, m):
        with self.lock:
            if self.first is None:
                self.first = m
            self.last = m
            if self.t_goal is None:
                return
            # The worst ISO row: the largest excess of the speed toward the operator over v_max [m/s] (the rows
            # hold within the QP's tolerance, so a row at v_max = 0 has no meaningful ratio).
            excess, toward, vmax = -math.inf, 0.0, math.inf
            for v, vm in zip(m.toward_human, m.v_max):
                if v - vm > excess:
                    excess, toward, vmax = v - vm, v, vm
            self.states.append({
                "t": m.header.stamp.to_sec() - self.t_goal, "ok": m.ok, "error": m.error,
                "trajectory_time": m.trajectory_time, "duration": m.duration, "finished": m.finished,
                "lambda_h": m.lambda_h, "points": [(p.x, p.y, p.z) for p in m.points], "cubes": list(m.cubes),
                "deviation": list(m.path_deviation), "excess": excess, "toward": toward, "v_max": vmax,
                "reference": list(m.reference), "command": list(m.command), "qp_solves": m.qp_solves,
                "solve_time": m.solve_time, "relaxed": m.acceleration_relaxed, "q": list(self.q or [])})


def measured_paths(rec, fk, t_end):
    """The measured samples up to t_end [s since the goal] as rows (t, q, end effector) and the lengths [m] of the
    end effector's and the base's paths."""
    rows = [(t, q, fk.position(dict(zip(rec.joint_names, q)))) for t, q in rec.joints if t <= t_end + 1e-9]
    return rows, path_length([r[2] for r in rows]), path_length([r[1][:2] for r in rows])


def write_joints(path, rows, joint_names):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t"] + ["q_" + n for n in joint_names] + ["ee_x", "ee_y", "ee_z"])
        for t, q, ee in rows:
            w.writerow(["%.4f" % t] + ["%.5f" % v for v in q] + ["%.4f" % c for c in ee])


def summarize_predictable(rec, lambda_h):
    s = rec.states
    moving = [st for st in s if st["ok"] and any(abs(c) > STILL for c in st["command"])]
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
    dev = [max(st["deviation"]) for st in s if st["deviation"]]
    worst = max(s, key=lambda st: st["excess"]) if s else None
    solve = sorted(st["solve_time"] for st in s if st["ok"])
    return {
        "cycles": len(s),
        "lambda_h": lambda_h,
        "nominal_duration": round(max(st["duration"] for st in s), 3) if s else None,
        "max_path_deviation": round(max(dev), 4) if dev else None,
        "max_iso_excess": float("%.3g" % worst["excess"]) if worst and math.isfinite(worst["excess"]) else None,
        "max_iso_excess_at": round(worst["t"], 3) if worst else None,
        # bound: within 2 % of v_max (or 1 mm/s of it when v_max is below 5 cm/s)
        "iso_bound_cycles": sum(1 for st in moving if st["excess"] > -max(0.02 * st["v_max"], 1e-3)),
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


def wait_for_start(rec, controller, start_time):
    """Waits for the robot's joint state (and the nodelet's first PredictableState), then for sim time start_time.
    Exits 3 naming what is missing after 60 s wall."""
    deadline = time.time() + 60.0
    while not rospy.is_shutdown() and (rec.q is None or (controller == "predictable" and rec.first is None)):
        if time.time() > deadline:
            rospy.logfatal("experiment: no joint state on %s%s within 60 s wall: is the simulated robot running%s?",
                           JOINTS_TOPIC, "" if controller != "predictable" else " or PredictableState on " + STATE_TOPIC,
                           "" if controller != "predictable" else " and the PredictableNodelet loaded")
            sys.exit(3)
        rospy.sleep(0.02)
    while not rospy.is_shutdown() and rospy.Time.now().to_sec() < start_time:
        rospy.sleep(0.01)


def run_predictable(rec, out, joint_names, goal, task, duration, lambda_h):
    """Sends the goal on GOAL_TOPIC; returns the time [s since the goal] at q_f or None."""
    goal_pub = rospy.Publisher(GOAL_TOPIC, JointState, queue_size=1, latch=True)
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
            done = next((st["t"] for st in rec.states if st["finished"]), None)
        if elapsed >= next_progress:
            with open(os.path.join(out, "progress.json"), "w") as f:
                json.dump({"t": round(elapsed, 1), "q_des": "%.1f / %.1f s" % (last.trajectory_time, last.duration),
                           "ok": last.ok, "error": last.error[:40]}, f)
            next_progress += 2.0
        if done is not None or elapsed >= duration:
            return done


def run_flexible(rec, out, task, duration):
    """Sends ExecuteTask `task`; returns (time [s since the goal] at q_f or None, the result's fields)."""
    client = actionlib.SimpleActionClient(EXECUTE_ACTION, ExecuteTaskAction)
    if not client.wait_for_server(rospy.Duration(60.0)):
        rospy.logfatal("experiment: the ExecuteTask action server %s did not come up within 60 s (sim time)",
                       EXECUTE_ACTION)
        sys.exit(3)
    with rec.lock:
        rec.t_goal = rospy.Time.now().to_sec()
    client.send_goal(ExecuteTaskGoal(task_id=task))
    rospy.loginfo("experiment: ExecuteTask %s sent at %.3f s (chapter 3), out %s", task, rec.t_goal, out)
    if not client.wait_for_result(rospy.Duration(duration)):
        client.cancel_goal()
        client.wait_for_result(rospy.Duration(5.0))
    r = client.get_result()
    t = rospy.Time.now().to_sec() - rec.t_goal
    result = {"error": int(r.error) if r else -1, "reason": r.reason if r else "no result within %.0f s" % duration,
              "replans": int(r.replans) if r else 0}
    return (t if r is not None and r.error == 0 else None), result


def main():
    rospy.init_node("predictable_experiment")
    out = rospy.get_param("~out")
    controller = rospy.get_param("~controller", "predictable")
    duration = float(rospy.get_param("~duration", 30.0))
    start_time = float(rospy.get_param("~start_time", 2.0))
    cell_file = rospy.get_param("~cell_file")
    task = str(rospy.get_param("~task", "1"))
    lambda_h = float(rospy.get_param("~lambda_h"))
    tip = rospy.get_param("~end_effector", "tool0")
    if controller not in ("predictable", "flexible"):
        rospy.logfatal("experiment: ~controller must be predictable or flexible, not '%s'", controller)
        sys.exit(2)
    os.makedirs(out, exist_ok=True)
    for name in ("summary.json", "progress.json"):
        if os.path.exists(os.path.join(out, name)):
            os.remove(os.path.join(out, name))
    urdf = rospy.get_param("/robot_description")
    joint_names = chain_joints(urdf)
    try:
        goal = task_goal(cell_file, task)
        fk = UrdfChain(urdf, tip)
    except (ValueError, KeyError, IndexError) as e:
        rospy.logfatal("experiment: %s", e)
        sys.exit(2)
    if len(goal) != len(joint_names):
        rospy.logfatal("experiment: task %s of %s has %d values, the model %d joints", task, cell_file, len(goal),
                       len(joint_names))
        sys.exit(2)

    rec = Recorder(joint_names)
    rospy.Subscriber(JOINTS_TOPIC, JointState, rec.on_joints, queue_size=2000, tcp_nodelay=True)
    if controller == "predictable":
        rospy.Subscriber(STATE_TOPIC, PredictableState, rec.on_state, queue_size=2000, tcp_nodelay=True)
    wait_for_start(rec, controller, start_time)
    if controller == "predictable":
        arrived = run_predictable(rec, out, joint_names, goal, task, duration, lambda_h)
        result = {}
    else:
        arrived, result = run_flexible(rec, out, task, duration)
    with rec.lock:
        summary = summarize_predictable(rec, lambda_h) if controller == "predictable" else {"lambda_h": None}
        rows, ee_path, base_path = measured_paths(rec, fk, arrived if arrived is not None else math.inf)
        summary.update({"controller": controller, "task": task, "goal": goal, "requested_duration": duration,
                        "finished": arrived is not None, "time_to_goal": round(arrived, 3) if arrived is not None else None,
                        "end_effector_path": round(ee_path, 3), "base_path": round(base_path, 3),
                        "end_effector": tip}, **result)
        write_joints(os.path.join(out, "joints.csv"), rows, joint_names)
        if controller == "predictable" and rec.last is not None:
            write_csv(os.path.join(out, "predictable_state.csv"), rec, joint_names, list(rec.last.control_points))
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2, sort_keys=True)
    rospy.loginfo("experiment: %s", json.dumps(summary, sort_keys=True))


if __name__ == "__main__":
    main()
