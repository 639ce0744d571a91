#!/usr/bin/python3
"""Experiment driver of thesis section 3.5 (rossini_bringup/launch/flexible_execution.launch).

Sends ExecuteTask "1" (q_i -> q_f) and "2" (q_f -> q_i), alternating, for `~duration` sim seconds; records
every rossini_msgs/ScalingState, the replans the execution nodelet reports in the ExecuteTask feedback (its
`replan` field: beta or horizon) and the task results; at the end writes into `~out`:
  scaling_state.csv   t, alpha, beta, s, protective_stop, hold_reason, binding, protective_stop_detail, then per control point
                      d_<point>, v_<point> (velocity toward the human), vmax_<point>
  tasks.csv           task, start, end, error, reason, duration, replans
  replans.csv         t, kind (beta | horizon), message
  joints.csv          t, s (trajectory time), the measured joint positions
  alpha.png           alpha(t) with beta and replan markers (Fig. 3.9)
  ee_velocity.png     end-effector velocity toward the human against v_max (Fig. 3.7d)
  distance.png        minimum distance robot-human shells (t)
  trajectory.png      one sweep, the one with the most ISO-bound cycles: the joints executed against time and
                      against the trajectory time s, i.e. the planned time law (Fig. 3.6, 3.8)
  summary.json
Exits non-zero (and the launch with it: the node is required) with a clear message if no ScalingState
arrives or the action server never comes up.
"""
import csv
import json
import math
import os
import sys
import threading
import time

import bisect
import collections

import actionlib
import rospy
from sensor_msgs.msg import JointState
from rossini_msgs.msg import ExecuteTaskAction, ExecuteTaskFeedback, ExecuteTaskGoal, ScalingState

SCALING_TOPIC = "/execution/scaling_state"   # rossini_ros/topics.h kScalingState
JOINTS_TOPIC = "/joint_states"               # rossini_ros/topics.h kJointStates
ACTION = "/execution/execute_task"           # rossini_ros/topics.h kExecuteTaskAction
NEAR = 0.4   # [m] "near the human" for alpha_near_toward / alpha_near_away
# One ScalingState: per = {control point: (distance, velocity toward the human, v_max)}.
State = collections.namedtuple("State", "t alpha beta s protective_stop hold binding per detail")
REPLAN_KINDS = {ExecuteTaskFeedback.REPLAN_HORIZON: "horizon", ExecuteTaskFeedback.REPLAN_BETA: "beta"}
ERRORS = {0: "SUCCESS", 1: "NO_PLAN", 2: "INFEASIBLE_HORIZON", 3: "STOPPED", 4: "PREEMPTED", 5: "UNKNOWN_TASK",
          6: "INVALID_INPUT"}


class Recorder:
    def __init__(self):
        self.lock = threading.Lock()
        self.states = []      # tuples, see on_state
        self.points = None    # control point names (from the first message with points)
        self.replans = []     # (t, kind, message)
        self.joints = []      # (t, positions)
        self.joint_names = None
        self.t0 = None

    def on_joints(self, m):
        with self.lock:
            if self.joint_names is None:
                self.joint_names = list(m.name)
            if list(m.name) == self.joint_names:
                self.joints.append((m.header.stamp.to_sec(), list(m.position)))

    def on_state(self, m):
        t = m.header.stamp.to_sec()
        with self.lock:
            if self.t0 is None:
                self.t0 = t
            if m.control_points and self.points is None:
                self.points = list(m.control_points)
            per = {}
            for i, name in enumerate(m.control_points):
                per[name] = (m.distances[i], m.velocities_toward_human[i], m.velocity_limits[i])
            self.states.append(State(t, m.alpha, bool(m.beta), m.s, bool(m.protective_stop), m.hold_reason, m.binding, per,
                                     m.protective_stop_detail))

    def on_feedback(self, f):
        kind = REPLAN_KINDS.get(f.replan)
        if kind is None:
            return
        t = rospy.Time.now().to_sec()
        with self.lock:
            self.replans.append((t, kind, f.replan_reason))


