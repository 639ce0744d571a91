#!/usr/bin/python3
"""fault_injector: plays a fault campaign on a running composition (issue 21 item 1) and measures what it does.

One fault at a time, each when the robot is moving (a non-zero joint command for ~settle s) and at least ~gap s
after the previous one was over:
  {kind: freeze,  target: CAMERA, duration: S}  the simulated camera repeats its last cloud with new stamps
  {kind: silence, target: CAMERA, duration: S}  the camera publishes nothing
  {kind: silence, target: ROBOT,  duration: S}  the robot's joint states stop (the robot keeps its commands)
  {kind: nan,     target: ROBOT,  duration: S}  the joint states carry NaN positions
  {kind: freeze,  target: human,  duration: S}  the tracker repeats its last skeleton with new stamps
  {kind: nan,     target: human,  duration: S}  the skeletons carry NaN joint positions
  {kind: kill,    target: NODE}                 SIGKILL of the node's process (roslaunch respawns it)
Sensor faults go to the simulator as rossini_msgs/SimFault on /sim/faults. For each fault it records, in sim
time, when it began, when the execution layer first commanded zero after it (`stop_s`, from the start; a hold
of another cause may come first), the last motion command while it lasted (`last_moving_in_fault_s`: after the
fault's detection the robot must not move again until it is over) and,
once the fault was over, when it first commanded motion again (`resume_s`, from the end of the fault), and the
last command before that zero (`last_command_before_stop_s`: for silent joint states no cycle runs, the commands
cease and the robot's own command watchdog brakes it before the execution layer's zero comes). A kill
records when the node was back (a new registration with the master) and how many zero and motion commands the
robot got while it was down. When the scheduler reports JOB_FINISHED it writes ~out (JSON) and exits 0: the launch makes
it required, so that the run ends there.

Parameters: ~faults (list above), ~robot (the cell's robot: its command topic), ~out (JSON file), ~gap [s]
(1.0), ~settle [s] (0.2), ~moving [rad/s or m/s] (0.02: a command above it is motion), ~resume_timeout [s] (15),
~start_after [s] (sim time before the first fault, 3.0).
"""
import json
import os
import signal
import threading
import time
import xmlrpc.client

import rosgraph
import rospy
from rossini_msgs.msg import SimFault, TaskEvent
from std_msgs.msg import Float64MultiArray

CLOCK_SKEW = 0.01  # [s] of sim time between two processes' clocks (2.5 steps of the Datalogic 4 ms /clock)
KINDS = {"freeze": SimFault.FREEZE, "silence": SimFault.SILENCE, "nan": SimFault.NAN_VALUES}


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
        for i, f in enumerate(self.faults):
            if f.get("kind") not in list(KINDS) + ["kill"] or "target" not in f:
                raise ValueError("~faults[%d]: needs kind (freeze, silence, nan, kill) and target, got %s" % (i, f))
            if f["kind"] != "kill" and not float(f.get("duration", 0.0)) > 0.0:
                raise ValueError("~faults[%d]: a %s fault needs a duration > 0 s" % (i, f["kind"]))
        self.lock = threading.Lock()
        self.commands = []  # (sim time, moving?) of every command
        self.finished = None
        self.pub = rospy.Publisher("/sim/faults", SimFault, queue_size=10)
        rospy.Subscriber("/sim/%s/joint_group_velocity_controller/command" % robot, Float64MultiArray, self.on_command,
                         queue_size=500, tcp_nodelay=True)
        rospy.Subscriber("/sim/%s/joint_group_position_controller/command" % robot, Float64MultiArray, self.on_position,
                         queue_size=500, tcp_nodelay=True)
        rospy.Subscriber("/cognitive/task_events", TaskEvent, self.on_event, queue_size=50)
        self.last_position = None

    def on_command(self, m):
        with self.lock:
            self.commands.append((rospy.get_time(), max((abs(v) for v in m.data), default=0.0) > self.moving))

    def on_position(self, m):
        # A position-controlled robot: motion is a set-point that changes.
        moving = self.last_position is not None and max(
            (abs(a - b) for a, b in zip(m.data, self.last_position)), default=0.0) > 1e-6
        self.last_position = list(m.data)
        with self.lock:
            self.commands.append((rospy.get_time(), moving))

    def on_event(self, e):
        if e.event == TaskEvent.JOB_FINISHED:
            self.finished = e

    def since(self, t):
        with self.lock:
            return [c for c in self.commands if c[0] >= t]

    def wait(self, what, condition, timeout):
        """Waits in sim time; returns False on timeout (wall time guards a stalled clock)."""
        t0, w0 = rospy.get_time(), time.time()
        while not rospy.is_shutdown():
            if condition():
                return True
            if rospy.get_time() - t0 > timeout or time.time() - w0 > 4 * timeout + 30:
                rospy.logwarn("fault_injector: gave up waiting for %s", what)
                return False
            time.sleep(0.005)
        return False

    def robot_moving(self):
        now = rospy.get_time()
        recent = self.since(now - self.settle)
        return len(recent) >= 3 and all(m for _, m in recent)

    def node_pid(self, node):
        uri = rosgraph.Master(rospy.get_name()).lookupNode(node)
        return uri, xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())[2]

    def inject(self, f):
        row = {"kind": f["kind"], "target": f["target"], "duration_s": float(f.get("duration", 0.0))}
        if not self.wait("the robot to move", self.robot_moving, 60.0):
            row["injected"] = False
            return row
        t0 = rospy.get_time()
        row.update(injected=True, at_s=t0)
        if f["kind"] == "kill":
            node = f["target"] if f["target"].startswith("/") else "/" + f["target"]
            uri, pid = self.node_pid(node)
            os.kill(pid, signal.SIGKILL)
            rospy.logwarn("fault_injector: SIGKILL %s (pid %d) at %.3f s", node, pid, t0)

            def back():
                try:
                    return rosgraph.Master(rospy.get_name()).lookupNode(node) != uri
                except rosgraph.MasterError:
                    return False
            row["back"] = self.wait("%s to come back" % node, back, self.resume_timeout)
            row["back_s"] = rospy.get_time() - t0
            row["end_s"] = rospy.get_time()
            row["zero_commands_while_down"] = sum(1 for _, m in self.since(t0) if not m)
            row["moving_commands_while_down"] = sum(1 for _, m in self.since(t0) if m)
            return row
        msg = SimFault(target=f["target"], kind=KINDS[f["kind"]], duration=row["duration_s"])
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

    def run(self):
        self.wait("the clock", lambda: rospy.get_time() > self.start_after, 600.0)
        rows = []
        for f in self.faults:
            rows.append(self.inject(f))
            rospy.logwarn("fault_injector: %s", json.dumps(rows[-1]))
            t_end = rospy.get_time()
            self.wait("the gap", lambda: rospy.get_time() >= t_end + self.gap, self.gap + 1.0)
        self.wait("JOB_FINISHED", lambda: self.finished is not None, 900.0)
        result = {"faults": rows, "job_finished": self.finished is not None,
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
