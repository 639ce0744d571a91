#!/usr/bin/python3
"""rostest checker of scheduler_restart.test: kills the scheduler node four times (once with the execution
layer) and starts it again.

Each case waits on topics and services that outlive the scheduler (the execution layer's task status
service, the operator's HumanCommand, the latched human task), never on the scheduler's own events, which a
restarted publisher may send before this node has reconnected.
"""
import os
import signal
import subprocess
import sys
import time
import unittest
import xmlrpc.client

import rosgraph
import rospy
import rostest
import yaml
from rossini_msgs.msg import HumanCommand, TaskEvent
from rossini_msgs.srv import TaskStatus, TaskStatusResponse
from std_msgs.msg import String

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_job_run import check_record  # noqa: E402

SCHEDULER = "/scheduler"


class SchedulerRestart(unittest.TestCase):
    def setUp(self):
        self.deadline = time.time() + float(rospy.get_param("~timeout", 120.0))
        self.human_task = None
        self.done_reports = []
        self.finished = None
        self.restarted = []
        rospy.Subscriber("/cognitive/human_task", String, self.on_human_task)
        rospy.Subscriber("/cognitive/human_command", HumanCommand, self.on_command)
        rospy.Subscriber("/cognitive/task_events", TaskEvent, self.on_event)
        rospy.wait_for_service("/execution/task_status", timeout=30.0)
        self.task_status = rospy.ServiceProxy("/execution/task_status", TaskStatus, persistent=False)

    def tearDown(self):
        for p in self.restarted:
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.kill()

    def on_human_task(self, m):
        self.human_task = m.data

    def on_command(self, c):
        if c.command == HumanCommand.DONE:
            self.done_reports.append(c.task_id)

    def on_event(self, e):
        if e.event == TaskEvent.JOB_FINISHED:
            self.finished = e

    def wait_for(self, what, condition):
        while not condition():
            self.assertLess(time.time(), self.deadline, "timed out waiting for " + what)
            self.assertFalse(rospy.is_shutdown())
            time.sleep(0.02)

    def status(self):
        return self.task_status()

    def kill(self, node):
        """SIGKILL: the process gets no chance to write anything more."""
        uri = rosgraph.Master("/check_scheduler_restart").lookupNode(node)
        pid = xmlrpc.client.ServerProxy(uri).getPid("/check_scheduler_restart")[2]
        os.kill(pid, signal.SIGKILL)
        self.wait_for("%s (pid %d) to die" % (node, pid), lambda: not os.path.exists("/proc/%d/stat" % pid)
                      or open("/proc/%d/stat" % pid).read().split()[2] == "Z")
        return pid

    def kill_scheduler(self):
        return self.kill(SCHEDULER)

    def uri(self, node):
        try:
            return rosgraph.Master("/check_scheduler_restart").lookupNode(node)
        except rosgraph.MasterError:
            return None

    def start(self, node, executable):
        """Starts the node again with the parameters the launch left on the parameter server."""
        before = self.uri(node)
        log = open(os.path.join(os.path.dirname(rospy.get_param("~state_file")),
                                "%s_%d.log" % (executable, len(self.restarted))), "w")
        self.restarted.append(subprocess.Popen(["rosrun", "rossini_cognitive", executable, "__name:=" + node.lstrip("/")],
                                               stdout=log, stderr=log))
        self.wait_for("the restarted %s to register" % node, lambda: self.uri(node) not in (None, before))

    def start_scheduler(self):
        self.start(SCHEDULER, "scheduler_node")

    def test_restarts(self):
        # 1. While the robot task it sent is running.
        self.wait_for("the first robot task", lambda: self.status().state == TaskStatusResponse.ACTIVE)
        first = self.status()
        self.assertTrue(first.request_id, "the scheduler sent its goal without a request id")
        self.kill_scheduler()
        self.start_scheduler()
        back = self.status()
        self.assertEqual((back.state, back.request_id), (TaskStatusResponse.ACTIVE, first.request_id),
                         "precondition: robot task %s should still run when the scheduler is back" % first.task_id)
        # 2. The next robot task, sent by the resumed scheduler once the first one ended; the scheduler is
        # killed at once and started again only after that task ended too.
        self.wait_for("the second robot task",
                      lambda: self.status().state == TaskStatusResponse.ACTIVE
                      and self.status().request_id != first.request_id)
        second = self.status()
        self.kill_scheduler()
        self.wait_for("robot task %s to end while the scheduler is down" % second.task_id,
                      lambda: self.status().state == TaskStatusResponse.FINISHED)
        self.assertEqual(self.status().request_id, second.request_id)
        self.start_scheduler()
        # 3. The operator's next task; he reports it done while the scheduler is down.
        told = self.human_task
        self.wait_for("a new human task", lambda: self.human_task and self.human_task != told)
        human = self.human_task
        reports = self.done_reports.count(human)
        self.kill_scheduler()
        self.wait_for("the operator to report task %s done while the scheduler is down" % human,
                      lambda: self.done_reports.count(human) > reports)
        self.start_scheduler()
        self.wait_for("the operator to report task %s again" % human,
                      lambda: self.done_reports.count(human) > reports + 1)
        # 4. The scheduler and the execution layer both die during a robot task: the restarted execution layer
        # knows no goal, so the resumed scheduler counts a failed attempt and the task is done later.
        seen = (first.request_id, second.request_id, self.status().request_id)
        self.wait_for("a fourth robot task", lambda: self.status().state == TaskStatusResponse.ACTIVE
                      and self.status().request_id not in seen)
        lost = self.status()
        self.kill_scheduler()
        self.kill("/execution")
        self.start("/execution", "fake_execution_server")
        rospy.wait_for_service("/execution/task_status", timeout=30.0)
        self.wait_for("the restarted execution layer's empty status", lambda: self.status().state == TaskStatusResponse.NONE)
        self.start_scheduler()

        self.wait_for("JOB_FINISHED", lambda: self.finished is not None)
        self.assertTrue(self.finished.detail.startswith("completed"), self.finished.detail)
        detail = dict(kv.split("=", 1) for kv in self.finished.detail.split()[1:])
        with open(detail["record"]) as f:
            record = yaml.safe_load(f)
        with open(rospy.get_param("~job")) as f:
            job = yaml.safe_load(f)
        done = check_record(self, record, job)
        robot = [e for e in record["executed"] if e["agent"] == "robot"]
        failed = [str(e["task"]) for e in robot if not e["success"]]
        self.assertEqual(failed, [lost.task_id], "robot attempts that failed: only the lost one, once")
        for task in (first.task_id, second.task_id):
            self.assertEqual(done[task]["agent"], "robot")
            self.assertEqual(sum(1 for e in robot if str(e["task"]) == task), 1, "robot task %s ran twice" % task)
        self.assertEqual(sum(1 for e in record["executed"] if str(e["task"]) == human), 1)
        resumed = [e for e in record["events"] if e["kind"] == "resumed"]
        self.assertEqual(len(resumed), 4, "resume events in the run record: %s" % resumed)
        with open(rospy.get_param("~state_file")) as f:
            state = yaml.safe_load(f)
        self.assertTrue(state["shift_over"], "the state file does not say the shift is over")
        rospy.loginfo("check_scheduler_restart: robot tasks %s and %s taken over, human task %s reported twice, "
                      "robot task %s lost with the execution layer and done by the %s; makespan %.1f s", first.task_id,
                      second.task_id, human, lost.task_id, done[lost.task_id]["agent"], record["kpis"]["makespan"])


if __name__ == "__main__":
    rospy.init_node("check_scheduler_restart")
    rostest.rosrun("rossini_cognitive", "check_scheduler_restart", SchedulerRestart, sys.argv)