def main():
    rospy.init_node("flexible_execution_experiment")
    out = rospy.get_param("~out")
    duration = float(rospy.get_param("~duration", 40.0))
    alpha_min = float(rospy.get_param("~alpha_min", 0.2))
    beta_enabled = bool(rospy.get_param("~beta_enabled", True))
    script = rospy.get_param("~human_script", "")
    task_timeout = float(rospy.get_param("~task_timeout", 30.0))   # [s] sim time per task before cancelling
    os.makedirs(out, exist_ok=True)
    for f in ("summary.json",):
        if os.path.exists(os.path.join(out, f)):
            os.remove(os.path.join(out, f))

    rec = Recorder()
    rospy.Subscriber(SCALING_TOPIC, ScalingState, rec.on_state, queue_size=200, tcp_nodelay=True)
    rospy.Subscriber(JOINTS_TOPIC, JointState, rec.on_joints, queue_size=200, tcp_nodelay=True)

    client = actionlib.SimpleActionClient(ACTION, ExecuteTaskAction)
    if not client.wait_for_server(rospy.Duration(60.0)):
        rospy.logfatal("experiment: the ExecuteTask action server %s did not come up within 60 s (sim time)", ACTION)
        sys.exit(2)
    deadline_wall = time.time() + 60.0
    while not rospy.is_shutdown() and rec.t0 is None:
        if time.time() > deadline_wall:
            rospy.logfatal("experiment: no rossini_msgs/ScalingState on %s within 60 s wall: is the execution nodelet "
                           "running and receiving /joint_states?", SCALING_TOPIC)
            sys.exit(3)
        rospy.sleep(0.05)
    # The first task starts at a fixed sim time, so that the human script and the robot cycle line up run after run.
    start_time = float(rospy.get_param("~start_time", 3.0))
    while not rospy.is_shutdown() and rospy.Time.now().to_sec() < start_time:
        rospy.sleep(0.01)
    t_start = rospy.Time.now().to_sec()
    rospy.loginfo("experiment: recording; tasks 1/2 alternate for %.1f s sim time, beta %s, script %s, out %s",
                  duration, "on" if beta_enabled else "off", os.path.basename(script), out)

    tasks = []
    task = "1"
    while not rospy.is_shutdown() and rospy.Time.now().to_sec() - t_start < duration:
        goal = ExecuteTaskGoal(task_id=task)
        ts = rospy.Time.now().to_sec()
        client.send_goal(goal, feedback_cb=rec.on_feedback)
        finished = client.wait_for_result(rospy.Duration(task_timeout))
        if not finished:
            client.cancel_goal()
            client.wait_for_result(rospy.Duration(5.0))
        r = client.get_result()
        te = rospy.Time.now().to_sec()
        if r is None:
            tasks.append((task, ts - t_start, te - t_start, -1, "no result (timeout %.0f s)" % task_timeout, te - ts, 0))
        else:
            tasks.append((task, ts - t_start, te - t_start, r.error, r.reason, r.duration, r.replans))
        rospy.loginfo("experiment: task %s: %s in %.2f s, %d replans%s", task, ERRORS.get(tasks[-1][3], "TIMEOUT"),
                      tasks[-1][5], tasks[-1][6], (": " + tasks[-1][4]) if tasks[-1][4] else "")
        if tasks[-1][3] not in (0, -1) and tasks[-1][3] != 4:
            rospy.sleep(0.5)   # an aborted task: the robot holds; try the other goal after a short pause
        task = "2" if task == "1" else "1"

    write_outputs(out, rec, tasks, t_start, alpha_min, beta_enabled, script, duration)
    rospy.loginfo("experiment: outputs written to %s", out)
    rospy.signal_shutdown("experiment done")


