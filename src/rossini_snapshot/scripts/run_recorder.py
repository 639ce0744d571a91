#!/usr/bin/python3
"""run_recorder: records what a run of the architecture did, for reports and regression tests.

Subscribes the execution layer's ScalingState (every message is checked for the ISO/TS 15066 rows, one in
~decimation is stored), RS4's Separation, the scheduler's TaskEvents and the ExecuteTask results. Prints a
progress line every ~progress_period sim seconds (sim time, current tasks, alpha, d_min, replans; the same
fields in ~out/progress.json, which rossini_bringup/scripts/launch_runner.py prints), asks the
snapshot renderer for a picture at key events (a robot task that fails, a reassignment, the first protective
stop, the first time in each robot task that the robot has stood stopped for STOPPED_FOR s with a trajectory: the
Whirlpool robot stopped in T6, thesis Fig. 4.13) when ~snapshots is true, and on shutdown writes into ~out:

  execution.csv   t, alpha, beta, protective_stop, min_distance, max_ratio, hold_reason
  separation.csv  t, valid, stop, min_distance, delta_s, human_speed
  events.csv      t, task, agent, event, detail
  t_res.csv       t, trigger, task, estimate, truth, truth_nominal, error: the t_res of the human's task that the
                  scheduler reads (/perception/human_state) against the operator's true remaining time
                  (/sim/ground_truth/human_state) and against (1 - true share done) t_H (the formula of section 2.7
                  with the true %compl: what a perfect progress estimate would give), sampled at every robot task
                  start / end (where the scheduler decides with it) and once per sim second
  recorder.json   the run's safety and execution figures (field names documented in docs/metrics.md)

With ~checkpoint true (rossini.launch respawn:=true) it also writes its state to ~out/recorder_state.json every
~checkpoint_period sim seconds (atomically); a recorder started again in the same launch (same /run_id) loads it and
goes on, and recorder.json lists under `restarts` the sim-time span of each outage whose messages it did not see
(from the last checkpoint to the first message after the restart).
"""
import csv
import json
import math
import os
import threading

import rospy
from rossini_msgs.msg import ExecuteTaskActionResult, HumanState, ScalingState, Separation, TaskEvent
from rossini_msgs.srv import Snapshot
from std_msgs.msg import String

STOPPED_ALPHA = 1e-3  # rossini_execution's kAtRestAlpha
STOPPED_FOR = 1.0     # [s]
EVENT_NAMES = {0: "started", 1: "succeeded", 2: "failed", 3: "reassigned", 4: "refused", 5: "job_finished"}
AGENTS = {0: "human", 1: "robot"}
# The state a restarted recorder takes over (recorder_state.json); everything else is rebuilt from new messages.
STATE = ("execution", "separation", "events", "cycles", "last_cycle_stamp", "cycle_periods", "rows_checked",
         "row_violations", "max_ratio", "min_point_distance", "latencies", "protective_cycles", "held_cycles",
         "beta_cycles", "min_separation", "stop_cycles", "stop_violations", "separation_frames",
         "separation_valid_frames", "rs4_row_cycles", "replans", "results", "robot_task", "snapshot_done", "t_res",
         "restarts", "checkpoint_t")


