#!/usr/bin/python3
"""rostest checker for a scheduler run: waits for JOB_FINISHED, then checks the run record.

Parameters (private): ~timeout wall seconds; ~max_makespan / ~min_makespan [s] (optional);
~min_robot_did_human_tasks (optional); ~job (job file, for the precedence check); ~expect_gantt (the
Gantt tool, tools/gantt.py, draws the run record).
"""
import os
import subprocess
import sys
import time
import unittest

import rospy
import rostest
import yaml
from rossini_msgs.msg import TaskEvent


def check_record(test, record, job):
    """Asserts that a run record did every task of the job exactly once and kept the precedences.
    Returns the successful executions by task id."""
    done = {}
    for e in record["executed"]:
        if e["success"] and e["task"] != "home":
            test.assertNotIn(str(e["task"]), done, "task %s done twice" % e["task"])
            done[str(e["task"])] = e
    test.assertEqual(sorted(done), sorted(str(t["id"]) for t in job["tasks"]))
    for t in job["tasks"]:
        for s in t.get("successors", []):
            test.assertLessEqual(done[str(t["id"])]["end"], done[str(s)]["start"] + 0.2,
                                 "precedence %s -> %s violated" % (t["id"], s))
        for p in t.get("predecessors", []):
            test.assertLessEqual(done[str(p)]["end"], done[str(t["id"])]["start"] + 0.2,
                                 "precedence %s -> %s violated" % (p, t["id"]))
    return done


class JobRun(unittest.TestCase):
    def setUp(self):
        self.finished = None
        rospy.Subscriber("/cognitive/task_events", TaskEvent, self.on_event)

    def on_event(self, e):
        if e.event == TaskEvent.JOB_FINISHED:
            self.finished = e

    def test_job_run(self):
        timeout = float(rospy.get_param("~timeout", 60.0))
        deadline = time.time() + timeout
        while self.finished is None and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.05)
        self.assertIsNotNone(self.finished, "no JOB_FINISHED event within %.0f s (wall)" % timeout)
        detail = dict(kv.split("=", 1) for kv in self.finished.detail.split()[1:])
        self.assertTrue(self.finished.detail.startswith("completed"), self.finished.detail)
        with open(detail["record"]) as f:
            record = yaml.safe_load(f)
        with open(rospy.get_param("~job")) as f:
            job = yaml.safe_load(f)
        done = check_record(self, record, job)
        makespan = record["kpis"]["makespan"]
        rospy.loginfo("check_job_run: %s scheduler, makespan %.1f s (nominal %.1f s)", record["scheduler"], makespan,
                      record["kpis"]["nominal_makespan"])
        if rospy.has_param("~max_makespan"):
            self.assertLessEqual(makespan, float(rospy.get_param("~max_makespan")))
        if rospy.has_param("~min_makespan"):
            self.assertGreaterEqual(makespan, float(rospy.get_param("~min_makespan")))
        if rospy.has_param("~min_robot_did_human_tasks"):
            self.assertGreaterEqual(record["kpis"]["robot_did_human_tasks"], int(rospy.get_param("~min_robot_did_human_tasks")))
        if rospy.get_param("~expect_gantt", False):
            png = detail["record"][:-len(".yaml")] + "_gantt.png"
            gantt = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools", "gantt.py")
            subprocess.run(["/usr/bin/python3", gantt, detail["record"], "--out", png], check=True, stdout=subprocess.DEVNULL)
            self.assertTrue(os.path.isfile(png) and os.path.getsize(png) > 10000, "no Gantt chart at %s" % png)
        for agent_task in rospy.get_param("~expect_agent", []):
            task, agent = agent_task.split("=")
            self.assertEqual(done[task]["agent"], agent, "task %s was done by the %s" % (task, done[task]["agent"]))


if __name__ == "__main__":
    rospy.init_node("check_job_run")
    rostest.rosrun("rossini_cognitive", "check_job_run", JobRun, sys.argv)
