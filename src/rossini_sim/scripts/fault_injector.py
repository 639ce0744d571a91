#!/usr/bin/python3
"""fault_injector: plays a fault campaign on a running composition (issue 21 item 1) and measures what it does.

One fault at a time, each at a random moment (seeded: ~seed) while the robot is moving (a non-zero joint command
for ~settle s, then up to ~jitter s more; with `when: job`, while the job runs) and at least ~gap s after the
previous one was over:
  {kind: freeze,  target: CAMERA, duration: S}  the simulated camera repeats its last cloud with new stamps
  {kind: silence, target: CAMERA, duration: S}  the camera publishes nothing
  {kind: delay,   target: CAMERA, duration: S, delay: D}  each cloud arrives D s after it was taken
  {kind: unknown_frame, target: CAMERA, duration: S}  the clouds name a frame no TF leads to (its TF is missing)
  {kind: silence, target: ROBOT,  duration: S}  the robot's joint states stop (the robot keeps its commands)
  {kind: nan,     target: ROBOT,  duration: S}  the joint states carry NaN positions
  {kind: freeze,  target: human,  duration: S}  the tracker repeats its last skeleton with new stamps
  {kind: nan,     target: human,  duration: S}  the skeletons carry NaN joint positions
  {kind: unknown_frame, target: human, duration: S}  the skeletons are in a frame other than the tracker's
  {kind: silence, target: clock,  duration: S}  /clock stalls for S s of wall time
  {kind: kill,    target: NODE [, output: TOPIC]}  SIGKILL of the node's process (roslaunch respawns it); for a
                  nodelet's loader, TOPIC is what the nodelet publishes: its manager unloads it when the loader's
                  bond breaks (gone: the manager's links on TOPIC closed) and the respawned loader loads it again
                  (back: the manager has new links on TOPIC)
Sensor faults go to the simulator as rossini_msgs/SimFault on /sim/faults. For each fault it records, in sim
time, when it began, when the execution layer first commanded zero after it (`stop_s`, from the start; a hold
of another cause may come first), the last motion command while it lasted (`last_moving_in_fault_s`: after the
fault's detection the robot must not move again until it is over) and,
once the fault was over, when it first commanded motion again (`resume_s`, from the end of the fault), and the
last command before that zero (`last_command_before_stop_s`: for silent joint states no cycle runs, the commands
cease and the robot's own command watchdog brakes it before the execution layer's zero comes). A clock stall records
the same in wall time (`stop_wall_s`, `last_moving_in_fault_wall_s`). A kill records when the node was gone and
back (a new registration with the master, or for a nodelet its output topic's links closed and new ones made),
the first zero command after it was gone (`stop_s`, from gone), the last motion command while it was down
(`last_moving_down_s`, from gone; down until the start of the last poll, every 0.05 s of wall time, that still found
it absent: `absent_until_s`, from the kill) and the first motion after it was back (`resume_s`, from back), and the robot
task the scheduler last started before the node was gone (`robot_task`, from its TaskEvents; null for none) and
whether that task succeeded before then (`robot_task_succeeded_before_gone`: a nodelet stays loaded until its
loader's bond breaks, 2-3 s after the kill, and a task may end, and the next start, meanwhile), and how many robot
TaskEvents came within 0.5 s of the moment it was seen gone (`robot_events_near_gone`: then either outcome is right). When the scheduler reports JOB_FINISHED it writes ~out (JSON) and exits 0: the launch makes
it required, so that the run ends there.

Parameters: ~faults (list above), ~robot (the cell's robot: its command topic), ~out (JSON file), ~gap [s]
(1.0), ~settle [s] (0.2), ~jitter [s] (0.8), ~seed (1), ~moving [rad/s or m/s] (0.02: a command above it is
motion), ~resume_timeout [s] (15), ~start_after [s] (sim time before the first fault, 3.0).
"""
import json
import os
import random
import signal
import threading
import time
import xmlrpc.client

import rosgraph
import rospy
from rossini_msgs.msg import SimFault, TaskEvent
from std_msgs.msg import Float64MultiArray