class RunRecorder:
    def __init__(self):
        self.out = rospy.get_param("~out")
        self.decimation = int(rospy.get_param("~decimation", 10))
        self.progress_period = float(rospy.get_param("~progress_period", 5.0))
        self.snapshots = bool(rospy.get_param("~snapshots", False))
        os.makedirs(self.out, exist_ok=True)
        self.lock = threading.Lock()
        self.execution, self.separation, self.events = [], [], []
        self.cycles = 0
        self.last_cycle_stamp = None  # [s] ScalingState stamp of the last cycle
        self.cycle_periods = []       # [s] between consecutive cycles' stamps
        self.rows_checked = 0
        self.row_violations = 0
        self.max_ratio = 0.0
        self.min_point_distance = math.inf
        self.last_point_distance = math.inf   # [m] nearest control point to the human shells, last cycle
        # [s] input stamp -> first control cycle that used that input (ScalingState stamp): tracker (shells) and RS4
        self.latencies = {"shells": [], "separation": []}
        self.last_input_stamp = {"shells": None, "separation": None}
        self.protective_cycles = 0
        self.held_cycles = 0
        self.beta_cycles = 0
        self.min_separation = math.inf
        self.stop_stamps = {}       # Separation stamp -> stop, for the recent ones
        self.stop_cycles = 0
        self.stop_violations = 0
        self.separation_frames = 0  # RS4 Separation messages received, and how many were valid
        self.separation_valid_frames = 0
        self.rs4_row_cycles = 0     # control cycles with at least one ISO row from RS4
        self.replans = 0
        self.results = []
        self.robot_task = ""
        self.stopped_since = None   # [s] first cycle of the current stop (alpha <= STOPPED_ALPHA, a trajectory)
        self.human_task = ""
        self.last_alpha = float("nan")
        self.last_progress = None
        self.snapshot_done = set()
        self.human_estimate = None  # latest HumanState the scheduler reads
        self.human_truth = None     # latest ground truth of the operator
        self.t_res = []             # (t, trigger, task, estimate, truth)
        self.last_t_res_sample = None
        self.restarts = []          # [{"from": t, "to": t}]: sim-time spans this recorder did not see (a restart)
        self.checkpoint = bool(rospy.get_param("~checkpoint", False))
        self.checkpoint_period = float(rospy.get_param("~checkpoint_period", 2.0))
        self.checkpoint_t = None    # [s] sim time of the last checkpoint
        self.state_file = os.path.join(self.out, "recorder_state.json")
        self.run_id = rospy.get_param("/run_id", "")
        self.resumed = self.checkpoint and self.load_state()
        rospy.Subscriber("/execution/scaling_state", ScalingState, self.on_scaling, queue_size=1000, tcp_nodelay=True)
        rospy.Subscriber("/rs4/separation", Separation, self.on_separation, queue_size=100)
        rospy.Subscriber("/cognitive/task_events", TaskEvent, self.on_event, queue_size=100)
        rospy.Subscriber("/cognitive/human_task", String, self.on_human_task, queue_size=10)
        rospy.Subscriber("/execution/execute_task/result", ExecuteTaskActionResult, self.on_result, queue_size=100)
        rospy.Subscriber("/perception/human_state", HumanState, self.on_human_estimate, queue_size=10)
        rospy.Subscriber("/sim/ground_truth/human_state", HumanState, self.on_human_truth, queue_size=10)
        rospy.on_shutdown(self.write)

    def load_state(self):
        """Takes over the state of a recorder of this launch that died; True when there was one."""
        try:
            with open(self.state_file) as f:
                state = json.load(f)
        except FileNotFoundError:
            return False
        except (OSError, ValueError) as exc:
            rospy.logerr("run_recorder: %s is unreadable (%s): starting a new record", self.state_file, exc)
            return False
        if state.get("run_id") != self.run_id:
            return False  # a file of an earlier launch in the same directory
        for key in STATE:
            value = state[key]
            setattr(self, key, set(value) if key == "snapshot_done" else
                    [tuple(r) for r in value] if key in ("execution", "separation", "events", "t_res") else value)
        self.restarts.append({"from": self.checkpoint_t, "to": None})
        rospy.logwarn("run_recorder: resumed the record of this launch from %s (checkpoint at %.2f s sim, %d cycles)",
                      self.state_file, self.checkpoint_t, self.cycles)
        return True

    def save_state(self, t):
        if not self.checkpoint or (self.checkpoint_t is not None and t - self.checkpoint_t < self.checkpoint_period):
            return
        with self.lock:
            self.checkpoint_t = t
            state = {key: getattr(self, key) for key in STATE}
            state["snapshot_done"] = sorted(self.snapshot_done)
            state["run_id"] = self.run_id
            text = json.dumps(state, allow_nan=True)
        with open(self.state_file + ".tmp", "w") as f:
            f.write(text)
        os.replace(self.state_file + ".tmp", self.state_file)

    def on_scaling(self, m):
        t = m.header.stamp.to_sec()
        ratio = 0.0
        dmin = math.inf
        with self.lock:
            if self.restarts and self.restarts[-1]["to"] is None:
                self.restarts[-1]["to"] = t
            self.cycles += 1
            if self.last_cycle_stamp is not None and t > self.last_cycle_stamp:
                self.cycle_periods.append(t - self.last_cycle_stamp)
            self.last_cycle_stamp = t
            self.rs4_row_cycles += int(any(n.startswith("rs4:") for n in m.control_points))
            for v, lim, d in zip(m.velocities_toward_human, m.velocity_limits, m.distances):
                self.rows_checked += 1
                if v > lim + 1e-9:
                    self.row_violations += 1
                if lim > 1e-6:
                    ratio = max(ratio, v / lim)
                dmin = min(dmin, d)
            self.max_ratio = max(self.max_ratio, ratio)
            self.min_point_distance = min(self.min_point_distance, dmin)
            self.protective_cycles += int(m.protective_stop)
            # a cycle that used an RS4 stop must command zero
            if self.stop_stamps.get(m.separation_stamp.to_nsec(), False):
                self.stop_cycles += 1
                if any(c != 0.0 for c in m.command):
                    self.stop_violations += 1
            self.beta_cycles += int(m.beta)
            for key, stamp in (("shells", m.shells_stamp), ("separation", m.separation_stamp)):
                if not stamp.is_zero() and stamp != self.last_input_stamp[key]:
                    self.last_input_stamp[key] = stamp
                    self.latencies[key].append((m.header.stamp - stamp).to_sec())
            held = bool(m.hold_reason) and m.hold_reason != "idle: no trajectory"
            self.held_cycles += int(held)
            self.last_alpha = m.alpha
            self.last_point_distance = dmin
            if self.cycles % self.decimation == 0 or m.protective_stop:
                self.execution.append((t, m.alpha, int(m.beta), int(m.protective_stop), dmin, ratio, m.hold_reason))
        if m.protective_stop and "protective_stop" not in self.snapshot_done:
            self.snapshot_done.add("protective_stop")
            self.snapshot("protective_stop_%.1f" % t)
        stopped = m.alpha <= STOPPED_ALPHA and not m.hold_reason.startswith("idle")
        self.stopped_since = (self.stopped_since if self.stopped_since is not None else t) if stopped else None
        key = "stopped_in_%s" % self.robot_task
        if (self.robot_task and self.stopped_since is not None and t - self.stopped_since >= STOPPED_FOR and
                key not in self.snapshot_done):
            self.snapshot_done.add(key)
            self.snapshot("stopped_in_T%s_%.1f" % (self.robot_task, t))
        self.progress(t)
        self.save_state(t)

    def on_separation(self, m):
        t = m.header.stamp.to_sec()
        with self.lock:
            self.separation.append((t, int(m.valid), int(m.stop), m.min_distance, m.delta_s, m.human_speed))
            self.separation_frames += 1
            self.separation_valid_frames += int(m.valid)
            self.stop_stamps[m.header.stamp.to_nsec()] = m.stop
            if len(self.stop_stamps) > 200:
                self.stop_stamps.pop(next(iter(self.stop_stamps)))
            if m.valid and math.isfinite(m.min_distance):
                self.min_separation = min(self.min_separation, m.min_distance)

    def on_event(self, e):
        t = e.header.stamp.to_sec()
        name = EVENT_NAMES.get(e.event, str(e.event))
        with self.lock:
            self.events.append((t, e.task_id, AGENTS.get(e.agent, str(e.agent)), name, e.detail))
            if e.agent == TaskEvent.AGENT_ROBOT and e.event == TaskEvent.STARTED:
                self.robot_task = e.task_id
            elif e.agent == TaskEvent.AGENT_ROBOT and e.event in (TaskEvent.SUCCEEDED, TaskEvent.FAILED):
                self.robot_task = ""
        if e.agent == TaskEvent.AGENT_ROBOT and e.event in (TaskEvent.STARTED, TaskEvent.SUCCEEDED, TaskEvent.FAILED):
            self.sample_t_res(t, "robot_" + name)
        rospy.loginfo("[run] t=%.1f s %s %s task %s %s", t, AGENTS.get(e.agent, "?"), name, e.task_id, e.detail[:80])
        if e.event in (TaskEvent.FAILED, TaskEvent.REASSIGNED):
            self.snapshot("%s_%s_%.1f" % (name, e.task_id, t))

    def on_human_task(self, m):
        self.human_task = m.data

    def on_human_estimate(self, m):
        self.human_estimate = m

    def on_human_truth(self, m):
        self.human_truth = m
        t = m.header.stamp.to_sec()
        if self.last_t_res_sample is None or t - self.last_t_res_sample >= 1.0:
            self.last_t_res_sample = t
            self.sample_t_res(t, "periodic")

    def sample_t_res(self, t, trigger):
        """One t_res sample: the estimate of the human's active task (fresh, valid) against the truth."""
        est, truth = self.human_estimate, self.human_truth
        if est is None or truth is None or not est.valid or abs(t - est.header.stamp.to_sec()) > 1.0:
            return
        real = [p for p in truth.tasks if p.active]
        if not real:
            return
        guess = [p for p in est.tasks if p.active and p.task_id == real[0].task_id]
        if not guess:
            return
        with self.lock:
            self.t_res.append((t, trigger, real[0].task_id, guess[0].remaining_time, real[0].remaining_time,
                               (1.0 - real[0].completion) * real[0].nominal_duration))

    def on_result(self, m):
        with self.lock:
            self.replans += m.result.replans
            self.results.append({"status": m.status.status, "error": m.result.error, "reason": m.result.reason,
                                 "duration": m.result.duration, "replans": m.result.replans})

    def progress(self, t):
        if self.last_progress is not None and t - self.last_progress < self.progress_period:
            return
        self.last_progress = t
        sep = self.separation[-1] if self.separation else None
        if sep and math.isfinite(sep[3]):
            dmin = "%.2f m (RS4)" % sep[3]
        elif math.isfinite(self.last_point_distance):
            dmin = "%.2f m (shells)" % self.last_point_distance
        else:
            dmin = "-"
        rospy.loginfo("[progress] sim %.1f s | robot task %s | human task %s | alpha %.2f | d_min %s | replans %d",
                      t, self.robot_task or "-", self.human_task or "-", self.last_alpha, dmin, self.replans)
        progress = {"sim": "%.1f s" % t, "robot_task": self.robot_task or "-", "human_task": self.human_task or "-",
                    "alpha": round(self.last_alpha, 2), "d_min": dmin, "replans": self.replans}
        path = os.path.join(self.out, "progress.json")
        with open(path + ".tmp", "w") as f:
            json.dump(progress, f)
        os.replace(path + ".tmp", path)

    def snapshot(self, name):
        if not self.snapshots:
            return

        def call():
            try:
                rospy.wait_for_service("/snapshot/render", timeout=2.0)
                rospy.ServiceProxy("/snapshot/render", Snapshot)(os.path.join(self.out, "event_%s.png" % name), 0, 0, "")
            except (rospy.ROSException, rospy.ServiceException) as exc:
                rospy.logwarn("run_recorder: snapshot %s failed: %s", name, exc)

        threading.Thread(target=call, daemon=True).start()

    def write(self):
        with self.lock:
            with open(os.path.join(self.out, "execution.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["t", "alpha", "beta", "protective_stop", "min_distance", "max_ratio", "hold_reason"])
                w.writerows(self.execution)
            with open(os.path.join(self.out, "separation.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["t", "valid", "stop", "min_distance", "delta_s", "human_speed"])
                w.writerows(self.separation)
            with open(os.path.join(self.out, "events.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["t", "task", "agent", "event", "detail"])
                w.writerows(self.events)
            with open(os.path.join(self.out, "t_res.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["t", "trigger", "task", "estimate", "truth", "truth_nominal", "error"])
                w.writerows([s + (s[3] - s[4],) for s in self.t_res])
            fin = lambda v: v if math.isfinite(v) else None  # noqa: E731

            def stats(values):
                if not values:
                    return None
                v = sorted(values)
                return {"n": len(v), "median_s": v[len(v) // 2], "p95_s": v[min(len(v) - 1, int(0.95 * len(v)))], "max_s": v[-1]}
            summary = {
                "control_cycles": self.cycles,
                "control_period": stats(self.cycle_periods),
                "iso_rows_checked": self.rows_checked,
                "iso_row_violations": self.row_violations,
                "max_speed_ratio": self.max_ratio,
                "min_control_point_distance_m": fin(self.min_point_distance),
                "min_rs4_separation_m": fin(self.min_separation),
                "protective_stop_cycles": self.protective_cycles,
                "rs4_stop_cycles": self.stop_cycles,
                "rs4_stop_violations": self.stop_violations,
                "separation_frames": self.separation_frames,
                "separation_valid_frames": self.separation_valid_frames,
                "rs4_row_cycles": self.rs4_row_cycles,
                "held_cycles": self.held_cycles,
                "beta_cycles": self.beta_cycles,
                "replans": self.replans,
                "robot_task_results": self.results,
                "latency_tracker_to_command": stats(self.latencies["shells"]),
                "latency_rs4_frame_to_command": stats(self.latencies["separation"]),
                "t_res_error": t_res_errors(self.t_res),
                "restarts": self.restarts,
            }
        with open(os.path.join(self.out, "recorder.json"), "w") as f:
            json.dump(summary, f, indent=2)


def t_res_errors(samples):
    """Error statistics [s] of t_res (estimate - truth) per task and overall, at the robot's task events (where the
    scheduler decides) and over all samples; `progress_only`: the same against (1 - true share done) t_H, the error
    of the progress estimate alone (without the formula's bias when the operator is slower or faster than t_H)."""
    def summary(errors):
        if not errors:
            return None
        a = sorted(abs(e) for e in errors)
        signed = sorted(errors)
        q = lambda v, f: v[min(len(v) - 1, int(f * len(v)))]  # noqa: E731
        return {"n": len(a), "median_abs_s": q(a, 0.5), "p95_abs_s": q(a, 0.95), "max_abs_s": a[-1],
                "median_signed_s": q(signed, 0.5)}
    def block(rows):
        return dict(summary([r[3] - r[4] for r in rows]) or {},
                    progress_only=summary([r[3] - r[5] for r in rows])) if rows else None
    out = {"overall": block(samples), "at_robot_events": block([r for r in samples if r[1] != "periodic"]),
           "per_task": {}}
    for task in sorted({r[2] for r in samples}, key=lambda x: (len(x), x)):
        out["per_task"][task] = block([r for r in samples if r[2] == task])
    return out


if __name__ == "__main__":
    rospy.init_node("run_recorder")
    RunRecorder()
    rospy.spin()