def write_outputs(out, rec, tasks, t_start, alpha_min, beta_enabled, script, duration):
    with rec.lock:
        states = [st._replace(t=st.t - t_start) for st in rec.states if st.t >= t_start]
        points = rec.points or []
        replans = [(t - t_start, k, m) for (t, k, m) in rec.replans if t >= t_start]
        joints = [(t - t_start, q) for (t, q) in rec.joints if t >= t_start]
        joint_names = rec.joint_names or []
    if not states:
        rospy.logfatal("experiment: no ScalingState recorded during the run")
        sys.exit(3)
    write_scaling_csv(out, states, points)
    write_tasks_csv(out, tasks, replans)
    ts = [st.t for st in states]
    # s at each joint state: that of the last control cycle at or before it
    joint_s = [states[max(0, bisect.bisect_right(ts, t) - 1)].s for (t, _) in joints]
    with open(os.path.join(out, "joints.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "s"] + joint_names)
        for (t, q), s_ in zip(joints, joint_s):
            w.writerow(["%.4f" % t, "%.4f" % s_] + ["%.5f" % x for x in q])
    alpha = [st.alpha for st in states]
    beta = [st.beta for st in states]
    active = [not st.hold.startswith("idle") for st in states]
    dmin = [min((v[0] for v in st.per.values()), default=float("inf")) for st in states]
    ee = points[-1] if points else None
    summary = summarize(states, tasks, replans, alpha_min, active)
    summary.update(human_script=os.path.basename(script), beta_enabled=beta_enabled, requested_duration=duration,
                   end_effector=ee)
    summary = dict(sorted(summary.items()))
    plots(out, rec, states, ts, alpha, beta, active, dmin, ee, replans, tasks, alpha_min, summary)
    trajectory_plot(out, states, ts, joints, joint_s, joint_names, tasks, summary)
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)


def write_scaling_csv(out, states, points):
    with open(os.path.join(out, "scaling_state.csv"), "w", newline="") as f:
        w = csv.writer(f)
        head = ["t", "alpha", "beta", "s", "protective_stop", "hold_reason", "binding", "protective_stop_detail"]
        for p in points:
            head += ["d_" + p, "v_" + p, "vmax_" + p]
        w.writerow(head)
        for st in states:
            row = ["%.4f" % st.t, "%.5f" % st.alpha, int(st.beta), "%.4f" % st.s, int(st.protective_stop), st.hold,
                   st.binding, st.detail]
            for p in points:
                d, v, vm = st.per.get(p, (float("nan"),) * 3)
                row += ["%.4f" % d, "%.4f" % v, "%.4f" % vm]
            w.writerow(row)


def write_tasks_csv(out, tasks, replans):
    with open(os.path.join(out, "tasks.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["task", "start", "end", "error", "reason", "duration", "replans"])
        for t in tasks:
            w.writerow([t[0], "%.3f" % t[1], "%.3f" % t[2], ERRORS.get(t[3], "TIMEOUT"), t[4], "%.3f" % t[5], t[6]])
    with open(os.path.join(out, "replans.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "kind", "message"])
        for r in replans:
            w.writerow(["%.3f" % r[0], r[1], r[2]])


def max_velocity_ratio(states):
    """The largest commanded speed toward the human over v_max, and (t, control point) where it was."""
    ratio_max, ratio_at = 0.0, None
    for st in states:
        for p, (d, v, vm) in st.per.items():
            if v > 1e-6:
                r = v / vm if vm > 1e-9 else float("inf")
                if r > ratio_max:
                    ratio_max, ratio_at = r, (st.t, p)
    return ratio_max, ratio_at


def durations(states, active, alpha_min):
    """[s] with alpha <= alpha_min while active, with beta = 1, in a protective stop (gaps > 0.5 s skipped)."""
    low = beta = stop = 0.0
    for prev, cur, act in zip(states, states[1:], active):
        dt = cur.t - prev.t
        if dt <= 0 or dt > 0.5:
            continue
        low += dt if act and prev.alpha <= alpha_min else 0.0
        beta += dt if prev.beta else 0.0
        stop += dt if prev.protective_stop else 0.0
    return low, beta, stop


def near_scaling(states):
    """Scaling while moving toward / away from the human (Fig. 3.7c): the moving cycles with the closest control
    point within NEAR of him, split by the sign of that point's commanded velocity toward him. Returns the alphas of
    those cycles whose bound was not an acceleration row (the re-acceleration after a protective stop or a merge is
    slow in either direction and says nothing about the ISO/TS 15066 scaling), the number of cycles on each side,
    the number of them in which an ISO/TS 15066 row was the bound, and the ISO-bound moving cycles."""
    toward, away = [], []
    n_toward = n_away = iso_toward = iso_away = iso_moving = 0
    for st in states:
        if st.hold.startswith("idle") or not st.per or st.alpha <= 0.0:
            continue
        iso = "iso:" in st.binding
        iso_moving += iso
        d, v, _ = min(st.per.values())
        if d < NEAR and abs(v) > 1e-4:
            velocity_level = not st.binding.startswith("acceleration")
            if v > 0:
                n_toward += 1
                iso_toward += iso
                if velocity_level:
                    toward.append(st.alpha)
            else:
                n_away += 1
                iso_away += iso
                if velocity_level:
                    away.append(st.alpha)
    return toward, away, n_toward, n_away, iso_toward, iso_away, iso_moving


def human_beta_replans(states, replans):
    """Beta replans whose last beta = 1 cycle before them was bound by an ISO/TS 15066 row or in a protective
    stop; the others came from a low alpha for another reason (acceleration rows after a merge or at the end)."""
    count = 0
    for (t, k, _) in replans:
        if k != "beta":
            continue
        last = None
        for st in states:
            if st.t > t:
                break
            if st.beta:
                last = st
        if last is not None and (last.protective_stop or "iso:" in last.binding):
            count += 1
    return count


def summarize(states, tasks, replans, alpha_min, active):
    done = [t for t in tasks if t[3] == 0]
    dmin = [min((v[0] for v in st.per.values()), default=float("inf")) for st in states]
    finite_d = [d for d in dmin if math.isfinite(d)]
    ratio_max, ratio_at = max_velocity_ratio(states)
    low_time, beta_time, stop_time = durations(states, active, alpha_min)
    toward, away, n_toward, n_away, iso_toward, iso_away, iso_moving = near_scaling(states)
    return {
        "duration": round(states[-1].t, 2),
        "scaling_states": len(states),
        "tasks_done": len(done),
        "tasks_failed": sum(1 for t in tasks if t[3] != 0),
        "task_errors": sorted({ERRORS.get(t[3], "TIMEOUT") for t in tasks if t[3] != 0}),
        "replans": sum(t[6] for t in tasks),
        "replans_logged": len(replans),
        "beta_replans": sum(1 for r in replans if r[1] == "beta"),
        "beta_replans_human": human_beta_replans(states, replans),
        "horizon_replans": sum(1 for r in replans if r[1] == "horizon"),
        "min_distance": round(min(finite_d), 4) if finite_d else None,
        "max_velocity_ratio": round(ratio_max, 4),
        "max_velocity_ratio_at": ratio_at,
        "time_alpha_le_alpha_min": round(low_time, 2),
        "time_beta_high": round(beta_time, 2),
        "time_protective_stop": round(stop_time, 2),
        "min_alpha_active": round(min((st.alpha for st, ac in zip(states, active) if ac), default=-1.0), 4),
        "mean_task_duration": round(sum(t[5] for t in done) / max(1, len(done)), 3),
        "longest_task_duration": round(max((t[5] for t in done), default=0.0), 3),
        "iso_bound_moving_cycles": iso_moving,
        "near_distance": NEAR,
        "alpha_near_toward": round(sum(toward) / len(toward), 4) if toward else None,
        "alpha_near_away": round(sum(away) / len(away), 4) if away else None,
        "near_cycles_toward": n_toward,
        "near_cycles_away": n_away,
        "near_cycles_toward_velocity_bound": len(toward),
        "near_cycles_away_velocity_bound": len(away),
        "iso_fraction_near_toward": round(iso_toward / n_toward, 4) if n_toward else None,
        "iso_fraction_near_away": round(iso_away / n_away, 4) if n_away else None,
    }


def plots(out, rec, states, ts, alpha, beta, active, dmin, ee, replans, tasks, alpha_min, summary):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    title = "%s, beta %s" % (summary["human_script"], "on" if summary["beta_enabled"] else "off")
    fig, ax = plt.subplots(figsize=(11, 4))
    ax.plot(ts, [a if ac else math.nan for a, ac in zip(alpha, active)], lw=1.0, label="alpha (gaps: between tasks)")
    ax.fill_between(ts, 0, [1.05 if b else 0 for b in beta], step="post", color="tab:red", alpha=0.15, label="beta = 1")
    ax.axhline(alpha_min, color="tab:red", ls=":", lw=0.8, label="alpha_min")
    first = {"beta": True, "horizon": True}
    for (t, k, _) in replans:
        ax.axvline(t, color="tab:purple" if k == "beta" else "tab:orange", lw=1.0,
                   label=("replan (%s)" % k) if first[k] else None)
        first[k] = False
    for t in tasks:
        ax.axvspan(t[1], t[2], ymin=0.97, ymax=1.0, color="tab:green" if t[3] == 0 else "tab:gray", alpha=0.5)
    ax.set_ylim(-0.02, 1.08)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("alpha [-]")
    ax.set_title("Scaling factor and replans (cf. Fig. 3.7c, 3.9): " + title)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "alpha.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(11, 4))
    if ee:
        v = [s[7].get(ee, (math.nan,) * 3)[1] for s in states]
        vm = [s[7].get(ee, (math.nan,) * 3)[2] for s in states]
        ax.plot(ts, v, lw=1.0, label="v_ee^H (toward the human)")
        ax.plot(ts, vm, lw=1.0, color="tab:red", label="v_max (eq. 3.14)")
        finite = [x for x in v if math.isfinite(x)]
        top = max([1.0] + [abs(x) for x in finite]) * 1.2
        ax.set_ylim(-top, top)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[m/s]")
    ax.set_title("End effector (%s) velocity toward the human and its limit (cf. Fig. 3.7d): %s" % (ee, title))
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "ee_velocity.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(11, 4))
    ax.plot(ts, [d if math.isfinite(d) else math.nan for d in dmin], lw=1.0, label="min distance robot - human shells")
    if ee:
        ax.plot(ts, [s[7].get(ee, (math.nan,) * 3)[0] for s in states], lw=0.8, ls="--", label="distance of " + ee)
    ax.axhline(0.22, color="tab:red", ls=":", lw=0.8, label="C + Z_d + Z_r (standing human)")
    for (t, k, _) in replans:
        ax.axvline(t, color="tab:purple" if k == "beta" else "tab:orange", lw=0.8)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[m]")
    ax.set_title("Minimum distance: " + title)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "distance.png"), dpi=110)
    plt.close(fig)


def trajectory_plot(out, states, ts, joints, joint_s, joint_names, tasks, summary):
    """Fig. 3.6 / 3.8: for the successful sweep with the most ISO-bound cycles (the first one if none), every
    joint that moves, executed against time and against the trajectory time s (the planned time law)."""
    done = [t for t in tasks if t[3] == 0]
    if not done or not joints:
        return
    iso = [sum(1 for s, t in zip(states, ts) if task[1] <= t <= task[2] and "iso:" in s[6] and s[1] > 0) for task in done]
    task = done[max(range(len(done)), key=lambda i: (iso[i], -i))]
    rows = [(t - task[1], s_, q) for (t, q), s_ in zip(joints, joint_s) if task[1] <= t <= task[2]]
    if len(rows) < 2:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(11, 4))
    for j, name in enumerate(joint_names):
        q = [r[2][j] for r in rows]
        if max(q) - min(q) < 0.05:
            continue
        line, = ax.plot([r[0] for r in rows], q, lw=1.2, label="%s executed, q(t)" % name)
        ax.plot([r[1] for r in rows], q, lw=1.0, ls="--", color=line.get_color(), label="%s planned, q(s)" % name)
    ax.set_xlabel("time since the task started [s] (dashed: trajectory time s)")
    ax.set_ylabel("[rad]")
    ax.set_title("Task %s at %.1f s, %d ISO-bound cycles: executed vs planned time law (cf. Fig. 3.6, 3.8): %s, beta %s"
                 % (task[0], task[1], iso[done.index(task)], summary["human_script"], "on" if summary["beta_enabled"] else "off"),
                 fontsize=9)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "trajectory.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