CLOCK_SKEW = 0.01  # [s] of sim time between two processes' clocks (2.5 steps of the Datalogic 4 ms /clock)
KINDS = {"freeze": SimFault.FREEZE, "silence": SimFault.SILENCE, "nan": SimFault.NAN_VALUES,
         "delay": SimFault.DELAY, "unknown_frame": SimFault.UNKNOWN_FRAME}


class FaultInjector:
    def __init__(self):
        self.faults = rospy.get_param("~faults")
        robot = rospy.get_param("~robot")
        self.out = rospy.get_param("~out")
        self.gap = float(rospy.get_param("~gap", 1.0))
        self.settle = float(rospy.get_param("~settle", 0.2))
        self.moving = float(rospy.get_param("~moving", 0.02))
        self.resume_timeout = float(rospy.get_param("~resume_timeout", 15.0))
        self.start_after = float(rospy.get_param("~start_after", 3.0))
        self.jitter = float(rospy.get_param("~jitter", 0.8))
        self.seed = int(rospy.get_param("~seed", 1))
        self.rng = random.Random(self.seed)
        for i, f in enumerate(self.faults):
            if f.get("kind") not in list(KINDS) + ["kill"] or "target" not in f:
                raise ValueError("~faults[%d]: needs kind (%s, kill) and target, got %s" % (i, ", ".join(KINDS), f))
            if f["kind"] != "kill" and not float(f.get("duration", 0.0)) > 0.0:
                raise ValueError("~faults[%d]: a %s fault needs a duration > 0 s" % (i, f["kind"]))
            if f.get("when", "moving") not in ("moving", "job"):
                raise ValueError("~faults[%d]: when is moving or job, got %s" % (i, f["when"]))
            if f["kind"] == "delay" and not float(f.get("delay", 0.0)) > 0.0:
                raise ValueError("~faults[%d]: a delay fault needs a delay > 0 s" % i)
        self.lock = threading.Lock()
        self.commands = []  # (sim time, moving?, wall time) of every command
        self.finished = None
        self.robot_events = []  # (stamp [s, sim], event, task id) of the scheduler's robot TaskEvents
        self.pub = rospy.Publisher("/sim/faults", SimFault, queue_size=10)
        rospy.Subscriber("/sim/%s/joint_group_velocity_controller/command" % robot, Float64MultiArray, self.on_command,
                         queue_size=500, tcp_nodelay=True)
        rospy.Subscriber("/sim/%s/joint_group_position_controller/command" % robot, Float64MultiArray, self.on_position,
                         queue_size=500, tcp_nodelay=True)
        rospy.Subscriber("/cognitive/task_events", TaskEvent, self.on_event, queue_size=50)
        self.last_position = None

    def on_command(self, m):
        with self.lock:
            self.commands.append((rospy.get_time(), max((abs(v) for v in m.data), default=0.0) > self.moving,
                                  time.time()))

    def on_position(self, m):
        # A position-controlled robot: motion is a set-point that changes.
        moving = self.last_position is not None and max(
            (abs(a - b) for a, b in zip(m.data, self.last_position)), default=0.0) > 1e-6
        self.last_position = list(m.data)
        with self.lock:
            self.commands.append((rospy.get_time(), moving, time.time()))

    def on_event(self, e):
        if e.event == TaskEvent.JOB_FINISHED:
            self.finished = e
        if e.agent == TaskEvent.AGENT_ROBOT and e.event in (TaskEvent.STARTED, TaskEvent.SUCCEEDED, TaskEvent.FAILED):
            with self.lock:
                self.robot_events.append((e.header.stamp.to_sec(), e.event, e.task_id))

    def last_robot_start(self, t):
        """(task id, sim time) of the last robot task started at or before sim time t, or (None, None)."""
        with self.lock:
            starts = [(stamp, task_id) for stamp, event, task_id in self.robot_events
                      if event == TaskEvent.STARTED and stamp <= t]
        return (max(starts)[1], max(starts)[0]) if starts else (None, None)

    def succeeded_between(self, task, t_from, t_to):
        with self.lock:
            return any(event == TaskEvent.SUCCEEDED and task_id == task and t_from <= stamp <= t_to
                       for stamp, event, task_id in self.robot_events)

    def since(self, t):
        """(sim time, moving?) of the commands from sim time t on."""
        with self.lock:
            return [c[:2] for c in self.commands if c[0] >= t]

    def since_wall(self, w):
        """(wall time, moving?) of the commands from wall time w on."""
        with self.lock:
            return [(c[2], c[1]) for c in self.commands if c[2] >= w]

    def wait(self, what, condition, timeout, period=0.005):
        """Waits in sim time, checking every `period` s of wall time; returns False on timeout (wall time guards a
        stalled clock)."""
        t0, w0 = rospy.get_time(), time.time()
        while not rospy.is_shutdown():
            if condition():
                return True
            if rospy.get_time() - t0 > timeout or time.time() - w0 > 4 * timeout + 30:
                rospy.logwarn("fault_injector: gave up waiting for %s", what)
                return False
            time.sleep(period)
        return False

    def robot_moving(self):
        now = rospy.get_time()
        recent = self.since(now - self.settle)
        return len(recent) >= 3 and all(m for _, m in recent)

    def node_pid(self, node):
        uri = rosgraph.Master(rospy.get_name()).lookupNode(node)
        return uri, xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())[2]

    def graph(self, topic, side):
        """The nodes that publish (side 0) or subscribe (side 1) `topic`; None when the master does not answer."""
        try:
            state = rosgraph.Master(rospy.get_name()).getSystemState()
        except (rosgraph.MasterError, OSError):
            return None
        return next((nodes for name, nodes in state[side] if name == topic), [])

    def publishers(self, topic):
        return self.graph(topic, 0)

    def output_links(self, uri, topic):
        """The connection ids of the outgoing links on `topic` of the node at `uri` (its slave API's getBusInfo);
        None when it does not answer. roscpp numbers each new connection afresh, so the links of a nodelet loaded
        again differ from those of the one unloaded even when the unload and the load fall between two polls of the
        master (which then lists the manager as publisher throughout)."""
        try:
            code, _, info = xmlrpc.client.ServerProxy(uri).getBusInfo(rospy.get_name())
        except (OSError, xmlrpc.client.Error):
            return None
        return {c[0] for c in info if len(c) > 4 and c[2] == "o" and c[4] == topic} if code == 1 else None

    def kill(self, f, row, t0):
        node = f["target"] if f["target"].startswith("/") else "/" + f["target"]
        output = f.get("output")
        if output:
            managers = self.publishers(output) or []
            manager = managers[0] if len(managers) == 1 else None
            try:  # the manager outlives its nodelets: its URI is looked up once
                manager_uri = rosgraph.Master(rospy.get_name()).lookupNode(manager) if manager else None
            except rosgraph.MasterError:
                manager_uri = None
            links = self.output_links(manager_uri, output) if manager_uri else None
            if not links:  # nothing to tell the unloaded nodelet from the one loaded again: not killed
                row.update(gone=False, back=False, error="%s: publishers %s, links %s; expected the nodelet's "
                           "manager alone, linked to a subscriber" % (output, managers, links))
                rospy.logerr("fault_injector: kill %s refused: %s", node, row["error"])
                return row

            def unloaded(now):  # the unloaded nodelet's links are closed (the manager itself still answers)
                return now is not None and not (now & links)
        uri, pid = self.node_pid(node)
        os.kill(pid, signal.SIGKILL)
        rospy.logwarn("fault_injector: SIGKILL %s (pid %d) at %.3f s", node, pid, t0)
        if output:  # a nodelet: gone when its manager unloaded it, back when the respawned loader loaded it again
            row["output"] = output
            gone = self.wait("%s to be unloaded (%s without the links of %s)" % (node, output, manager),
                             lambda: unloaded(self.output_links(manager_uri, output)), self.resume_timeout, 0.05)
            t_gone = rospy.get_time()
        else:
            gone, t_gone = True, t0
        # Down until the start of the last poll that still found it absent: the poll that sees it back comes up to
        # one poll period (and the call's own time) after it was, and the robot may resume in between.
        absent_at = [t_gone]

        def is_back():
            t = rospy.get_time()
            if output:
                found = bool(self.output_links(manager_uri, output))
            else:
                try:
                    found = rosgraph.Master(rospy.get_name()).lookupNode(node) != uri
                except rosgraph.MasterError:
                    found = False
            if not found:
                absent_at[0] = t
            return found
        back = gone and self.wait("%s to be %s" % (node, "loaded again (%s linked again)" % output if output
                                                  else "registered again"), is_back, self.resume_timeout, 0.05)
        t_back = rospy.get_time()
        row.update(gone=gone, gone_s=t_gone - t0, back=back, back_s=t_back - t0, absent_until_s=absent_at[0] - t0)
        # The task the scheduler last gave the robot before the node was gone (it may have started after the kill,
        # on the nodelet still loaded). A result the old nodelet sent just before it was unloaded may be stamped by
        # the scheduler a little after the poll saw the output gone (every 0.05 s); the respawned one is back only
        # seconds later.
        task, started = self.last_robot_start(t_gone)
        row["robot_task"] = task
        row["robot_task_succeeded_before_gone"] = task is not None and self.succeeded_between(task, started,
                                                                                               t_gone + 0.5)
        # A start or an end this close to the poll that saw the node gone may have met either nodelet.
        with self.lock:
            row["robot_events_near_gone"] = sum(1 for stamp, _, _ in self.robot_events if abs(stamp - t_gone) <= 0.5)
        first_zero = next((t for t, m in self.since(t_gone) if not m), None)
        row["stop_s"] = first_zero - t_gone if first_zero is not None else None
        moving = [t for t, m in self.since(t_gone) if m and t < absent_at[0] - CLOCK_SKEW]
        row["last_moving_down_s"] = moving[-1] - t_gone if moving else None
        resumed = back and self.wait("the robot to resume", lambda: any(m for _, m in self.since(t_back)),
                                     self.resume_timeout)
        first_move = next((t for t, m in self.since(t_back) if m), None)
        row["resume_s"] = first_move - t_back if resumed and first_move is not None else None
        row["end_s"] = rospy.get_time()
        return row

    def stall_clock(self, row, t0):
        """A /clock stall: sim time stands still, so its figures are in wall time."""
        w0 = time.time()
        msg = SimFault(target="clock", kind=SimFault.SILENCE, duration=row["duration_s"])
        msg.header.stamp = rospy.Time.from_sec(t0)
        self.pub.publish(msg)
        rospy.logwarn("fault_injector: /clock stalls for %.2f s of wall time at %.3f s", row["duration_s"], t0)
        w_end = w0 + row["duration_s"]
        while time.time() < w_end + 0.05 and not rospy.is_shutdown():
            time.sleep(0.005)
        first_zero = next((w for w, m in self.since_wall(w0) if not m and w < w_end), None)
        row["stop_wall_s"] = first_zero - w0 if first_zero is not None else None
        moving = [w for w, m in self.since_wall(w0) if m and w < w_end]
        row["last_moving_in_fault_wall_s"] = moving[-1] - w0 if moving else None
        end = rospy.get_time()
        row["sim_advance_s"] = end - t0  # how far sim time went on during the stall (before the clock stopped)
        resumed = self.wait("the robot to resume", lambda: any(m for _, m in self.since(end)), self.resume_timeout)
        first_move = next((t for t, m in self.since(end) if m), None)
        row["resume_s"] = first_move - end if resumed and first_move is not None else None
        row["end_s"] = rospy.get_time()
        return row

    def inject(self, f):
        row = {"kind": f["kind"], "target": f["target"], "duration_s": float(f.get("duration", 0.0)),
               "when": f.get("when", "moving")}
        jitter = self.rng.uniform(0.0, self.jitter)
        # when: moving (default) waits for the robot to move; when: job only for the job to be still running
        ready = self.robot_moving if f.get("when", "moving") == "moving" else (lambda: self.finished is None)
        if not self.wait("the robot to move", ready, 60.0):
            row["injected"] = False
            return row
        t_moving = rospy.get_time()
        self.wait("the random moment", lambda: rospy.get_time() >= t_moving + jitter, jitter + 1.0)
        if not self.wait("the robot to move", ready, 60.0) or self.finished is not None:
            row["injected"] = False
            return row
        t0 = rospy.get_time()
        row.update(injected=True, at_s=t0, jitter_s=jitter)
        if f["kind"] == "kill":
            return self.kill(f, row, t0)
        if f["target"] == "clock":
            return self.stall_clock(row, t0)
        msg = SimFault(target=f["target"], kind=KINDS[f["kind"]], duration=row["duration_s"],
                       delay=float(f.get("delay", 0.0)))
        msg.header.stamp = rospy.Time.from_sec(t0)
        self.pub.publish(msg)
        rospy.logwarn("fault_injector: %s %s for %.2f s at %.3f s", f["kind"], f["target"], row["duration_s"], t0)
        end = t0 + row["duration_s"]
        stopped = self.wait("the robot to stop", lambda: any(not m for _, m in self.since(t0)), row["duration_s"] + 1.0)
        first_zero = next((t for t, m in self.since(t0) if not m), None)
        row["stop_s"] = first_zero - t0 if stopped and first_zero is not None else None
        if first_zero is not None:  # silent joint states: no cycle runs, the commands cease before the zero comes
            last = [t for t, _ in self.since(t0 - 1.0) if t < first_zero]
            row["last_command_before_stop_s"] = (last[-1] - t0) if last else None
        self.wait("the fault to end", lambda: rospy.get_time() >= end, row["duration_s"] + 1.0)
        # A command received up to CLOCK_SKEW before the end may already answer a good input: each process reads
        # /clock on its own, a step or two apart.
        moving = [t for t, m in self.since(t0) if m and t < end - CLOCK_SKEW]
        row["last_moving_in_fault_s"] = moving[-1] - t0 if moving else None
        resumed = self.wait("the robot to resume", lambda: any(m for _, m in self.since(end)), self.resume_timeout)
        first_move = next((t for t, m in self.since(end) if m), None)
        row["resume_s"] = first_move - end if resumed and first_move is not None else None
        row["end_s"] = rospy.get_time()
        return row

    def connected(self):
        """True when every node that subscribes /sim/faults (the simulator's) is connected: a fault published
        before would be lost (at rtf 2 the first one was)."""
        nodes = self.graph("/sim/faults", 1)
        return bool(nodes) and self.pub.get_num_connections() >= len(nodes)

    def run(self):
        self.wait("the clock", lambda: rospy.get_time() > self.start_after, 600.0)
        w0 = time.time()
        while not self.connected() and time.time() - w0 < 30.0 and not rospy.is_shutdown():
            time.sleep(0.05)
        rospy.loginfo("fault_injector: %d simulator connections on /sim/faults", self.pub.get_num_connections())
        rows = []
        for f in self.faults:
            rows.append(self.inject(f))
            rospy.logwarn("fault_injector: %s", json.dumps(rows[-1]))
            t_end = rospy.get_time()
            self.wait("the gap", lambda: rospy.get_time() >= t_end + self.gap, self.gap + 1.0)
        self.wait("JOB_FINISHED", lambda: self.finished is not None, 900.0)
        result = {"faults": rows, "seed": self.seed, "job_finished": self.finished is not None,
                  "job_detail": self.finished.detail if self.finished else ""}
        os.makedirs(os.path.dirname(os.path.abspath(self.out)), exist_ok=True)
        tmp = self.out + ".tmp"
        with open(tmp, "w") as fh:
            json.dump(result, fh, indent=1)
        os.replace(tmp, self.out)
        rospy.loginfo("fault_injector: wrote %s", self.out)


if __name__ == "__main__":
    rospy.init_node("fault_injector")
    FaultInjector().run()
